#include "services/fuzzy_controller/controller_service.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <optional>
#include <vector>

#include "ControllerTrace.h"
#include "RobotState.h"
#include "SonarScan.h"
#include "StereoObstacle.h"
#include "WheelCommand.h"
#include "idl/runtime/clock.h"
#include "idl/runtime/idl_fields.h"
#include "idl/runtime/reader.h"
#include "idl/runtime/writer.h"
#include "idl/service/executor.h"
#include "services/fuzzy_controller/map_image.h"

namespace pmesh::fuzzy {
namespace {

constexpr const char* kSource = "fuzzy-controller";

SonarSnapshot snapshot_of(const pmesh_SonarScan& scan) {
  SonarSnapshot s;
  s.seq = scan.seq;
  s.stamp_ns = scan.stamp_ns;
  s.max_range_m = scan.max_range_m;
  s.beam_width_rad = scan.beam_width_rad;
  for (const pmesh_SonarReading& r : elements_of(scan.readings)) {
    s.readings.push_back({r.index, r.range_m, r.echo, r.age_s, r.x_m, r.y_m, r.heading_rad});
  }
  return s;
}

StereoSnapshot snapshot_of(const pmesh_StereoObstacle& o) {
  return {o.seq, o.stamp_ns, o.obstacle, o.front_distance_m, o.too_near};
}

pmesh_InputSource source_of(Source s) {
  switch (s) {
    case Source::Sonar:
      return pmesh_SOURCE_SONAR;
    case Source::Stereo:
      return pmesh_SOURCE_STEREO;
    case Source::None:
      break;
  }
  return pmesh_SOURCE_NONE;
}

pmesh_ControllerMode mode_of(Mode m) {
  switch (m) {
    case Mode::Normal:
      return pmesh_MODE_NORMAL;
    case Mode::Degraded:
      return pmesh_MODE_DEGRADED;
    case Mode::Emergency:
      return pmesh_MODE_EMERGENCY;
    case Mode::Stopped:
      break;
  }
  return pmesh_MODE_STOPPED;
}

// Writes one decision as a WheelCommand and a ControllerTrace.
class Publisher {
 public:
  explicit Publisher(Participant& participant) : command_(participant), trace_(participant) {}

  void publish(const Decision& d, int64_t received_ns = 0) {
    pmesh_WheelCommand command{};
    command.left_mps = static_cast<float>(d.left_mps);
    command.right_mps = static_cast<float>(d.right_mps);
    set_text(command.source, kSource);
    const WriteStamp written = command_.write(command);

    pmesh_ControllerTrace trace{};
    trace.stamp_ns = written.stamp_ns;
    trace.sonar_seq = d.sonar_seq;
    trace.stereo_seq = d.stereo_seq;
    trace.left_front_m = static_cast<float>(d.inputs.left_front.value_m);
    trace.right_front_m = static_cast<float>(d.inputs.right_front.value_m);
    trace.front_m = static_cast<float>(d.inputs.front.value_m);
    trace.left_front_source = source_of(d.inputs.left_front.source);
    trace.right_front_source = source_of(d.inputs.right_front.source);
    trace.front_source = source_of(d.inputs.front.source);
    trace.fuzzy_left_mps = static_cast<float>(d.fuzzy_left_mps);
    trace.fuzzy_right_mps = static_cast<float>(d.fuzzy_right_mps);
    trace.left_mps = command.left_mps;
    trace.right_mps = command.right_mps;
    trace.mode = mode_of(d.mode);
    set_text(trace.reason, d.reason);
    trace.inference_time_s = static_cast<float>(d.inference_time_s);
    rules_.resize(std::min<std::size_t>(d.rules.size(), 128));
    for (std::size_t i = 0; i < rules_.size(); ++i) {
      set_text(rules_[i].rule, d.rules[i].rule);
      rules_[i].degree = static_cast<float>(d.rules[i].degree);
    }
    borrow_into(trace.rules, std::span(rules_));
    trace.sonar_received_ns = received_ns;
    trace_.write(trace);
  }

  // Waits until the readers acknowledged what was written (the last stop must arrive).
  void flush(std::chrono::milliseconds timeout) {
    command_.wait_for_acks(timeout);
    trace_.wait_for_acks(timeout);
  }

 private:
  Writer<pmesh_WheelCommand> command_;
  Writer<pmesh_ControllerTrace> trace_;
  std::vector<pmesh_RuleActivation> rules_;
};

}  // namespace

namespace {

ControllerConfig with_scan_timeout(ControllerConfig config, double scan_timeout_s) {
  config.watchdog.scan_timeout_s = scan_timeout_s;
  return config;
}

// A deadline on the mesh clock (ns since the epoch), as a time on the loop's clock.
EventLoop::TimePoint loop_time(int64_t deadline_ns) {
  return EventLoop::Clock::now() + std::chrono::nanoseconds(deadline_ns - now_ns());
}

}  // namespace

FuzzyControllerService::FuzzyControllerService(ServiceContext& context, ServiceConfig config,
                                               FuzzyEngine engine)
    : context_(context),
      config_(std::move(config)),
      core_(std::move(engine), with_scan_timeout(config_.controller, config_.scan_timeout_s)) {}

void FuzzyControllerService::report(const Decision& d) {
  if (!d.goal_event.empty()) spdlog::info("goal mode: {}", d.goal_event);
  // Log mode changes only, not every step.
  if (d.mode != last_mode_ || (d.mode == Mode::Stopped && d.reason != last_reason_)) {
    spdlog::info("mode {}: {}", to_string(d.mode), d.reason);
    context_.set_state(d.mode == Mode::Normal || d.mode == Mode::Degraded ? pmesh_SERVICE_RUNNING
                                                                          : pmesh_SERVICE_DEGRADED,
                       std::string(to_string(d.mode)) + ": " + d.reason);
    last_mode_ = d.mode;
    last_reason_ = d.reason;
  }
}

void FuzzyControllerService::dump_map(const std::string& name) {
  const RouteGuide* guide = core_.route_guide();
  if (config_.map_dump_dir.empty() || guide == nullptr || dump_failed_) return;
  MapImageContent content;
  content.pose = core_.pose();
  if (!content.pose) return;  // nothing seen yet: the first picture waits for a pose
  content.map = &guide->map();
  content.route = &guide->route();
  if (config_.controller.goal)
    content.goal = RoutePoint{config_.controller.goal->x_m, config_.controller.goal->y_m};
  const std::string error = write_map_image(content, config_.map_dump_dir + "/" + name);
  if (!error.empty()) {
    spdlog::warn("--map-dump: {}; no more map pictures this run", error);
    dump_failed_ = true;
  }
}

int FuzzyControllerService::run() {
  Participant& participant = context_.participant();
  const std::string robot = context_.robot();
  Reader<pmesh_SonarScan> sonar(participant, {.qos = std::nullopt, .robot = robot});
  std::optional<Reader<pmesh_StereoObstacle>> stereo;
  if (config_.use_stereo) {
    stereo.emplace(
        participant,
        ReaderOptions{.qos = std::nullopt,
                      .robot = config_.stereo_robot.empty() ? robot : config_.stereo_robot});
  }
  // Goal-seeking mode: the odometry pose from RobotState (its age judged on arrival here).
  std::optional<Reader<pmesh_RobotState>> odometry;
  if (config_.controller.goal)
    odometry.emplace(participant, ReaderOptions{.qos = std::nullopt, .robot = robot});
  Publisher publisher(participant);
  Executor executor;
  if (odometry)
    executor.add_reader(*odometry, [&](const pmesh_RobotState& s, const dds_sample_info_t&) {
      core_.on_odometry({now_ns(), s.x_m, s.y_m, s.theta_rad});
    });
  std::optional<StereoSnapshot> latest_stereo;
  uint64_t steps = 0;
  const int64_t started_ns = now_ns();
  int64_t next_dump_ns = started_ns;

  // The stale-sonar stop: the core says when it is due and what to send.
  const EventLoop::TimerId idle =
      executor.loop().add_deadline(EventLoop::kNever, [&](EventLoop::TimePoint) {
        if (const auto stop = core_.on_idle(now_ns())) {
          publisher.publish(stop->decision);
          if (stop->first) {
            spdlog::warn("{}: robot stopped", stop->decision.reason);
            context_.set_state(pmesh_SERVICE_DEGRADED, "stopped: no SonarScan");
            last_mode_ = Mode::Stopped;
            last_reason_.clear();
          }
        }
        return loop_time(core_.idle_deadline_ns());
      });
  auto take_stereo = [&] {
    if (!stereo) return;
    stereo->take_each([&](const pmesh_StereoObstacle& o, const dds_sample_info_t&) {
      latest_stereo = snapshot_of(o);
    });
  };
  if (stereo)
    executor.add_reader(*stereo, [&](const pmesh_StereoObstacle& o, const dds_sample_info_t&) {
      latest_stereo = snapshot_of(o);
    });
  // Each scan is one step: read -> core -> write.
  executor.add_reader(sonar, [&](const pmesh_SonarScan& scan, const dds_sample_info_t&) {
    const int64_t received = now_ns();
    take_stereo();  // the newest stereo result, as of this scan
    const Decision d = core_.step(snapshot_of(scan), latest_stereo, received);
    publisher.publish(d, received);
    report(d);
    if (!config_.map_dump_dir.empty() && received >= next_dump_ns) {
      char name[32];
      std::snprintf(name, sizeof name, "map-%04lld.ppm",
                    static_cast<long long>((received - started_ns) / 1'000'000'000));
      dump_map(name);
      next_dump_ns = received + static_cast<int64_t>(config_.map_dump_every_s * 1e9);
    }
    spdlog::debug(
        "scan {}: left {:.2f} right {:.2f} front {:.2f} ({}) -> fuzzy {:+.3f} {:+.3f} -> "
        "{:+.3f} {:+.3f} {}: {}",
        d.sonar_seq, d.inputs.left_front.value_m, d.inputs.right_front.value_m,
        d.inputs.front.value_m, to_string(d.inputs.front.source), d.fuzzy_left_mps,
        d.fuzzy_right_mps, d.left_mps, d.right_mps, to_string(d.mode), d.reason);
    ++steps;
    executor.loop().reschedule(idle, loop_time(core_.idle_deadline_ns()));
  });

  // A stop right away: until the first scan nothing is known, and the robot must not move.
  publisher.publish(ControllerCore::stop("waiting for the first SonarScan"));
  core_.start(now_ns());
  executor.loop().reschedule(idle, loop_time(core_.idle_deadline_ns()));
  executor.spin();

  // The last command is a stop, and it is delivered before the process goes.
  publisher.publish(ControllerCore::stop("shutting down"));
  publisher.flush(std::chrono::seconds(1));
  dump_map("map-final.ppm");
  spdlog::info("shutting down after {} steps; robot stopped", steps);
  if (const RouteGuide* guide = core_.route_guide(); guide && config_.controller.route->localize) {
    const MapFromOdometry& t = guide->map_from_odometry();
    spdlog::info(
        "map localization: {} corrections, the odometry's drift put at ({:+.3f} m, "
        "{:+.3f} m, {:+.4f} rad)",
        guide->corrections(), t.x_m, t.y_m, t.theta_rad);
  }
  if (const ArcSlipCorrection* slip = core_.arc_slip())
    spdlog::info("arc slip: the odometry's pose shifted by ({:+.3f} m, {:+.3f} m) in all",
                 slip->shift_x_m(), slip->shift_y_m());
  return 0;
}

}  // namespace pmesh::fuzzy
