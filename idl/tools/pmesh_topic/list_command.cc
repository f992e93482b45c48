#include "idl/tools/pmesh_topic/list_command.h"

#include <cstdio>
#include <map>
#include <string>

#include "idl/runtime/discovery.h"
#include "idl/service/shutdown_signal.h"
#include "idl/validation/cli_checks.h"

namespace pmesh::topic_tool {

CLI::App* add_list_command(CLI::App& app, ListOptions& options) {
  auto* cmd = app.add_subcommand(
      "list", "List the topics discovered in the domain: type, writers, readers");
  cmd->add_option("--wait", options.wait_s, "Seconds to let discovery run before listing")
      ->check(validation::checked(validation::Range::closed(0, 3600, "s")))
      ->capture_default_str();
  cmd->add_flag("-v,--verbose", options.verbose,
                "Also list every endpoint with its reliability and durability");
  return cmd;
}

int run_list(const ToolContext& context, const ListOptions& options) {
  Participant participant(context.common.participant_config());
  Discovery discovery(participant);
  ShutdownSignal::wait_for(seconds(options.wait_s));

  struct Row {
    std::string type;
    int writers = 0;
    int readers = 0;
  };
  std::map<std::string, Row> rows;
  const auto endpoints = discovery.endpoints();
  for (const auto& e : endpoints) {
    if (e.local) continue;
    Row& row = rows[e.topic];
    row.type = e.type;
    (e.kind == DiscoveredEndpoint::Kind::Writer ? row.writers : row.readers)++;
  }
  if (rows.empty()) {
    std::fprintf(stderr, "pmesh-topic list: no topics discovered on domain %d in %.1f s\n",
                 context.common.domain, options.wait_s);
    return kExitOk;
  }
  std::size_t topic_width = 5, type_width = 4;
  for (const auto& [topic, row] : rows) {
    topic_width = std::max(topic_width, topic.size());
    type_width = std::max(type_width, row.type.size());
  }
  std::printf("%-*s  %-*s  %7s  %7s\n", static_cast<int>(topic_width), "TOPIC",
              static_cast<int>(type_width), "TYPE", "WRITERS", "READERS");
  for (const auto& [topic, row] : rows) {
    std::printf("%-*s  %-*s  %7d  %7d\n", static_cast<int>(topic_width), topic.c_str(),
                static_cast<int>(type_width), row.type.c_str(), row.writers, row.readers);
  }
  if (options.verbose) {
    std::printf("\n");
    for (const auto& e : endpoints) {
      if (e.local) continue;
      std::printf("%-6s %-*s %-11s %-15s participant %s\n",
                  e.kind == DiscoveredEndpoint::Kind::Writer ? "writer" : "reader",
                  static_cast<int>(topic_width), e.topic.c_str(),
                  e.reliability == Reliability::Reliable ? "reliable" : "best-effort",
                  e.transient_local ? "transient-local" : "volatile", e.participant.c_str());
    }
  }
  std::fflush(stdout);
  return kExitOk;
}

}  // namespace pmesh::topic_tool
