#include "services/sip_bridge/sip_bridge.h"

#include <poll.h>
#include <spdlog/spdlog.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <stdexcept>
#include <vector>

#include "idl/runtime/clock.h"
#include "idl/runtime/matched_writers.h"
#include "idl/runtime/reader.h"
#include "idl/runtime/writer.h"
#include "services/sip_bridge/command_ownership.h"
#include "services/sip_bridge/serial_link.h"
#include "services/sip_bridge/tcp_link.h"

namespace pmesh::sip_bridge {

std::unique_ptr<ByteLink> make_link(const LinkOptions& options) {
  if (!options.serial.empty()) return std::make_unique<SerialLink>(options.serial, options.baud);
  return std::make_unique<TcpLink>(parse_tcp_endpoint(options.tcp));
}

namespace {

const char* describe(LinkStatus s) {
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

// The core's output, written to DDS.
class DdsSink : public BridgeSink {
 public:
  explicit DdsSink(Participant& participant) : sonar_(participant), state_(participant) {}
  void publish_sonar(pmesh_SonarScan& scan) override { sonar_.write(scan); }
  void publish_state(pmesh_RobotState& state) override { state_.write(state); }

 private:
  Writer<pmesh_SonarScan> sonar_;
  Writer<pmesh_RobotState> state_;
};

}  // namespace

class SipBridge::Impl {
 public:
  Impl(Participant& participant, BridgeConfig config, std::unique_ptr<ByteLink> link,
       std::function<bool()> stop, std::function<void(LinkStatus, const std::string&)> on_link)
      : link_(std::move(link)),
        stop_(std::move(stop)),
        on_link_(std::move(on_link)),
        sink_(participant),
        commands_(participant, ReaderOptions{.qos = std::nullopt, .robot = participant.robot()}),
        core_(*link_, with_lifespan(config, commands_.qos()), sink_,
              [](BridgeCore::LogLevel level, const std::string& line) {
                if (level == BridgeCore::LogLevel::Warn) {
                  spdlog::warn("{}", line);
                } else {
                  spdlog::info("{}", line);
                }
              }) {
    wake_fd_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
    if (wake_fd_ < 0) throw std::runtime_error("sip-bridge: eventfd failed");
    // Cyclone's listener thread only wakes the loop; the loop takes the samples.
    commands_.on_data([this](Reader<pmesh_WheelCommand>&) {
      const uint64_t one = 1;
      [[maybe_unused]] const auto n = ::write(wake_fd_, &one, sizeof one);
    });
    spdlog::info("sip-bridge: robot link {}, command timeout {} ms, command lifespan {} ms",
                 link_->describe(), core_.gate().config().timeout.count() / 1000000,
                 core_.gate().config().lifespan.count() / 1000000);
  }

  ~Impl() {
    commands_.on_data(nullptr);
    if (wake_fd_ >= 0) ::close(wake_fd_);
  }

  static BridgeConfig with_lifespan(BridgeConfig config, const QosSettings& qos) {
    // Commands older than the topic's lifespan are ignored by the core too (DDS drops expired
    // samples only on its own clock and only for samples not yet read).
    if (qos.lifespan) config.commands.lifespan = *qos.lifespan;
    return config;
  }

  int run() {
    LinkStatus reported = LinkStatus::Disconnected;
    std::vector<WheelRequest> pending;
    while (!stop_()) {
      pollfd fds[2] = {{wake_fd_, POLLIN, 0}, {core_.fd(), POLLIN, 0}};
      const nfds_t n = core_.fd() >= 0 ? 2 : 1;
      // 20 ms bounds how late timers (sync retries, PULSE, watchdog) run; I/O wakes us at once.
      ::poll(fds, n, 20);
      uint64_t count = 0;
      [[maybe_unused]] const auto r = ::read(wake_fd_, &count, sizeof count);

      pending.clear();
      commands_.take_each([&](const pmesh_WheelCommand& c, const dds_sample_info_t& info) {
        pending.push_back(WheelRequest{c.left_mps, c.right_mps, c.stamp_ns});
        note_owner(info.publication_handle);
      });
      const auto now = std::chrono::steady_clock::now();
      check_writers(now);
      const int64_t wall = now_ns();
      for (const WheelRequest& request : pending)
        core_.command(request, now, wall);
      core_.tick(now, wall);

      const LinkStatus status = core_.session().link_status();
      if (status != reported) {
        reported = status;
        if (on_link_) on_link_(status, link_->describe());
        spdlog::info("link {}: {}", link_->describe(), describe(status));
      }
    }
    core_.shutdown(std::chrono::steady_clock::now(), now_ns());
    return 0;
  }

 private:
  // Exclusive ownership has DDS deliver one writer's commands at a time; a new one is logged.
  void note_owner(uint64_t writer) {
    if (!ownership_.on_command(writer)) return;
    if (ownership_.owner_changes() == 0) {
      spdlog::info("WheelCommand from {}", ownership_.describe(writer));
    } else {
      spdlog::warn("WheelCommand owner changed to {} ({} change{} so far)",
                   ownership_.describe(writer), ownership_.owner_changes(),
                   ownership_.owner_changes() == 1 ? "" : "s");
    }
  }

  // Once a second: who could drive, and whether two of them tie at the top strength.
  void check_writers(std::chrono::steady_clock::time_point now) {
    if (now < next_writer_check_) return;
    next_writer_check_ = now + std::chrono::seconds(1);
    std::vector<WriterInfo> writers;
    for (const MatchedWriter& w : matched_writers(commands_.handle()))
      writers.push_back({w.handle, w.guid, w.strength});
    if (const auto warning = ownership_.on_writers(writers)) spdlog::warn("{}", *warning);
  }

  std::unique_ptr<ByteLink> link_;
  std::function<bool()> stop_;
  std::function<void(LinkStatus, const std::string&)> on_link_;
  DdsSink sink_;
  Reader<pmesh_WheelCommand> commands_;
  BridgeCore core_;
  CommandOwnership ownership_;
  std::chrono::steady_clock::time_point next_writer_check_{};
  int wake_fd_ = -1;
};

SipBridge::SipBridge(Participant& participant, BridgeConfig config, std::unique_ptr<ByteLink> link,
                     std::function<bool()> stop_requested,
                     std::function<void(LinkStatus, const std::string&)> on_link)
    : impl_(std::make_unique<Impl>(participant, config, std::move(link), std::move(stop_requested),
                                   std::move(on_link))) {}

SipBridge::~SipBridge() = default;

int SipBridge::run() {
  return impl_->run();
}

}  // namespace pmesh::sip_bridge
