// Result files that cannot be poisoned: written to PATH.tmp, every write checked, fsync'd, and only
// then renamed over PATH. A failure leaves PATH as it was and throws one clear error ("disk full
// at PATH.tmp" when the device is full).
#pragma once

#include <string>

namespace wrft {

// Throws std::runtime_error naming the file on any failure (the temporary file is removed).
void WriteFileAtomically(const std::string& path, const std::string& bytes);

}  // namespace wrft
