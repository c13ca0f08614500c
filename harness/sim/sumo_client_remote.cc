// SumoClient on libtraci: a sumo or sumo-gui process driven over TraCI.
#include <libsumo/libtraci.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#define WRFT_SUMO_CLIENT_REMOTE 1
#include "harness/sim/sumo_client_impl.inc"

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

namespace {

struct Parked {
  std::unique_ptr<SumoClient> client;
  std::string binary;
  std::vector<std::string> extra_args;
};

Parked& ParkedClient() {
  static Parked parked;
  return parked;
}

}  // namespace

void ParkRemoteSumoClient(std::unique_ptr<SumoClient> client, const std::string& binary,
                          const std::vector<std::string>& extra_args) {
  static const bool registered = std::atexit(CloseParkedRemoteSumoClient) == 0;
  (void)registered;
  CloseParkedRemoteSumoClient();
  ParkedClient() = {std::move(client), binary, extra_args};
}

std::unique_ptr<SumoClient> TakeParkedRemoteSumoClient(const std::string& binary,
                                                       const std::vector<std::string>& extra_args) {
  Parked& p = ParkedClient();
  if (p.client && p.binary == binary && p.extra_args == extra_args) return std::move(p.client);
  // libtraci drives one connection at a time: a process that does not fit is ended first.
  CloseParkedRemoteSumoClient();
  return nullptr;
}

void CloseParkedRemoteSumoClient() {
  Parked& p = ParkedClient();
  if (!p.client) return;
  try {
    p.client->Close();
  } catch (...) {
  }
  p.client.reset();
}

int RemoteSumoStarts() { return g_remote_starts; }

std::unique_ptr<SumoClient> MakeRemoteSumoClient(const std::string& binary,
                                                 const std::vector<std::string>& extra_args) {
  return std::make_unique<Client>(binary, extra_args);
}

}  // namespace wrft::harness
