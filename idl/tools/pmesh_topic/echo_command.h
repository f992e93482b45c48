// `pmesh-topic echo TOPIC`: prints every sample of a topic as one JSON object per line (all
// fields), flushed line by line so that pipes and tests see each sample at once.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

#include "idl/tools/pmesh_topic/tool_support.h"

namespace pmesh::topic_tool {

struct EchoOptions {
  std::string topic;
  uint64_t count = 0;    // stop after this many samples; 0: run until interrupted
  double timeout_s = 0;  // give up after this long; 0: no limit
};

CLI::App* add_echo_command(CLI::App& app, EchoOptions& options);
int run_echo(const ToolContext& context, const EchoOptions& options);

}  // namespace pmesh::topic_tool
