// Reading a configuration file whole, but never without end: the file must be a regular file
// (a device like /dev/zero, a FIFO or a directory never ends, or blocks, and is refused) no
// larger than a limit that fits its kind. World files and rule bases are a few kilobytes; the
// defaults below leave a wide margin.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace pmesh::validation {

inline constexpr std::size_t kMaxWorldFileBytes = 4u << 20;         // 4 MiB
inline constexpr std::size_t kMaxRuleBaseBytes = 4u << 20;          // 4 MiB
inline constexpr std::size_t kMaxCalibrationFileBytes = 16u << 20;  // 16 MiB
inline constexpr std::size_t kMaxJsonFileBytes = 16u << 20;         // 16 MiB

// Why the file is refused: the message names the kind, the path and the limit.
class FileLimitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws FileLimitError (naming `kind` and `path`) unless `path` is a readable regular file of at
// most `max_bytes`. Checked before anything else opens the file (OpenCV's FileStorage, say).
void check_regular_file(const std::string& path, std::size_t max_bytes, std::string_view kind);

// The whole file, after check_regular_file; reads at most max_bytes + 1 bytes, so a file that
// grows while it is read is refused too.
std::string read_bounded_file(const std::string& path, std::size_t max_bytes,
                              std::string_view kind);

}  // namespace pmesh::validation
