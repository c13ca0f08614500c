// Result of one dependency check of `wrft doctor`, and a library's reported version. Each module
// owning a dependency exposes its own probe so that heavy headers stay inside that module.
#pragma once

#include <string>

namespace wrft {

struct ProbeResult {
  std::string name;  // "sumo", "osmesa", ...
  bool ok = false;
  std::string detail;  // on success what was checked, on failure a one-line reason
};

struct ComponentVersion {
  std::string name;
  std::string version;
};

}  // namespace wrft
