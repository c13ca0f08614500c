// Result files are replaced whole or not at all, and a full disk is one clear error.
#include "core/atomic_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace wrft {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wrft_atomic_test_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(AtomicFileTest, ReplacesTheWholeFile) {
  const fs::path f = dir_ / "summary.json";
  WriteFileAtomically(f.string(), "first version, longer than the second");
  WriteFileAtomically(f.string(), "second");
  EXPECT_EQ(Read(f), "second");
  EXPECT_FALSE(fs::exists(f.string() + ".tmp"));
}

TEST_F(AtomicFileTest, AFullDiskKeepsThePreviousFileAndSaysSo) {
  const fs::path f = dir_ / "episode.json";
  WriteFileAtomically(f.string(), "the good result");
  // The temporary file lands on /dev/full: every write fails with ENOSPC.
  fs::create_symlink("/dev/full", f.string() + ".tmp");
  try {
    WriteFileAtomically(f.string(), std::string(100000, 'x'));
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("disk full at " + f.string() + ".tmp"));
  }
  EXPECT_EQ(Read(f), "the good result");
}

TEST_F(AtomicFileTest, AMissingFolderNamesThePath) {
  const fs::path f = dir_ / "no_such_folder" / "report.html";
  try {
    WriteFileAtomically(f.string(), "x");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("cannot create " + f.string() + ".tmp"));
  }
}

}  // namespace
}  // namespace wrft
