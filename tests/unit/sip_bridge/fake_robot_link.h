// FakeRobotLink: a ByteLink whose other end is a scripted robot microcontroller, for unit tests
// of the session and the bridge core with a fake clock. It answers the sync (unless told to be
// silent), records every command the client sends, and lets the test push SIPs or raw bytes.
#pragma once

#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "services/arcos/command.h"
#include "services/arcos/packet.h"
#include "services/arcos/packet_parser.h"
#include "services/arcos/sip.h"
#include "services/sip_bridge/byte_link.h"

namespace pmesh::sip_bridge::testing {

class FakeRobotLink : public ByteLink {
 public:
  // Behaviour knobs.
  bool answers_sync = true;   // echo SYNC0/1 and answer SYNC2
  int answering_setting = 0;  // the only link setting (baud index) at which it answers
  int settings = 1;           // how many settings try_next_setting() cycles through
  bool left_open = false;     // sends a SIP on every client packet until CLOSE
  bool open_fails = false;
  bool read_fails = false;  // the next read reports a link error
  bool write_fails = false;

  // What happened.
  std::vector<arcos::Command> commands;  // every command received, in order (syncs included)
  int opens = 0;
  int closes = 0;
  bool robot_open = false;  // OPEN received and no CLOSE since
  int setting = 0;

  bool open(std::chrono::milliseconds, std::string& error) override {
    if (open_fails) {
      error = "fake: connection refused";
      return false;
    }
    is_open_ = true;
    ++opens;
    return true;
  }
  void close() override {
    if (is_open_) ++closes;
    is_open_ = false;
    incoming_.clear();
    // Like a TCP server whose client went away: the next connection starts afresh.
    robot_open = false;
    sync_state_ = 0;
  }
  bool is_open() const override { return is_open_; }
  long read_some(std::span<uint8_t> buffer, std::string& error) override {
    if (read_fails) {
      read_fails = false;
      error = "fake: connection reset";
      return -1;
    }
    std::size_t n = 0;
    while (n < buffer.size() && !incoming_.empty()) {
      buffer[n++] = incoming_.front();
      incoming_.pop_front();
    }
    return static_cast<long>(n);
  }
  bool write_all(std::span<const uint8_t> bytes, std::string& error) override {
    if (write_fails) {
      error = "fake: broken pipe";
      return false;
    }
    parser_.feed(bytes);
    while (auto payload = parser_.next())
      on_packet(*payload);
    return true;
  }
  int fd() const override { return -1; }
  std::string describe() const override { return "fake setting " + std::to_string(setting); }
  bool try_next_setting() override {
    setting = (setting + 1) % settings;
    return setting != 0;
  }

  // The robot side.
  void push_payload(const std::vector<uint8_t>& payload) {
    push_bytes(arcos::frame_packet(payload));
  }
  void push_bytes(const std::vector<uint8_t>& bytes) {
    incoming_.insert(incoming_.end(), bytes.begin(), bytes.end());
  }
  void push_sip(const arcos::StandardSip& sip) { push_payload(arcos::encode_sip(sip)); }

  // Commands received with this number.
  std::vector<arcos::Command> received(arcos::Cmd c) const {
    std::vector<arcos::Command> out;
    for (const auto& cmd : commands) {
      if (cmd.number == static_cast<uint8_t>(c)) out.push_back(cmd);
    }
    return out;
  }
  std::optional<arcos::Command> last_received(arcos::Cmd c) const {
    auto all = received(c);
    if (all.empty()) return std::nullopt;
    return all.back();
  }

 private:
  // Command numbers 0, 1 and 2 are SYNC0..2 before the handshake and PULSE, OPEN, CLOSE after
  // it, so the robot reads them by its state, as ARCOS does.
  void on_packet(const std::vector<uint8_t>& payload) {
    auto cmd = arcos::parse_command(payload);
    if (!cmd) return;
    commands.push_back(*cmd);
    const uint8_t n = cmd->number;
    const bool bare = cmd->arg == arcos::Command::Arg::None;
    if (left_open) {
      if (n == static_cast<uint8_t>(arcos::Cmd::Close)) {
        left_open = false;
        sync_state_ = 0;
      } else {
        push_sip(arcos::StandardSip{});  // still streaming to its earlier client
      }
      return;
    }
    if (robot_open) {
      if (n == static_cast<uint8_t>(arcos::Cmd::Close)) {
        robot_open = false;
        sync_state_ = 0;
      }
      return;
    }
    if (!answers_sync || setting != answering_setting || !bare) return;
    if (n == arcos::kSync0) {
      push_payload({0});
      sync_state_ = 1;
    } else if (n == arcos::kSync1 && sync_state_ == 1) {
      push_payload({1});
      sync_state_ = 2;
    } else if (n == arcos::kSync2 && sync_state_ == 2) {
      push_payload(arcos::sync2_reply_payload("fake-robot", "Pioneer", "p3at"));
      sync_state_ = 3;
    } else if (n == static_cast<uint8_t>(arcos::Cmd::Open) && sync_state_ == 3) {
      robot_open = true;
    }
  }

  int sync_state_ = 0;
  bool is_open_ = false;
  std::deque<uint8_t> incoming_;
  arcos::PacketParser parser_;
};

}  // namespace pmesh::sip_bridge::testing
