// `pmesh-topic hz TOPIC`: how often a topic's samples arrive, the shortest and longest gap
// between them, and how many were lost (gaps in writers' sequence numbers, plus what Cyclone
// itself reports lost), one line per window.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "idl/tools/pmesh_topic/tool_support.h"

namespace pmesh::topic_tool {

struct HzOptions {
  std::string topic;
  double window_s = 1.0;  // one report line per window
  double duration_s = 0;  // stop after this long and print the total; 0: until interrupted
};

CLI::App* add_hz_command(CLI::App& app, HzOptions& options);
int run_hz(const ToolContext& context, const HzOptions& options);

}  // namespace pmesh::topic_tool
