// SerialLink: the ARCOS link over a serial port (a real robot's /dev/ttyS0 or a USB adaptor, or a
// pseudo-terminal in tests), raw 8N1 termios at 9600..115200 baud. When the robot does not answer
// the sync at the configured rate, try_next_setting() moves through the usual rates in turn.
#pragma once

#include <string>
#include <vector>

#include "idl/posix/unique_fd.h"
#include "services/sip_bridge/byte_link.h"

namespace pmesh::sip_bridge {

// The rates a Pioneer's microcontroller is usually set to.
inline const std::vector<int> kUsualBaudRates = {9600, 19200, 38400, 57600, 115200};

// True for the rates SerialLink supports (9600, 19200, 38400, 57600, 115200).
bool is_supported_baud(int baud);

class SerialLink : public ByteLink {
 public:
  // Throws std::invalid_argument when `baud` is not supported.
  SerialLink(std::string device, int baud);
  ~SerialLink() override;

  bool open(std::chrono::milliseconds timeout, std::string& error) override;
  void close() override;
  bool is_open() const override { return fd_.valid(); }
  long read_some(std::span<uint8_t> buffer, std::string& error) override;
  bool write_all(std::span<const uint8_t> bytes, std::string& error) override;
  int fd() const override { return fd_.get(); }
  std::string describe() const override;
  bool try_next_setting() override;

  int baud() const { return rates_[rate_index_]; }

 private:
  bool apply_baud(std::string& error);

  std::string device_;
  std::vector<int> rates_;  // the configured rate first, then the other usual ones
  std::size_t rate_index_ = 0;
  posix::UniqueFd fd_;
};

}  // namespace pmesh::sip_bridge
