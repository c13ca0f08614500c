// SumoClient on libtraci: a sumo or sumo-gui process driven over TraCI.
#include <libsumo/libtraci.h>

#define WRFT_SUMO_CLIENT_REMOTE 1
#include "harness/sumo_client_impl.inc"

namespace wrft::harness {

std::unique_ptr<SumoClient> MakeRemoteSumoClient(const std::string& binary,
                                                 const std::vector<std::string>& extra_args) {
  return std::make_unique<Client>(binary, extra_args);
}

}  // namespace wrft::harness
