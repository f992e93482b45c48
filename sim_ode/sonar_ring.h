// SonarRing: the P3-AT's eight front sonars. Each transducer is a cone of rays (about 30 degrees)
// cast from its pose on the robot against the world's obstacles; the reading is the nearest echo
// in the cone plus Gaussian noise from a seeded generator, clamped to 0.15-5 m, and the maximum
// range when nothing echoes. The ring fires one transducer at a time, in sequence, at a fixed
// interval of simulated time, like the real ring; readings wait in a list until taken.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "sim_ode/world.h"
#include "sim_ode/world_spec.h"

namespace pmesh::sim {

struct SonarPose {
  double x = 0, y = 0;  // metres, robot frame (x forward, y left)
  double heading = 0;   // radians
};

// services/arcos/README.md's table (ARIA p3at.p SonarUnit 0-7).
std::array<SonarPose, 8> p3at_front_sonar_poses();

struct SonarConfig {
  int rays_per_cone = 7;  // an odd count puts one ray on the transducer's axis
  double beam_width_deg = 30;
  double min_range_m = 0.15;
  double max_range_m = 5.0;
  double noise_stddev_m = 0.005;   // 0: exact readings
  double fire_interval_s = 0.025;  // one transducer per interval: all eight every 200 ms
  double height_m = 0.22;          // above the floor
  uint64_t seed = 1;
};

struct SonarReading {
  int index = 0;
  double range_m = 0;  // max_range_m when nothing echoed
  double time_s = 0;   // simulated time it fired
};

class SonarRing {
 public:
  explicit SonarRing(SonarConfig config = {});

  void set_enabled(bool on) { enabled_ = on; }
  bool enabled() const { return enabled_; }

  // Fires every transducer due by `sim_time_s`, from the robot's true pose.
  void update(World& world, const Pose2D& robot, double sim_time_s);

  // One transducer's reading now, without noise or queuing (tests, tools).
  double measure(World& world, const Pose2D& robot, int index) const;

  // The readings since the last take, in firing order.
  std::vector<SonarReading> take_readings();

  // The latest reading of each transducer (nullopt before it first fired).
  const std::array<std::optional<SonarReading>, 8>& latest() const { return latest_; }
  const SonarConfig& config() const { return config_; }

 private:
  SonarConfig config_;
  std::array<SonarPose, 8> poses_;
  bool enabled_ = true;
  int next_ = 0;
  double next_fire_s_ = 0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
  std::vector<SonarReading> pending_;
  std::array<std::optional<SonarReading>, 8> latest_;
};

}  // namespace pmesh::sim
