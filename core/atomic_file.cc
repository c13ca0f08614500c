// POSIX open / write / fsync / rename with every result checked.
#include "core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace wrft {

namespace {

[[noreturn]] void Fail(const std::string& what, const std::string& path, int error) {
  if (error == ENOSPC || error == EDQUOT) throw std::runtime_error("disk full at " + path);
  throw std::runtime_error("cannot " + what + " " + path + ": " + std::strerror(error));
}

}  // namespace

void WriteFileAtomically(const std::string& path, const std::string& bytes) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) Fail("create", tmp, errno);
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : ENOSPC;  // a write of 0 bytes: nothing more fits
      ::close(fd);
      std::remove(tmp.c_str());
      Fail("write", tmp, error);
    }
    done += static_cast<size_t>(n);
  }
  // fsync on a device that is not a regular file (e.g. /dev/full) may be unsupported: EINVAL.
  if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) {
    const int error = errno;
    ::close(fd);
    std::remove(tmp.c_str());
    Fail("flush", tmp, error);
  }
  if (::close(fd) != 0) {
    const int error = errno;
    std::remove(tmp.c_str());
    Fail("close", tmp, error);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::remove(tmp.c_str());
    Fail("rename into place", path, error);
  }
}

}  // namespace wrft
