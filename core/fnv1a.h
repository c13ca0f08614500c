// FNV-1a 64: the checksum of dataset shards and of the weight files a run reads. Not
// cryptographic; it tells a changed or truncated file from the one a result was made with.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace wrft {

constexpr uint64_t kFnv1a64Offset = 0xcbf29ce484222325ULL;

uint64_t Fnv1a64(const void* data, size_t size, uint64_t hash = kFnv1a64Offset);
// A file's bytes, as 16 lower-case hex digits. Throws std::runtime_error naming the file when it
// cannot be read.
std::string FileFnv1a64Hex(const std::string& path);

}  // namespace wrft
