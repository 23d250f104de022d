// WriteFileAtomically: complete new content, no temporary left behind, old file kept on failure.
#include "synth/io/atomic_write.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace ftc::io {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(AtomicWrite, WritesAndReplacesLeavingNoTemporary) {
  const fs::path dir = FreshDir("ftc_atomic_write_test");
  const fs::path p = dir / "h.hpp";
  WriteFileAtomically(p.string(), "first\n");
  EXPECT_EQ(Read(p), "first\n");
  const std::string big(1 << 20, 'x');
  WriteFileAtomically(p.string(), big);
  EXPECT_EQ(Read(p), big);
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);
  EXPECT_EQ(fs::status(p).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read |
                fs::perms::others_read);
}

TEST(AtomicWrite, FailureLeavesTheOldFileAndNoTemporary) {
  const fs::path dir = FreshDir("ftc_atomic_write_fail_test");
  // The target is a non-empty directory: rename(2) of a file over it fails.
  const fs::path target = dir / "out.hpp";
  fs::create_directories(target / "keep");
  EXPECT_THROW(WriteFileAtomically(target.string(), "new"), std::system_error);
  EXPECT_TRUE(fs::is_directory(target / "keep"));
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);  // only out.hpp/, no temporary
  // A directory that does not exist.
  EXPECT_THROW(WriteFileAtomically((dir / "missing" / "x.hpp").string(), "new"), std::system_error);
}

}  // namespace
}  // namespace ftc::io
