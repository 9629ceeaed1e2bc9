#include "gig/file_kind.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace gig {

namespace {

std::string KindOf(mode_t mode) {
  if (S_ISREG(mode)) return "";
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "an unknown kind of file";
}

}  // namespace

std::string NonRegularKind(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return "";  // missing (or unreachable: the open says why)
  return KindOf(st.st_mode);
}

InputFileError::InputFileError(const std::string& path, const std::string& reason)
    : Error(path + ": cannot read: " + reason), reason_(reason) {}
InputFileError::~InputFileError() = default;

std::string ReadRegularFile(const std::string& path, std::size_t limit) {
  // O_NONBLOCK: opening a FIFO without a writer returns at once.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw InputFileError(path, std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const std::string reason = std::strerror(errno);
    ::close(fd);
    throw InputFileError(path, reason);
  }
  if (const std::string kind = KindOf(st.st_mode); !kind.empty()) {
    ::close(fd);
    throw InputFileError(path, "it is " + kind + ", not a regular file");
  }
  std::string text;
  std::size_t want = limit + 1;
  char chunk[1 << 16];
  while (want > 0) {
    const ssize_t n = ::read(fd, chunk, std::min(sizeof chunk, want));
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string reason = std::strerror(errno);
      ::close(fd);
      throw InputFileError(path, reason);
    }
    if (n == 0) break;
    text.append(chunk, static_cast<std::size_t>(n));
    want -= static_cast<std::size_t>(n);
  }
  ::close(fd);
  return text;
}

}  // namespace gig
