// Session: the ARCOS client's state machine over a ByteLink, without DDS and without its own
// clock (the caller passes `now`, so tests drive it with a fake clock).
//
//   open the link ─▶ SYNC0 ─▶ SYNC1 ─▶ SYNC2 (identity) ─▶ OPEN, ENABLE 1, SONAR 1 ─▶ first SIP
//   ─▶ connected: SIPs to the listener, PULSE every pulse_period
//   a SIP while expecting a sync echo: the robot was left open; CLOSE and sync again
//   no echo in time: retry from SYNC0, then the link's next setting (serial baud), then back off
//   no SIP for sip_timeout, or a link error: close, back off (doubling, capped), reconnect
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "services/arcos/packet_parser.h"
#include "services/arcos/sip.h"
#include "services/sip_bridge/byte_link.h"

namespace pmesh::sip_bridge {

struct SessionConfig {
  std::chrono::milliseconds connect_timeout{1000};
  std::chrono::milliseconds sync_timeout{300};  // for each sync echo
  int sync_attempts = 4;                        // per link setting, before the next one
  std::chrono::milliseconds first_sip_timeout{1500};
  std::chrono::milliseconds sip_timeout{1000};  // silence that counts as a dropped link
  std::chrono::milliseconds pulse_period{1000};
  std::chrono::milliseconds backoff_initial{250};
  std::chrono::milliseconds backoff_max{4000};
};

enum class SessionState { Idle, Syncing, Opening, Connected, Backoff, Closed };
const char* to_string(SessionState s);

// What the dashboard sees (RobotState.link).
enum class LinkStatus { Disconnected, Connecting, Connected, Reconnecting };
const char* to_string(LinkStatus s);

struct SessionStats {
  uint64_t sips = 0;           // standard SIPs decoded
  uint64_t bad_sips = 0;       // SIP-typed packets that did not decode
  uint64_t other_packets = 0;  // valid packets of other types (ignored)
  uint64_t connects = 0;       // sessions that reached Connected
  uint64_t reconnects = 0;     // of those, the ones after a lost link
  uint64_t link_losses = 0;
  uint64_t left_open_recoveries = 0;  // SIPs seen while syncing: CLOSE and resync
  uint64_t sync_failures = 0;         // link settings that got no sync answer
  uint64_t write_errors = 0;
};

class Session {
 public:
  using Clock = std::chrono::steady_clock;
  struct Listener {
    std::function<void(const arcos::RobotIdentity&, Clock::time_point)> connected;
    std::function<void(const arcos::StandardSip&, Clock::time_point)> sip;
    std::function<void(const std::string& reason, Clock::time_point)> link_lost;
    std::function<void(const std::string& line)> log;  // notable events, one line each
  };

  Session(ByteLink& link, SessionConfig config, Listener listener);
  ~Session();

  // Does what is due at `now`: opens the link when it is time, reads and handles every packet
  // available, retransmits syncs, sends PULSE, detects a silent link. Never blocks longer than
  // the link's connect timeout (and only while opening).
  void tick(Clock::time_point now);

  // When tick() next has a timer of its own to serve (open the link, retry a sync, give up on the
  // first SIP, send PULSE, call a silent link dropped); bytes arriving on fd() aside. A time in
  // the past means now; Clock::time_point::max() means never (closed).
  Clock::time_point next_deadline() const;

  // Sends a command (payload, unframed) when the session is open (Opening or Connected); false
  // otherwise or when the write failed (the link is then dropped).
  bool send(std::span<const uint8_t> payload, Clock::time_point now);

  // Ends the session: CLOSE when open, then closes the link. tick() does nothing afterwards.
  void close();

  SessionState state() const { return state_; }
  LinkStatus link_status() const;
  bool is_open() const {
    return state_ == SessionState::Opening || state_ == SessionState::Connected;
  }
  const std::optional<arcos::RobotIdentity>& identity() const { return identity_; }
  const SessionStats& stats() const { return stats_; }
  const arcos::ParserStats& parser_stats() const { return parser_.stats(); }
  // Packets from the robot dropped: framing, checksum, truncation, undecodable SIPs.
  uint64_t bad_packets() const { return parser_.stats().dropped() + stats_.bad_sips; }
  std::chrono::milliseconds current_backoff() const { return backoff_; }
  int fd() const { return link_.fd(); }

 private:
  void open_link(Clock::time_point now);
  void start_sync(Clock::time_point now);
  void send_sync(Clock::time_point now);
  void handle(const std::vector<uint8_t>& payload, Clock::time_point now);
  void handle_sip(std::span<const uint8_t> payload, Clock::time_point now);
  void drop(const std::string& reason, Clock::time_point now);
  bool write(std::span<const uint8_t> payload, Clock::time_point now);
  void log(const std::string& line) const;

  ByteLink& link_;
  SessionConfig config_;
  Listener listener_;
  arcos::PacketParser parser_;
  SessionState state_ = SessionState::Idle;
  int sync_step_ = 0;  // 0..2: the sync packet sent and awaited
  int sync_attempt_ = 0;
  Clock::time_point deadline_{};  // sync echo / first SIP / retry time
  Clock::time_point last_sip_{};
  Clock::time_point last_pulse_{};
  std::chrono::milliseconds backoff_;
  bool ever_connected_ = false;
  std::optional<arcos::RobotIdentity> identity_;
  SessionStats stats_;
};

}  // namespace pmesh::sip_bridge
