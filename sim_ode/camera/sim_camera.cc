#include "sim_ode/camera/sim_camera.h"

#include <chrono>

#include "sim_ode/camera/robot_body_pose.h"

namespace pmesh::sim {

SimCamera::SimCamera(const WorldSpec& world, SimCameraOptions options, Sink sink)
    : options_(options),
      rig_(world.camera),
      renderer_(world, {options.seed, world.camera.noise_stddev}),
      sink_(std::move(sink)),
      period_(std::chrono::nanoseconds(static_cast<int64_t>(1e9 / world.camera.rate_hz))),
      thread_([this] { worker(); }) {}

SimCamera::~SimCamera() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void SimCamera::after_step(const Simulation& sim) {
  const std::chrono::nanoseconds now = sim.sim_time();
  if (!next_exposure_) next_exposure_ = now;
  if (now < *next_exposure_) return;
  // The next exposure is one period later; a loop that fell far behind skips the missed ones.
  *next_exposure_ += period_;
  if (*next_exposure_ <= now) *next_exposure_ = now + period_;
  if (wanted_ && !wanted_()) return;

  Job job{robot_frame_in_world(sim.robot()), next_index_++, sim.sim_seconds(),
          std::chrono::duration_cast<std::chrono::nanoseconds>(
              std::chrono::system_clock::now().time_since_epoch())
              .count()};
  std::unique_lock lock(mutex_);
  if (options_.wait_when_busy) {
    cv_.wait(lock, [&] { return !busy_ && !job_; });
  } else if (busy_ || job_) {
    ++dropped_;
    return;
  }
  job_ = job;
  lock.unlock();
  cv_.notify_all();
}

void SimCamera::render_pair(const Pose3& robot_in_world, uint64_t index, cv::Mat& left,
                            cv::Mat& right) const {
  renderer_.render(rig_.left(), robot_in_world * rig_.left().in_robot(), 2 * index, options_.format,
                   left);
  renderer_.render(rig_.right(), robot_in_world * rig_.right().in_robot(), 2 * index + 1,
                   options_.format, right);
}

void SimCamera::worker() {
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      cv_.wait(lock, [&] { return stopping_ || job_.has_value(); });
      if (!job_) return;  // stopping with nothing left to render
      job = *job_;
      job_.reset();
      busy_ = true;
    }
    StereoImages images;
    images.index = job.index;
    images.sim_time_s = job.sim_time_s;
    images.stamp_ns = job.stamp_ns;
    images.format = options_.format;
    const auto start = std::chrono::steady_clock::now();
    render_pair(job.robot, job.index, images.left, images.right);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (sink_) sink_(images);
    {
      std::lock_guard lock(mutex_);
      busy_ = false;
      ++rendered_;
      render_s_ += seconds;
    }
    cv_.notify_all();
  }
}

void SimCamera::finish() {
  std::unique_lock lock(mutex_);
  cv_.wait(lock, [&] { return !busy_ && !job_; });
}

uint64_t SimCamera::frames_rendered() const {
  std::lock_guard lock(mutex_);
  return rendered_;
}

uint64_t SimCamera::frames_dropped() const {
  std::lock_guard lock(mutex_);
  return dropped_;
}

double SimCamera::mean_render_ms() const {
  std::lock_guard lock(mutex_);
  return rendered_ ? 1000 * render_s_ / static_cast<double>(rendered_) : 0;
}

}  // namespace pmesh::sim
