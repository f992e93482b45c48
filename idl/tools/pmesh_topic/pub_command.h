// `pmesh-topic pub TOPIC JSON`: publishes samples given as JSON (inline or @file), once, N
// times, or at a rate until interrupted, e.g. to drive a robot by hand:
//   pmesh-topic pub WheelCommand '{"left_mps": 0.2, "right_mps": 0.2}' --rate 10
// The writer stamps seq; stamp_ns is the time of each write unless the JSON gives one; robot is
// --robot unless the JSON gives one. A WheelCommand publisher interrupted while running at a rate
// sends one zero-speed command before it exits, so the robot it was driving stops.
// WheelCommand has exclusive ownership: the writer's strength is below the controller's unless
// --take-over (or --strength) says otherwise, so an operator drives only when meaning to.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>

#include "idl/tools/pmesh_topic/tool_support.h"

namespace pmesh::topic_tool {

struct PubOptions {
  std::string topic;
  std::string json;               // the sample, or @FILE
  double rate_hz = 0;             // 0: publish --count samples back to back
  std::optional<uint64_t> count;  // default: 1 without --rate, unlimited with it
  double wait_for_readers_s = 3;  // wait this long for a matching reader before the first sample
  bool verbose = false;
  bool take_over = false;       // WheelCommand: write above the controller's strength
  std::optional<int> strength;  // WheelCommand: this ownership strength, explicitly
};

CLI::App* add_pub_command(CLI::App& app, PubOptions& options);
int run_pub(const ToolContext& context, const PubOptions& options);

}  // namespace pmesh::topic_tool
