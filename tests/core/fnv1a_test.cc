// FNV-1a 64 against the published test vectors, and a file's checksum against its bytes'.
#include "core/fnv1a.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

namespace wrft {
namespace {

namespace fs = std::filesystem;

TEST(Fnv1a64, PublishedVectors) {
  EXPECT_EQ(Fnv1a64("", 0), 0xcbf29ce484222325ULL);
  EXPECT_EQ(Fnv1a64("a", 1), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(Fnv1a64("foobar", 6), 0x85944171f73967e8ULL);
  // Continuing from a hash equals hashing the concatenation.
  EXPECT_EQ(Fnv1a64("bar", 3, Fnv1a64("foo", 3)), Fnv1a64("foobar", 6));
}

TEST(Fnv1a64, FileChecksumIsItsBytesAcrossReadChunks) {
  const fs::path p = fs::temp_directory_path() / ("wrft_fnv_" + std::to_string(getpid()));
  std::string bytes(3 * (1 << 20) + 7, '\0');  // longer than one read chunk, not a multiple
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>((i * 131) % 251);
  std::ofstream(p, std::ios::binary) << bytes;
  char want[17];
  std::snprintf(want, sizeof(want), "%016llx",
                static_cast<unsigned long long>(Fnv1a64(bytes.data(), bytes.size())));
  EXPECT_EQ(FileFnv1a64Hex(p.string()), want);
  std::ofstream(p, std::ios::binary) << "foobar";
  EXPECT_EQ(FileFnv1a64Hex(p.string()), "85944171f73967e8");
  fs::remove(p);
  try {
    FileFnv1a64Hex(p.string());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p.string() + ": cannot read"), std::string::npos);
  }
}

}  // namespace
}  // namespace wrft
