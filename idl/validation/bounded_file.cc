#include "idl/validation/bounded_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace pmesh::validation {
namespace {

std::string limit_text(std::size_t bytes) {
  if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

[[noreturn]] void fail(std::string_view kind, const std::string& path, const std::string& why) {
  throw FileLimitError(std::string(kind) + " " + path + ": " + why);
}

}  // namespace

void check_regular_file(const std::string& path, std::size_t max_bytes, std::string_view kind) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) fail(kind, path, std::strerror(errno));
  if (!S_ISREG(st.st_mode)) {
    fail(kind, path,
         "not a regular file (a device, FIFO or directory could be read forever); give a file");
  }
  if (static_cast<unsigned long long>(st.st_size) > max_bytes) {
    fail(kind, path, "larger than the limit of " + limit_text(max_bytes));
  }
}

std::string read_bounded_file(const std::string& path, std::size_t max_bytes,
                              std::string_view kind) {
  check_regular_file(path, max_bytes, kind);
  // O_NONBLOCK: should the path have been swapped for a FIFO since the check, open must not hang.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) fail(kind, path, std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    fail(kind, path, "not a regular file");
  }
  std::string text;
  char buffer[64 * 1024];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      fail(kind, path, std::strerror(err));
    }
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > max_bytes) {
      ::close(fd);
      fail(kind, path, "larger than the limit of " + limit_text(max_bytes));
    }
  }
  ::close(fd);
  return text;
}

}  // namespace pmesh::validation
