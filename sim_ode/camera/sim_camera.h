// SimCamera: the simulated robot's stereo camera at work beside the simulation loop. After each
// slice of physics the loop calls after_step(); when an exposure is due (at the rig's rate in
// simulated time) it takes the robot's true 3D pose and the wall-clock time of that instant and
// hands them to a worker thread, which renders both images and gives them to a sink (the DDS
// adapter). The loop never waits for a render unless asked to (wait_when_busy): a frame that
// comes due while the previous one is still rendering is dropped and counted.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

#include <opencv2/core.hpp>

#include "sim_ode/camera/pose3.h"
#include "sim_ode/camera/scene_renderer.h"
#include "sim_ode/camera/stereo_rig.h"
#include "sim_ode/simulation.h"

namespace pmesh::sim {

struct StereoImages {
  uint64_t index = 0;     // 0, 1, 2 ... per exposure
  double sim_time_s = 0;  // simulated time of the exposure
  int64_t stamp_ns = 0;   // wall clock (CLOCK_REALTIME) when the simulation reached it
  PixelFormat format = PixelFormat::Mono8;
  cv::Mat left, right;
};

struct SimCameraOptions {
  PixelFormat format = PixelFormat::Mono8;
  uint64_t seed = 1;            // image noise
  bool wait_when_busy = false;  // true: the loop waits for the previous frame instead of dropping
};

class SimCamera {
 public:
  using Sink = std::function<void(const StereoImages&)>;

  SimCamera(const WorldSpec& world, SimCameraOptions options, Sink sink);
  ~SimCamera();  // finishes the frame being rendered, then stops the worker
  SimCamera(const SimCamera&) = delete;
  SimCamera& operator=(const SimCamera&) = delete;

  void after_step(const Simulation& sim);

  // When set, an exposure that comes due while `wanted` says no is not rendered (nobody would
  // receive it: pioneer-sim asks whether a StereoFrame reader is matched), and not counted.
  void set_demand(std::function<bool()> wanted) { wanted_ = std::move(wanted); }

  // One pair rendered in the calling thread (tests, benchmarks, tools).
  void render_pair(const Pose3& robot_in_world, uint64_t index, cv::Mat& left,
                   cv::Mat& right) const;

  const StereoRig& rig() const { return rig_; }
  const SceneRenderer& renderer() const { return renderer_; }
  // Waits until the frame in hand (if any) is rendered and handed to the sink, so that the
  // counters below are final: a summary read before this can miss the last frame published.
  void finish();
  uint64_t frames_rendered() const;
  uint64_t frames_dropped() const;
  double mean_render_ms() const;  // per pair, over the frames rendered so far

 private:
  struct Job {
    Pose3 robot;
    uint64_t index;
    double sim_time_s;
    int64_t stamp_ns;
  };
  void worker();

  SimCameraOptions options_;
  StereoRig rig_;
  SceneRenderer renderer_;
  Sink sink_;
  std::function<bool()> wanted_;
  std::chrono::nanoseconds period_;
  std::optional<std::chrono::nanoseconds> next_exposure_;
  uint64_t next_index_ = 0;

  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<Job> job_;  // waiting for the worker
  bool busy_ = false;       // the worker is rendering
  bool stopping_ = false;
  uint64_t rendered_ = 0, dropped_ = 0;
  double render_s_ = 0;
  std::thread thread_;  // last: started when everything else is ready
};

}  // namespace pmesh::sim
