// What the pmesh-topic commands share: the usage error (exit code 2), finding a topic by name,
// the QoS the tool's readers use, and the robot filter.
#pragma once

#include <CLI/CLI.hpp>

#include <chrono>
#include <stdexcept>
#include <string>
#include <vector>

#include "idl/json/topic_registry.h"
#include "idl/runtime/participant.h"
#include "idl/service/common_options.h"

namespace pmesh::topic_tool {

// Exit codes: 0 success, 1 the mesh did not deliver (timeout, no samples), 2 bad usage (unknown
// topic, malformed JSON, bad flags).
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;
inline constexpr int kExitUsage = 2;

// Bad usage: the message is printed and the tool exits with kExitUsage.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What every command is given: the common flags and whether --robot was set explicitly.
struct ToolContext {
  CommonOptions common;
  bool robot_given = false;  // --robot or PMESH_ROBOT given: echo and hz filter by it
};

// The topic called `name`; throws UsageError listing the known topics otherwise.
const json::TopicEntry& require_topic(const std::string& name);

// The QoS of the tool's readers for `entry`: the topic's profile, loosened so that it matches
// every writer the profile allows (no deadline; best effort is not forced, so reliable topics are
// still read reliably), with a deeper history so that a burst is not cut to its last sample, and
// then the --qos overrides, which win.
QosSettings tool_reader_qos(const json::TopicEntry& entry,
                            const std::vector<QosOverride>& overrides);

// Seconds from a command-line number.
inline std::chrono::nanoseconds seconds(double s) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(s));
}

}  // namespace pmesh::topic_tool
