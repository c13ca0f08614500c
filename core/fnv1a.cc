#include "core/fnv1a.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace wrft {

uint64_t Fnv1a64(const void* data, size_t size, uint64_t hash) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < size; ++i) {
    hash ^= p[i];
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

std::string FileFnv1a64Hex(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the file to checksum it");
  uint64_t hash = kFnv1a64Offset;
  std::vector<char> buf(1 << 20);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    hash = Fnv1a64(buf.data(), static_cast<size_t>(in.gcount()), hash);
  }
  if (in.bad()) throw std::runtime_error(path + ": read error while checksumming the file");
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

}  // namespace wrft
