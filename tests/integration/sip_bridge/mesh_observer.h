// MeshObserver: what a test sees of one robot on the mesh: the latest RobotState and SonarScan
// (copied out of DDS's loans), and a way to wait for a condition on them with a timeout.
#pragma once

#include <chrono>
#include <functional>
#include <vector>

#include "idl/runtime/idl_fields.h"
#include "idl/runtime/reader.h"

namespace pmesh::sip_bridge::testing {

class MeshObserver {
 public:
  MeshObserver(Participant& participant, const std::string& robot)
      : states_(participant, {.qos = std::nullopt, .robot = robot}),
        scans_(participant, {.qos = std::nullopt, .robot = robot}) {}

  // Takes what arrived; true when at least one sample of either kind was seen.
  bool poll(std::chrono::milliseconds wait = std::chrono::milliseconds(20)) {
    std::size_t n = states_.take_each(
        [&](const pmesh_RobotState& s, const dds_sample_info_t&) {
          state = s;
          ++state_count;
        },
        wait);
    n += scans_.take_each([&](const pmesh_SonarScan& s, const dds_sample_info_t&) {
      scan = s;
      const auto r = elements_of(s.readings);
      readings.assign(r.begin(), r.end());
      scan.readings = {};
      ++scan_count;
    });
    return n > 0;
  }

  // Polls until `condition()` holds or `timeout` passes (a failure guard, not a measurement).
  bool wait_until(const std::function<bool()>& condition, std::chrono::seconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      poll();
      if (condition()) return true;
    }
    return false;
  }

  pmesh_RobotState state{};
  pmesh_SonarScan scan{};
  std::vector<pmesh_SonarReading> readings;
  uint64_t state_count = 0;
  uint64_t scan_count = 0;

 private:
  Reader<pmesh_RobotState> states_;
  Reader<pmesh_SonarScan> scans_;
};

}  // namespace pmesh::sip_bridge::testing
