#include "idl/posix/pseudo_terminal.h"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace pmesh::posix {

PseudoTerminal open_pseudo_terminal(const std::string& link, const std::string& what) {
  const auto fail = [&](const std::string& step) {
    throw std::runtime_error(what + ": " + step + ": " + std::strerror(errno));
  };
  PseudoTerminal pty;
  pty.master = UniqueFd(::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC));
  if (!pty.master.valid()) fail("posix_openpt");
  if (::grantpt(pty.master.get()) < 0) fail("grantpt");
  if (::unlockpt(pty.master.get()) < 0) fail("unlockpt");
  char name[128];
  if (::ptsname_r(pty.master.get(), name, sizeof name) != 0) fail("ptsname");
  pty.slave_path = name;
  // Raw on the line discipline both ends share: no echo, no line editing, no CR/LF mangling.
  termios tio{};
  if (::tcgetattr(pty.master.get(), &tio) < 0) fail("tcgetattr");
  ::cfmakeraw(&tio);
  if (::tcsetattr(pty.master.get(), TCSANOW, &tio) < 0) fail("tcsetattr");
  const int flags = ::fcntl(pty.master.get(), F_GETFL, 0);
  if (flags < 0 || ::fcntl(pty.master.get(), F_SETFL, flags | O_NONBLOCK) < 0) fail("O_NONBLOCK");
  if (!link.empty()) {
    ::unlink(link.c_str());  // a stale link from an earlier run
    if (::symlink(name, link.c_str()) < 0) fail("symlink " + link + " -> " + name);
  }
  return pty;
}

}  // namespace pmesh::posix
