#include "synth/io/atomic_write.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <system_error>
#include <vector>

namespace ftc::io {
namespace {

[[noreturn]] void Fail(int err, const std::string& what, const std::string& path) {
  throw std::system_error(err, std::generic_category(), "cannot write '" + path + "': " + what);
}

}  // namespace

void WriteFileAtomically(const std::string& path, const std::string& text) {
  const std::filesystem::path target(path);
  std::filesystem::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  // The name built by appends: `"." + std::string&&` trips GCC 12's false -Wrestrict warning.
  std::string leaf = ".";
  leaf += target.filename().string();
  leaf += ".tmp.XXXXXX";
  std::string tmpl = (dir / leaf).string();
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) Fail(errno, "cannot create a temporary file in " + dir.string(), path);
  const std::string tmp(name.data());
  auto cleanup_fail = [&](int err, const std::string& what) {
    ::close(fd);
    ::unlink(tmp.c_str());
    Fail(err, what, path);
  };
  if (::fchmod(fd, 0644) != 0) {
    cleanup_fail(errno, "fchmod of the temporary file failed");
  }
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      cleanup_fail(errno, "write failed");
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) cleanup_fail(errno, "fsync failed");
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    Fail(err, "close failed", path);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    Fail(err, "rename of the temporary file failed", path);
  }
  // Make the rename durable; a failure here leaves the complete new file in place.
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

}  // namespace ftc::io
