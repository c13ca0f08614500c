// One rule for command-line values that are a shipped name or a file: a path is what contains a
// '/' or ends in ".yaml"; anything else is a name (a folder called "navsim" or "navtrain" in the
// current directory must not shadow the shipped rig or suite of that name).
#pragma once

#include <string>

namespace wrft {

inline bool LooksLikePath(const std::string& name_or_path) {
  return name_or_path.find('/') != std::string::npos ||
         (name_or_path.size() > 5 &&
          name_or_path.compare(name_or_path.size() - 5, 5, ".yaml") == 0);
}

}  // namespace wrft
