// SumoClient on libtraci: a sumo or sumo-gui process driven over TraCI.
#include <libsumo/libtraci.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#define WRFT_SUMO_CLIENT_REMOTE 1
#include "harness/sumo_client_impl.inc"

namespace wrft::harness {

std::string FindProgram(const std::string& name) {
  if (name.find('/') != std::string::npos) return ::access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  size_t start = 0;
  while (start <= dirs.size()) {
    const size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string candidate = dirs.substr(start, end - start) + "/" + name;
    if (end > start && ::access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return "";
}

bool IsGuiProgram(const std::string& binary) {
  return std::filesystem::path(binary).filename() != "sumo";
}

std::unique_ptr<SumoClient> MakeRemoteSumoClient(const std::string& binary,
                                                 const std::vector<std::string>& extra_args) {
  return std::make_unique<Client>(binary, extra_args);
}

}  // namespace wrft::harness
