#include "services/sip_bridge/serial_link.h"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "idl/posix/fd_io.h"

namespace pmesh::sip_bridge {
namespace {

speed_t speed_of(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    default:
      return B0;
  }
}

}  // namespace

bool is_supported_baud(int baud) {
  return speed_of(baud) != B0;
}

SerialLink::SerialLink(std::string device, int baud) : device_(std::move(device)) {
  if (!is_supported_baud(baud)) {
    throw std::invalid_argument("--baud " + std::to_string(baud) +
                                ": supported rates are 9600, 19200, 38400, 57600, 115200");
  }
  rates_.push_back(baud);
  for (int r : kUsualBaudRates) {
    if (r != baud) rates_.push_back(r);
  }
}

SerialLink::~SerialLink() {
  close();
}

std::string SerialLink::describe() const {
  return "serial " + device_ + " @ " + std::to_string(baud());
}

bool SerialLink::open(std::chrono::milliseconds, std::string& error) {
  close();
  fd_.reset(::open(device_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC));
  if (!fd_.valid()) {
    error = describe() + ": open: " + std::strerror(errno);
    return false;
  }
  if (!apply_baud(error)) {
    close();
    return false;
  }
  return true;
}

bool SerialLink::apply_baud(std::string& error) {
  termios tio{};
  if (::tcgetattr(fd_.get(), &tio) != 0) {
    error = describe() + ": not a terminal: " + std::strerror(errno);
    return false;
  }
  // Raw 8N1, no flow control, no echo, no line editing: every byte as it comes.
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~(CSTOPB | CRTSCTS | PARENB);
  tio.c_iflag &= ~(IXON | IXOFF | IXANY);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  ::cfsetispeed(&tio, speed_of(baud()));
  ::cfsetospeed(&tio, speed_of(baud()));
  if (::tcsetattr(fd_.get(), TCSANOW, &tio) != 0) {
    error = describe() + ": tcsetattr: " + std::strerror(errno);
    return false;
  }
  ::tcflush(fd_.get(), TCIOFLUSH);
  return true;
}

bool SerialLink::try_next_setting() {
  rate_index_ = (rate_index_ + 1) % rates_.size();
  if (rate_index_ == 0) return false;  // tried them all; start again from the configured rate
  if (fd_.valid()) {
    std::string error;
    if (!apply_baud(error)) return false;
  }
  return true;
}

void SerialLink::close() {
  fd_.reset();
}

long SerialLink::read_some(std::span<uint8_t> buffer, std::string& error) {
  if (!fd_.valid()) {
    error = describe() + ": not open";
    return -1;
  }
  const posix::IoResult r = posix::read_some(fd_.get(), buffer, posix::ZeroRead::NothingYet);
  if (r.broken()) {
    error = describe() + ": " + r.error;
    return -1;
  }
  return static_cast<long>(r.bytes);
}

bool SerialLink::write_all(std::span<const uint8_t> bytes, std::string& error) {
  if (!fd_.valid()) {
    error = describe() + ": not open";
    return false;
  }
  // A packet is at most ~200 bytes: well under a second even at 9600 baud.
  const posix::IoResult r = posix::write_fully(fd_.get(), bytes, 1000, posix::Channel::Other);
  if (!r.ok()) error = describe() + ": " + r.error;
  return r.ok();
}

}  // namespace pmesh::sip_bridge
