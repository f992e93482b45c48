#include "idl/posix/unique_fd.h"

#include <unistd.h>

namespace pmesh::posix {

void UniqueFd::reset(int fd) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = fd;
}

}  // namespace pmesh::posix
