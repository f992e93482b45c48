// SonarRing: the P3-AT's sixteen sonars, the front ring (0-7) and the rear ring (8-15). Each
// transducer is a cone of rays (about 30 degrees) cast from its pose on the robot against the
// world's obstacles; the reading is the nearest echo in the cone plus Gaussian noise from a seeded
// generator, clamped to 0.15-5 m, and the maximum range when nothing echoes. As on the robot,
// each ring fires one transducer per sonar cycle in number order, both rings at once (k and
// 8 + k together), so each ring refreshes every eight cycles; readings wait in a list until taken.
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

inline constexpr int kSonarCount = 16;
inline constexpr int kSonarsPerRing = 8;

// services/arcos/README.md's table (ARIA p3at.p SonarUnit 0-15).
std::array<SonarPose, kSonarCount> p3at_sonar_poses();

struct SonarConfig {
  int rays_per_cone = 7;  // an odd count puts one ray on the transducer's axis
  double beam_width_deg = 30;
  double min_range_m = 0.15;
  double max_range_m = 5.0;
  double noise_stddev_m = 0.005;  // 0: exact readings
  // The sonar cycle: one transducer per ring per interval (the firmware's default 40 ms), so a
  // ring's eight every 320 ms.
  double fire_interval_s = 0.040;
  double height_m = 0.22;  // above the floor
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

  // Fires every transducer pair due by `sim_time_s`, from the robot's true pose.
  void update(World& world, const Pose2D& robot, double sim_time_s);

  // One transducer's reading now, without noise or queuing (tests, tools).
  double measure(World& world, const Pose2D& robot, int index) const;

  // The readings since the last take, in firing order.
  std::vector<SonarReading> take_readings();

  // The latest reading of each transducer (nullopt before it first fired).
  const std::array<std::optional<SonarReading>, kSonarCount>& latest() const { return latest_; }
  const SonarConfig& config() const { return config_; }

 private:
  SonarConfig config_;
  std::array<SonarPose, kSonarCount> poses_;
  bool enabled_ = true;
  int next_ = 0;
  double next_fire_s_ = 0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
  std::vector<SonarReading> pending_;
  std::array<std::optional<SonarReading>, kSonarCount> latest_;
};

}  // namespace pmesh::sim
