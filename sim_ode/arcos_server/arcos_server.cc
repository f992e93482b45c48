#include "sim_ode/arcos_server/arcos_server.h"

#include <spdlog/spdlog.h>
#include <termios.h>

#include <optional>
#include <stdexcept>
#include <vector>

#include "idl/posix/fd_io.h"
#include "idl/posix/pseudo_terminal.h"
#include "idl/posix/tcp_socket.h"
#include "services/arcos/command.h"
#include "services/arcos/config_packet.h"
#include "services/arcos/packet.h"
#include "services/arcos/packet_parser.h"
#include "sim_ode/arcos_server/internal/config_builder.h"
#include "sim_ode/arcos_server/internal/sip_builder.h"

namespace pmesh::sim {

using posix::IoStatus;
using posix::UniqueFd;
using std::chrono::nanoseconds;

namespace {

// Output waiting for a slow reader is capped; past it whole packets are dropped (never parts of
// one, which would break the framing).
constexpr std::size_t kMaxPendingOutput = 64 * 1024;

// Where a link is in the connection sequence.
enum class Sync { WantSync0, WantSync1, WantSync2, Ready, Open };

struct Link {
  UniqueFd fd;
  bool socket = true;
  bool peer_present = false;  // pty: someone has the slave open
  Sync sync = Sync::WantSync0;
  arcos::PacketParser parser;
  std::vector<uint8_t> out;
  std::size_t out_sent = 0;        // bytes of `out` already written
  nanoseconds last_valid_wall{0};  // wall clock: connected, or the last well-formed command
  std::string peer;                // TCP: the client's address, for the log
};

}  // namespace

class ArcosServer::Impl {
 public:
  Impl(ArcosServerConfig config, RobotPort& robot) : config_(std::move(config)), robot_(robot) {
    if (config_.sip_period.count() <= 0) {
      throw std::invalid_argument("ARCOS server: the SIP period must be positive");
    }
    listener_ = posix::open_listener(config_.bind_address, config_.port, "ARCOS server");
    port_ = posix::bound_port(listener_.get());
    if (!config_.pty_link.empty()) {
      posix::PseudoTerminal pty = posix::open_pseudo_terminal(config_.pty_link, "ARCOS server pty");
      pty_path_ = pty.slave_path;
      pty_.emplace();
      pty_->fd = std::move(pty.master);
      pty_->socket = false;
    }
  }

  ~Impl() {
    // Leaving with a session open: the robot must not drive on by itself.
    if (client_open()) robot_.stop();
  }

  void poll(nanoseconds now) {
    now_ = now;
    if (tcp_) service(*tcp_);
    if (tcp_ && !tcp_->fd.valid()) end_tcp();
    drop_quiet_client();
    accept_clients();
    if (pty_) service(*pty_);
    run_watchdog();
    send_sips_if_due();
    if (tcp_) flush(*tcp_);
    if (pty_) flush(*pty_);
    if (tcp_ && !tcp_->fd.valid()) end_tcp();
    refresh_parser_stats();
  }

  uint16_t port() const { return port_; }
  std::string pty_path() const { return pty_path_; }
  bool client_open() const {
    return (tcp_ && tcp_->sync == Sync::Open) || (pty_ && pty_->sync == Sync::Open);
  }
  const ArcosServerStats& stats() const { return stats_; }

 private:
  nanoseconds wall_now() const {
    if (config_.wall_clock) return config_.wall_clock();
    return std::chrono::duration_cast<nanoseconds>(
        std::chrono::steady_clock::now().time_since_epoch());
  }

  void accept_clients() {
    for (;;) {
      UniqueFd fd = posix::accept_client(listener_.get());
      if (!fd.valid()) return;
      if (tcp_) {
        ++stats_.refused_connections;  // closed by fd's destructor: the client sees EOF
        spdlog::warn("ARCOS server: refused client {}: {} holds the session",
                     posix::peer_name(fd.get()), tcp_->peer);
        continue;
      }
      ++stats_.connections;
      tcp_.emplace();
      tcp_->peer = posix::peer_name(fd.get());
      tcp_->fd = std::move(fd);
      tcp_->peer_present = true;
      tcp_->last_valid_wall = wall_now();
      spdlog::info("ARCOS server: client {} connected", tcp_->peer);
    }
  }

  // A TCP client that stays quiet loses the session, so that it cannot lock the robot away.
  void drop_quiet_client() {
    if (!tcp_ || !tcp_->fd.valid()) return;
    const bool open = tcp_->sync == Sync::Open;
    const nanoseconds limit = open ? config_.open_idle_timeout : config_.idle_timeout;
    if (limit.count() <= 0) return;
    const nanoseconds quiet = wall_now() - tcp_->last_valid_wall;
    if (quiet < limit) return;
    spdlog::warn("ARCOS server: dropped client {}: {} for {:.1f} s", tcp_->peer,
                 open ? "no command after OPEN" : "no valid packet", quiet.count() * 1e-9);
    ++stats_.idle_drops;
    tcp_->fd.reset();
    end_tcp();
  }

  // Reads what the link has and handles every complete packet.
  void service(Link& link) {
    std::vector<uint8_t> bytes;
    uint8_t chunk[4096];
    for (int rounds = 0; rounds < 16; ++rounds) {  // bounded: a flood cannot stall the simulation
      const posix::IoResult r =
          posix::read_some(link.fd.get(), chunk, posix::ZeroRead::EndOfStream);
      bytes.insert(bytes.end(), chunk, chunk + r.bytes);
      if (r.broken()) {
        hung_up(link);
        break;
      }
      if (!link.socket && !link.peer_present) {
        // A new peer on the pty; what we queued for the old one is not its business.
        link.peer_present = true;
        link.out.clear();
        link.out_sent = 0;
        ::tcflush(link.fd.get(), TCOFLUSH);
      }
      if (r.status == IoStatus::WouldBlock || r.bytes == 0) break;
    }
    if (!bytes.empty()) link.parser.feed(bytes);
    while (auto payload = link.parser.next())
      handle_packet(link, *payload);
  }

  void hung_up(Link& link) {
    if (link.socket) {
      link.fd.reset();
      return;
    }
    if (link.peer_present) {
      ++stats_.disconnects;
      robot_.stop();
      link.parser.reset();
      link.out.clear();
      link.out_sent = 0;
    }
    link.peer_present = false;
  }

  void end_tcp() {
    ++stats_.disconnects;
    robot_.stop();
    retire_parser_stats(tcp_->parser.stats());
    tcp_.reset();
  }

  void handle_packet(Link& link, const std::vector<uint8_t>& payload) {
    const std::optional<arcos::Command> cmd = arcos::parse_command(payload);
    if (!cmd) {
      ++stats_.malformed_commands;
      return;
    }
    ++stats_.commands;
    if (link.socket) link.last_valid_wall = wall_now();
    if (link.sync != Sync::Open) {
      handle_sync(link, *cmd);
      return;
    }
    last_command_ = now_;
    watchdog_tripped_ = false;
    handle_open(link, *cmd);
  }

  void handle_sync(Link& link, const arcos::Command& cmd) {
    switch (cmd.number) {
      case arcos::kSync0:
        send(link, arcos::command_payload(arcos::kSync0));
        link.sync = Sync::WantSync1;
        return;
      case arcos::kSync1:
        if (link.sync == Sync::WantSync1) {
          send(link, arcos::command_payload(arcos::kSync1));
          link.sync = Sync::WantSync2;
        } else if (link.sync == Sync::Ready) {
          open(link);  // OPEN is command 1 too
        } else {
          link.sync = Sync::WantSync0;
        }
        return;
      case arcos::kSync2:
        if (link.sync == Sync::WantSync2) {
          send(link, arcos::sync2_reply_payload(config_.robot_name, config_.robot_type,
                                                config_.robot_subtype));
          link.sync = Sync::Ready;
        } else {
          link.sync = Sync::WantSync0;  // CLOSE, or SYNC2 out of order: start again
        }
        return;
      default:
        ++stats_.unknown_commands;  // nothing moves before OPEN
        return;
    }
  }

  void open(Link& link) {
    link.sync = Sync::Open;
    last_command_ = now_;
    watchdog_tripped_ = false;
    if (!sip_due_) sip_due_ = now_;  // the first SIP right away, then every period
  }

  void close(Link& link) {
    link.sync = Sync::WantSync0;
    robot_.stop();
  }

  // An integer argument, or nullopt (counted as malformed) when the command came without one.
  std::optional<int> int_arg(const arcos::Command& cmd) {
    if (cmd.arg == arcos::Command::Arg::Int) return cmd.value;
    ++stats_.malformed_commands;
    --stats_.commands;
    return std::nullopt;
  }

  void handle_open(Link& link, const arcos::Command& cmd) {
    using arcos::Cmd;
    switch (static_cast<Cmd>(cmd.number)) {
      case Cmd::Pulse:
      case Cmd::Open:
        return;
      case Cmd::Close:
        close(link);
        return;
      case Cmd::Stop:
        robot_.stop();
        return;
      case Cmd::EStop:
        robot_.emergency_stop();
        return;
      case Cmd::SetO:
        robot_.reset_odometry();
        return;
      case Cmd::Enable:
        if (auto v = int_arg(cmd)) robot_.enable_motors(*v != 0);
        return;
      case Cmd::Sonar:
        if (auto v = int_arg(cmd)) robot_.enable_sonar(*v != 0);
        return;
      case Cmd::Vel:
        if (auto v = int_arg(cmd)) robot_.set_velocity(*v);
        return;
      case Cmd::RVel:
      case Cmd::Rotate:
        if (auto v = int_arg(cmd)) robot_.set_rotational_velocity(*v);
        return;
      case Cmd::Head:
        if (auto v = int_arg(cmd)) robot_.set_heading(*v);
        return;
      case Cmd::DHead:
        if (auto v = int_arg(cmd)) robot_.turn_by(*v);
        return;
      case Cmd::Move:
        if (auto v = int_arg(cmd)) robot_.move_distance(*v);
        return;
      case Cmd::Config:  // ARIA sends an integer argument that means nothing
        send(link, arcos::encode_config_packet(
                       internal::build_config(config_, robot_.motion_settings())));
        ++stats_.config_packets;
        return;
      case Cmd::Vel2:
        if (auto v = int_arg(cmd)) {
          const arcos::Vel2Wheels w = arcos::vel2_wheels(*v);
          robot_.set_wheel_velocities(w.left * config_.vel2_divisor,
                                      w.right * config_.vel2_divisor);
        }
        return;
      case Cmd::SetA:
        if (auto v = int_arg(cmd)) robot_.set_translational_accel(*v);
        return;
      case Cmd::SetV:
        if (auto v = int_arg(cmd)) robot_.set_max_velocity(*v);
        return;
      case Cmd::SetRv:
        if (auto v = int_arg(cmd)) robot_.set_max_rotational_velocity(*v);
        return;
      case Cmd::SetRa:
        if (auto v = int_arg(cmd)) robot_.set_rotational_accel(*v);
        return;
      default:
        ignore(cmd);  // IOREQUEST, ENCODER, BUMPSTALL...: accepted, ignored, logged once
        return;
    }
  }

  // A command the simulator does not implement: counted by number, named in the log once.
  void ignore(const arcos::Command& cmd) {
    ++stats_.unknown_commands;
    if (++stats_.ignored[cmd.number] == 1 && config_.log) {
      std::string line = "ARCOS command " + arcos::command_name(cmd.number) + " (" +
                         std::to_string(cmd.number) + ") is not simulated: ignored";
      config_.log(line);
    }
  }

  void run_watchdog() {
    if (!client_open() || watchdog_tripped_ || config_.watchdog.count() <= 0) return;
    if (now_ - last_command_ >= config_.watchdog) {
      robot_.stop();
      ++stats_.watchdog_stops;
      watchdog_tripped_ = true;
    }
  }

  void send_sips_if_due() {
    if (!client_open()) {
      sip_due_.reset();
      return;
    }
    if (!sip_due_ || now_ < *sip_due_) return;
    // One telemetry sample per SIP period, shared by every open link.
    const RobotTelemetry t = robot_.take_telemetry();
    const arcos::StandardSip sip = internal::build_sip(t, {config_.dist_conv_factor});
    const std::vector<uint8_t> payload = arcos::encode_sip(sip);
    if (tcp_ && tcp_->sync == Sync::Open) send(*tcp_, payload);
    if (pty_ && pty_->sync == Sync::Open && pty_->peer_present) send(*pty_, payload);
    ++stats_.sips_sent;
    *sip_due_ += config_.sip_period;
    if (*sip_due_ <= now_) *sip_due_ = now_ + config_.sip_period;  // fell behind: no burst
  }

  void send(Link& link, const std::vector<uint8_t>& payload) {
    const std::vector<uint8_t> packet = arcos::frame_packet(payload);
    if (link.out.size() - link.out_sent + packet.size() > kMaxPendingOutput) return;
    link.out.insert(link.out.end(), packet.begin(), packet.end());
  }

  void flush(Link& link) {
    if (!link.fd.valid() || link.out_sent >= link.out.size()) return;
    if (!link.socket && !link.peer_present) return;
    const posix::IoResult r =
        posix::write_some(link.fd.get(), std::span(link.out).subspan(link.out_sent),
                          link.socket ? posix::Channel::Socket : posix::Channel::Other);
    link.out_sent += r.bytes;
    if (link.out_sent == link.out.size()) {
      link.out.clear();
      link.out_sent = 0;
    }
    if (r.broken()) hung_up(link);
  }

  void retire_parser_stats(const arcos::ParserStats& s) {
    retired_.garbage_bytes += s.garbage_bytes;
    retired_.bad_checksums += s.bad_checksums;
    retired_.bad_lengths += s.bad_lengths;
    retired_.truncated += s.truncated;
  }

  void refresh_parser_stats() {
    arcos::ParserStats sum = retired_;
    for (const std::optional<Link>* l : {&tcp_, &pty_}) {
      if (!*l) continue;
      const arcos::ParserStats& s = (*l)->parser.stats();
      sum.garbage_bytes += s.garbage_bytes;
      sum.bad_checksums += s.bad_checksums;
      sum.bad_lengths += s.bad_lengths;
      sum.truncated += s.truncated;
    }
    stats_.garbage_bytes = sum.garbage_bytes;
    stats_.bad_checksums = sum.bad_checksums;
    stats_.bad_lengths = sum.bad_lengths;
    stats_.truncated = sum.truncated;
  }

  ArcosServerConfig config_;
  RobotPort& robot_;
  UniqueFd listener_;
  uint16_t port_ = 0;
  std::string pty_path_;
  std::optional<Link> tcp_;
  std::optional<Link> pty_;
  nanoseconds now_{0};
  nanoseconds last_command_{0};
  bool watchdog_tripped_ = false;
  std::optional<nanoseconds> sip_due_;
  arcos::ParserStats retired_;
  ArcosServerStats stats_;
};

ArcosServer::ArcosServer(ArcosServerConfig config, RobotPort& robot)
    : impl_(std::make_unique<Impl>(std::move(config), robot)) {}
ArcosServer::~ArcosServer() = default;
void ArcosServer::poll(nanoseconds sim_time) {
  impl_->poll(sim_time);
}
uint16_t ArcosServer::port() const {
  return impl_->port();
}
std::string ArcosServer::pty_path() const {
  return impl_->pty_path();
}
bool ArcosServer::client_open() const {
  return impl_->client_open();
}
const ArcosServerStats& ArcosServer::stats() const {
  return impl_->stats();
}

}  // namespace pmesh::sim
