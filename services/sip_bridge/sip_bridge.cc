#include "services/sip_bridge/sip_bridge.h"

#include <spdlog/spdlog.h>

#include <vector>

#include "idl/runtime/clock.h"
#include "idl/runtime/matched_writers.h"
#include "idl/runtime/reader.h"
#include "idl/runtime/writer.h"
#include "idl/service/executor.h"
#include "services/sip_bridge/command_ownership.h"
#include "services/sip_bridge/idl_conversion.h"
#include "services/sip_bridge/serial_link.h"
#include "services/sip_bridge/tcp_link.h"

namespace pmesh::sip_bridge {

std::unique_ptr<ByteLink> make_link(const LinkOptions& options) {
  if (!options.serial.empty()) return std::make_unique<SerialLink>(options.serial, options.baud);
  return std::make_unique<TcpLink>(parse_tcp_endpoint(options.tcp));
}

namespace {

// The core's output, converted (idl_conversion.h) and written to DDS.
class DdsSink : public BridgeSink {
 public:
  explicit DdsSink(Participant& participant) : sonar_(participant), state_(participant) {}
  void publish_sonar(const SonarScanData& scan) override {
    pmesh_SonarScan out;
    to_idl(scan, readings_, out);
    sonar_.write(out);
  }
  void publish_state(const RobotStateData& state) override {
    pmesh_RobotState out = to_idl(state);
    state_.write(out);
  }

 private:
  Writer<pmesh_SonarScan> sonar_;
  Writer<pmesh_RobotState> state_;
  std::vector<pmesh_SonarReading> readings_;  // the scan's readings, reused for every SIP
};

}  // namespace

class SipBridge::Impl {
 public:
  Impl(Participant& participant, BridgeConfig config, std::unique_ptr<ByteLink> link,
       std::function<void(LinkStatus, const std::string&)> on_link)
      : link_(std::move(link)),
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
    EventLoop& loop = executor_.loop();
    // The core's own timers (sync retries, PULSE, silent link, command watchdog, idle state):
    // one deadline, moved after every event, since commands and bytes move it.
    timer_ = loop.add_deadline(EventLoop::Clock::time_point{}, [this](EventLoop::TimePoint now) {
      core_.tick(now, now_ns());
      report_link();
      return core_.next_deadline();
    });
    // Bytes from the robot; the fd changes when the link reconnects.
    loop.add_fd([this] { return core_.fd(); },
                [this](EventLoop::TimePoint now) {
                  core_.tick(now, now_ns());
                  after_event();
                });
    executor_.add_reader(commands_,
                         [this](const pmesh_WheelCommand& c, const dds_sample_info_t& info) {
                           note_owner(info.publication_handle);
                           core_.command(from_idl(c), std::chrono::steady_clock::now(), now_ns());
                           after_event();
                         });
    // Once a second: who could drive, and whether two of them tie at the top strength.
    loop.add_periodic(std::chrono::seconds(1), [this](EventLoop::TimePoint) { check_writers(); });
    spdlog::info("sip-bridge: robot link {}, command timeout {} ms, command lifespan {} ms",
                 link_->describe(), core_.gate().config().timeout.count() / 1000000,
                 core_.gate().config().lifespan.count() / 1000000);
  }

  static BridgeConfig with_lifespan(BridgeConfig config, const QosSettings& qos) {
    // Commands older than the topic's lifespan are ignored by the core too (DDS drops expired
    // samples only on its own clock and only for samples not yet read).
    if (qos.lifespan) config.commands.lifespan = *qos.lifespan;
    return config;
  }

  int run() {
    executor_.spin();
    core_.shutdown(std::chrono::steady_clock::now(), now_ns());
    return 0;
  }

  void stop() { executor_.stop(); }

 private:
  void after_event() {
    report_link();
    executor_.loop().reschedule(timer_, core_.next_deadline());
  }

  void report_link() {
    const LinkStatus status = core_.session().link_status();
    if (status == reported_) return;
    reported_ = status;
    if (on_link_) on_link_(status, link_->describe());
    spdlog::info("link {}: {}", link_->describe(), to_string(status));
  }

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

  void check_writers() {
    std::vector<WriterInfo> writers;
    for (const MatchedWriter& w : matched_writers(commands_.handle()))
      writers.push_back({w.handle, w.guid, w.strength});
    if (const auto warning = ownership_.on_writers(writers)) spdlog::warn("{}", *warning);
  }

  std::unique_ptr<ByteLink> link_;
  std::function<void(LinkStatus, const std::string&)> on_link_;
  DdsSink sink_;
  Reader<pmesh_WheelCommand> commands_;
  BridgeCore core_;
  CommandOwnership ownership_;
  LinkStatus reported_ = LinkStatus::Disconnected;
  EventLoop::TimerId timer_ = 0;
  Executor executor_;  // last: its listeners go first
};

SipBridge::SipBridge(Participant& participant, BridgeConfig config, std::unique_ptr<ByteLink> link,
                     std::function<void(LinkStatus, const std::string&)> on_link)
    : impl_(std::make_unique<Impl>(participant, config, std::move(link), std::move(on_link))) {}

SipBridge::~SipBridge() = default;

int SipBridge::run() {
  return impl_->run();
}

void SipBridge::stop() {
  impl_->stop();
}

}  // namespace pmesh::sip_bridge
