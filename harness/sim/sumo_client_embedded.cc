// SumoClient on libsumo: SUMO inside this process.
#include <libsumo/libsumo.h>

#define WRFT_SUMO_CLIENT_REMOTE 0
#include "harness/sim/sumo_client_impl.inc"

namespace wrft::harness {

std::unique_ptr<SumoClient> MakeEmbeddedSumoClient() {
  return std::make_unique<Client>("", std::vector<std::string>{});
}

}  // namespace wrft::harness
