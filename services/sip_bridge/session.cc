#include "services/sip_bridge/session.h"

#include <algorithm>
#include <array>

#include "services/arcos/command.h"
#include "services/arcos/packet.h"

namespace pmesh::sip_bridge {
namespace {

bool is_sip_type(uint8_t type) {
  return type == arcos::kSipStopped || type == arcos::kSipMoving;
}

}  // namespace

const char* to_string(SessionState s) {
  switch (s) {
    case SessionState::Idle:
      return "idle";
    case SessionState::Syncing:
      return "syncing";
    case SessionState::Opening:
      return "opening";
    case SessionState::Connected:
      return "connected";
    case SessionState::Backoff:
      return "backoff";
    case SessionState::Closed:
      return "closed";
  }
  return "?";
}

const char* to_string(LinkStatus s) {
  switch (s) {
    case LinkStatus::Disconnected:
      return "disconnected";
    case LinkStatus::Connecting:
      return "connecting";
    case LinkStatus::Connected:
      return "connected";
    case LinkStatus::Reconnecting:
      return "reconnecting";
  }
  return "?";
}

Session::Session(ByteLink& link, SessionConfig config, Listener listener)
    : link_(link),
      config_(config),
      listener_(std::move(listener)),
      backoff_(config.backoff_initial) {}

Session::~Session() {
  link_.close();
}

LinkStatus Session::link_status() const {
  switch (state_) {
    case SessionState::Connected:
      return LinkStatus::Connected;
    case SessionState::Closed:
      return LinkStatus::Disconnected;
    default:
      return ever_connected_ ? LinkStatus::Reconnecting : LinkStatus::Connecting;
  }
}

void Session::log(const std::string& line) const {
  if (listener_.log) listener_.log(line);
}

void Session::tick(Clock::time_point now) {
  if (state_ == SessionState::Closed) return;
  if (state_ == SessionState::Idle || state_ == SessionState::Backoff) {
    if (state_ == SessionState::Idle || now >= deadline_) open_link(now);
    return;
  }

  // Read everything there is; a link error drops the session.
  std::array<uint8_t, 1024> buffer;
  for (;;) {
    std::string error;
    const long n = link_.read_some(buffer, error);
    if (n < 0) {
      drop(error, now);
      return;
    }
    if (n == 0) break;
    parser_.feed(std::span<const uint8_t>(buffer.data(), static_cast<std::size_t>(n)));
    while (auto payload = parser_.next()) {
      handle(*payload, now);
      if (state_ == SessionState::Backoff || state_ == SessionState::Closed) return;
    }
    if (static_cast<std::size_t>(n) < buffer.size()) break;
  }

  switch (state_) {
    case SessionState::Syncing:
      if (now >= deadline_) {
        if (++sync_attempt_ < config_.sync_attempts) {
          sync_step_ = 0;  // a robot that lost a step answers SYNC0 again
          send_sync(now);
        } else if (link_.try_next_setting()) {
          ++stats_.sync_failures;
          log("no answer to the sync; trying " + link_.describe());
          start_sync(now);
        } else {
          ++stats_.sync_failures;
          drop("no answer to the sync from " + link_.describe(), now);
        }
      }
      break;
    case SessionState::Opening:
      if (now >= deadline_) drop("no SIP after OPEN from " + link_.describe(), now);
      break;
    case SessionState::Connected:
      if (now - last_sip_ >= config_.sip_timeout) {
        drop("no SIP for " + std::to_string(config_.sip_timeout.count()) + " ms from " +
                 link_.describe(),
             now);
      } else if (now - last_pulse_ >= config_.pulse_period) {
        const auto pulse = arcos::command_payload(arcos::Cmd::Pulse);
        if (write(pulse, now)) last_pulse_ = now;
      }
      break;
    default:
      break;
  }
}

Session::Clock::time_point Session::next_deadline() const {
  switch (state_) {
    case SessionState::Idle:
      return Clock::time_point{};  // open at once
    case SessionState::Backoff:
    case SessionState::Syncing:
    case SessionState::Opening:
      return deadline_;
    case SessionState::Connected:
      return std::min(last_sip_ + config_.sip_timeout, last_pulse_ + config_.pulse_period);
    case SessionState::Closed:
      break;
  }
  return Clock::time_point::max();
}

void Session::open_link(Clock::time_point now) {
  std::string error;
  if (!link_.open(config_.connect_timeout, error)) {
    drop(error, now);
    return;
  }
  parser_.reset();
  start_sync(now);
}

void Session::start_sync(Clock::time_point now) {
  state_ = SessionState::Syncing;
  sync_step_ = 0;
  sync_attempt_ = 0;
  send_sync(now);
}

void Session::send_sync(Clock::time_point now) {
  const uint8_t sync[] = {static_cast<uint8_t>(arcos::kSync0 + sync_step_)};
  deadline_ = now + config_.sync_timeout;
  write(sync, now);
}

void Session::handle(const std::vector<uint8_t>& payload, Clock::time_point now) {
  if (payload.empty()) return;
  const uint8_t type = payload[0];
  if (state_ == SessionState::Syncing) {
    if (is_sip_type(type)) {
      // The robot is still open from an earlier client (services/arcos/README.md, "Connecting").
      ++stats_.left_open_recoveries;
      log("robot was left open (SIP while syncing): CLOSE and sync again");
      const auto close = arcos::command_payload(arcos::Cmd::Close);
      if (!write(close, now)) return;
      start_sync(now);
      return;
    }
    if (payload.size() == 1 && type == sync_step_ && sync_step_ < 2) {
      ++sync_step_;
      send_sync(now);
      return;
    }
    if (sync_step_ == 2 && type == arcos::kSync2) {
      identity_ = arcos::parse_sync2_reply(payload);
      if (!identity_) {
        identity_ = arcos::RobotIdentity{};
        log("SYNC2 answer without a readable identity; going on");
      }
      for (const auto& cmd :
           {arcos::command_payload(arcos::Cmd::Open), arcos::command_payload(arcos::Cmd::Enable, 1),
            arcos::command_payload(arcos::Cmd::Sonar, 1)}) {
        if (!write(cmd, now)) return;
      }
      state_ = SessionState::Opening;
      deadline_ = now + config_.first_sip_timeout;
      last_pulse_ = now;
      return;
    }
    return;  // a stray echo from an earlier attempt
  }
  if (is_sip_type(type)) {
    handle_sip(payload, now);
    return;
  }
  ++stats_.other_packets;
}

void Session::handle_sip(std::span<const uint8_t> payload, Clock::time_point now) {
  std::string error;
  auto sip = arcos::decode_sip(payload, &error);
  if (!sip) {
    ++stats_.bad_sips;
    return;
  }
  ++stats_.sips;
  last_sip_ = now;
  if (state_ == SessionState::Opening) {
    state_ = SessionState::Connected;
    ++stats_.connects;
    if (ever_connected_) ++stats_.reconnects;
    ever_connected_ = true;
    backoff_ = config_.backoff_initial;
    log("connected to " + link_.describe() + " (" + identity_->name + ", " + identity_->type + " " +
        identity_->subtype + ")");
    if (listener_.connected) listener_.connected(*identity_, now);
  }
  if (listener_.sip) listener_.sip(*sip, now);
}

bool Session::send(std::span<const uint8_t> payload, Clock::time_point now) {
  if (!is_open()) return false;
  return write(payload, now);
}

bool Session::write(std::span<const uint8_t> payload, Clock::time_point now) {
  const auto packet = arcos::frame_packet(payload);
  std::string error;
  if (!link_.write_all(packet, error)) {
    ++stats_.write_errors;
    drop(error, now);
    return false;
  }
  return true;
}

void Session::drop(const std::string& reason, Clock::time_point now) {
  const bool was_up = state_ == SessionState::Connected || state_ == SessionState::Opening;
  link_.close();
  parser_.reset();
  state_ = SessionState::Backoff;
  deadline_ = now + backoff_;
  log(reason + "; retrying in " + std::to_string(backoff_.count()) + " ms");
  backoff_ = std::min(backoff_ * 2, config_.backoff_max);
  if (was_up) {
    ++stats_.link_losses;
    if (listener_.link_lost) listener_.link_lost(reason, now);
  }
}

void Session::close() {
  if (state_ == SessionState::Closed) return;
  if (is_open()) {
    const auto packet = arcos::frame_packet(arcos::command_payload(arcos::Cmd::Close));
    std::string error;
    link_.write_all(packet, error);  // best effort: the link may already be gone
  }
  link_.close();
  state_ = SessionState::Closed;
}

}  // namespace pmesh::sip_bridge
