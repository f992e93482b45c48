// Cost of one dashboard frame without DDS or a terminal: ingesting a robot's samples (the
// dashboard's own sample types, as the adapter hands them over), building its view, and drawing
// the whole layout into a 100x30 TextScreen.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "dashboard/layout.h"
#include "dashboard/mesh_model.h"
#include "dashboard/text_screen.h"

namespace pmesh::dashboard {
namespace {

constexpr int64_t kSecond = 1'000'000'000;
constexpr int64_t kT0 = 1'700'000'000 * kSecond;

void feed(MeshModel& model, int i) {
  const int64_t t = kT0 + i * kSecond / 10;
  SonarScanSample scan;
  scan.readings.resize(8);
  for (int b = 0; b < 8; ++b) {
    scan.readings[static_cast<std::size_t>(b)].index = b;
    scan.readings[static_cast<std::size_t>(b)].range_m = 1.5f + std::sin(static_cast<float>(i + b));
    scan.readings[static_cast<std::size_t>(b)].echo = true;
  }
  scan.robot = "bench";
  scan.seq = static_cast<uint64_t>(i + 1);
  scan.stamp_ns = t;
  scan.max_range_m = 5;
  model.on_sample(scan, t);
  RobotStateSample state;
  state.robot = "bench";
  state.seq = static_cast<uint64_t>(i + 1);
  state.stamp_ns = t;
  state.v_left_mps = 0.3f;
  model.on_sample(state, t);
  ControllerTraceSample trace;
  trace.robot = "bench";
  trace.seq = static_cast<uint64_t>(i + 1);
  trace.stamp_ns = t;
  trace.front_m = 2.0f;
  model.on_sample(trace, t);
  ServiceStatusSample status;
  status.robot = "bench";
  status.service = "sip-bridge";
  status.seq = static_cast<uint64_t>(i + 1);
  status.stamp_ns = t;
  model.on_sample(status, t);
}

void BM_IngestOneStepOfSamples(benchmark::State& state) {
  MeshModel model;
  int i = 0;
  for (auto _ : state)
    feed(model, i++);
}
BENCHMARK(BM_IngestOneStepOfSamples);

void BM_RenderFrame100x30(benchmark::State& state) {
  MeshModel model;
  for (int i = 0; i < 600; ++i)
    feed(model, i);  // a minute of history
  Layout layout;
  TextScreen screen(30, 100);
  const int64_t now = kT0 + 60 * kSecond;
  for (auto _ : state) {
    const RobotView view = model.view("bench", now);
    layout.draw(screen, view, FrameInfo{.robot_index = 0, .robot_count = 1, .domain = 0});
    benchmark::DoNotOptimize(screen);
  }
}
BENCHMARK(BM_RenderFrame100x30);

}  // namespace
}  // namespace pmesh::dashboard

BENCHMARK_MAIN();
