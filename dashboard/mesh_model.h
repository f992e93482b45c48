// MeshModel: what the mesh has said, grouped by robot. The DDS adapter hands it every sample it
// takes (any robot, converted to the dashboard's own sample types, mesh_samples.h) with the time
// it took it, and the readers' status counters; the dashboard asks it for a RobotView of one
// robot at a given time. No DDS here: tests feed it directly.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "dashboard/history.h"
#include "dashboard/mesh_samples.h"
#include "dashboard/robot_view.h"
#include "dashboard/topic_health.h"

namespace pmesh::dashboard {

// A reader's own counters (all robots together), as the adapter reads them from Reader::status().
struct ReaderCounters {
  uint32_t matched_writers = 0;
  uint64_t deadline_missed = 0;
};

class MeshModel {
 public:
  // `writer_id` names the writer the sample came from (the DDS publication handle), so that
  // sequence gaps are counted per writer.
  void on_sample(const SonarScanSample& s, int64_t received_ns, uint64_t writer_id = 0);
  void on_sample(const StereoObstacleSample& s, int64_t received_ns, uint64_t writer_id = 0);
  void on_sample(const ControllerTraceSample& s, int64_t received_ns, uint64_t writer_id = 0);
  void on_sample(const WheelCommandSample& s, int64_t received_ns, uint64_t writer_id = 0);
  void on_sample(const RobotStateSample& s, int64_t received_ns, uint64_t writer_id = 0);
  void on_sample(const SimTruthSample& s, int64_t received_ns, uint64_t writer_id = 0);
  void on_sample(const ServiceStatusSample& s, int64_t received_ns, uint64_t writer_id = 0);
  void on_reader_counters(MeshTopic topic, const ReaderCounters& counters);

  // Zeroes every counter (received, lost, deadline misses, rates); the latest samples stay.
  void reset_counters();

  // Robots heard from, sorted by name.
  std::vector<std::string> robots() const;

  // The view of `robot` at `now_ns` (an empty view when nothing was heard from it).
  RobotView view(const std::string& robot, int64_t now_ns) const;

 private:
  struct RobotRecord {
    std::optional<SonarData> sonar;
    std::optional<StereoData> stereo;
    std::optional<TraceData> trace;
    std::optional<CommandData> command;
    std::optional<StateData> state;
    std::optional<TruthData> truth;
    std::map<std::string, ServiceData> services;
    std::array<TopicHealth, kTopicCount> health{};
    History front{};
    History stereo_front{};
    History left_wheel{};
    History right_wheel{};
  };

  RobotRecord& record(std::string_view robot, MeshTopic topic, uint64_t writer_id, uint64_t seq,
                      int64_t stamp_ns, int64_t received_ns);

  std::map<std::string, RobotRecord, std::less<>> robots_;
  std::array<ReaderCounters, kTopicCount> readers_{};
  std::array<uint64_t, kTopicCount> deadline_baseline_{};
};

}  // namespace pmesh::dashboard
