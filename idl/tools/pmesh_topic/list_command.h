// `pmesh-topic list`: the topics discovered in the domain with their type and how many writers
// and readers each has, from DDS's built-in discovery topics.
#pragma once

#include <CLI/CLI.hpp>

#include "idl/tools/pmesh_topic/tool_support.h"

namespace pmesh::topic_tool {

struct ListOptions {
  double wait_s = 1.5;   // how long to let discovery run
  bool verbose = false;  // one line per endpoint, with its QoS
};

CLI::App* add_list_command(CLI::App& app, ListOptions& options);
int run_list(const ToolContext& context, const ListOptions& options);

}  // namespace pmesh::topic_tool
