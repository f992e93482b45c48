// Render time of the simulated stereo camera: one 640x480 pair (both images) of the corridor
// world on one core, from poses along the corridor (looking down it, at obstacles, at a wall,
// tilted). Goal: at least 100 pairs a second, so a 10 Hz camera allows a 10x simulation.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "sim_ode/camera/scene_renderer.h"
#include "sim_ode/camera/stereo_rig.h"
#include "sim_ode/world_loader.h"

namespace pmesh::sim {
namespace {

Pose3 robot_pose(double x, double y, double yaw, double pitch = 0) {
  Pose3 p = Pose3::rotation({0, 0, 1}, yaw) * Pose3::rotation({0, 1, 0}, pitch);
  p.t = {x, y, 0};
  return p;
}

template <PixelFormat kFormat>
void BM_CorridorStereoPair(benchmark::State& state) {
  const WorldSpec world = load_world_file(PMESH_SOURCE_DIR "/sim_ode/worlds/corridor.yaml");
  const StereoRig rig(world.camera);
  const SceneRenderer renderer(world, {1, world.camera.noise_stddev});
  const std::vector<Pose3> poses = {robot_pose(0.7, 0, 0),       robot_pose(2.0, 0.1, 0.2),
                                    robot_pose(4.5, -0.3, -0.4), robot_pose(7.0, 0, 0.05, 0.03),
                                    robot_pose(9.0, 0.4, 1.4),   robot_pose(11.0, 0, 0)};
  cv::Mat left, right;
  uint64_t frame = 0;
  for (auto _ : state) {
    const Pose3& robot = poses[frame % poses.size()];
    renderer.render(rig.left(), robot * rig.left().in_robot(), 2 * frame, kFormat, left);
    renderer.render(rig.right(), robot * rig.right().in_robot(), 2 * frame + 1, kFormat, right);
    benchmark::DoNotOptimize(left.data);
    benchmark::DoNotOptimize(right.data);
    ++frame;
  }
  state.counters["pairs_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CorridorStereoPair<PixelFormat::Mono8>)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CorridorStereoPair<PixelFormat::Bgr8>)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace pmesh::sim
BENCHMARK_MAIN();
