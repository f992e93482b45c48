#include "idl/tools/pmesh_topic/echo_command.h"

#include <chrono>
#include <cstdio>

#include "idl/service/shutdown_signal.h"
#include "idl/validation/cli_checks.h"

namespace pmesh::topic_tool {

CLI::App* add_echo_command(CLI::App& app, EchoOptions& options) {
  auto* cmd = app.add_subcommand("echo", "Print a topic's samples, one JSON object per line");
  cmd->add_option("topic", options.topic, "Topic name, e.g. SonarScan")->required();
  cmd->add_option("-n,--count", options.count,
                  "Exit after this many samples (0: until interrupted)")
      ->check(validation::checked(validation::Range::closed(0, 1e15)))
      ->capture_default_str();
  cmd->add_option("--timeout", options.timeout_s,
                  "Give up after this many seconds, exit code 1 when fewer than --count samples "
                  "came (0: never)")
      ->check(validation::checked(validation::Range::closed(0, 1e9, "s")))
      ->capture_default_str();
  cmd->footer(
      "Only samples of --robot are shown when --robot (or PMESH_ROBOT) is given; all robots "
      "otherwise.");
  return cmd;
}

int run_echo(const ToolContext& context, const EchoOptions& options) {
  const auto& entry = require_topic(options.topic);
  Participant participant(context.common.participant_config());
  auto reader = entry.create_reader(
      participant, {.qos = tool_reader_qos(entry, participant.config().qos_overrides),
                    .robot = context.robot_given ? context.common.robot : ""});
  const auto started = std::chrono::steady_clock::now();
  const auto limit = seconds(options.timeout_s);
  uint64_t printed = 0;
  std::string line;
  while (!ShutdownSignal::requested() && (options.count == 0 || printed < options.count)) {
    if (options.timeout_s > 0 && std::chrono::steady_clock::now() - started >= limit) break;
    reader->take_each(
        [&](const json::SampleView& sample) {
          if (options.count != 0 && printed >= options.count) return;
          line = entry.to_json(sample.data).dump();
          line += '\n';
          std::fwrite(line.data(), 1, line.size(), stdout);
          std::fflush(stdout);
          ++printed;
        },
        std::chrono::milliseconds(100));
  }
  if (options.count != 0 && printed < options.count && !ShutdownSignal::requested()) {
    std::fprintf(stderr,
                 "pmesh-topic echo: timed out after %.1f s with %llu of %llu samples of %s (%u "
                 "writers matched)\n",
                 options.timeout_s, static_cast<unsigned long long>(printed),
                 static_cast<unsigned long long>(options.count), std::string(entry.name).c_str(),
                 reader->status().matched_writers);
    return kExitFailed;
  }
  if (options.count == 0 && options.timeout_s > 0 && printed == 0 && !ShutdownSignal::requested()) {
    std::fprintf(stderr, "pmesh-topic echo: no samples of %s in %.1f s (%u writers matched)\n",
                 std::string(entry.name).c_str(), options.timeout_s,
                 reader->status().matched_writers);
    return kExitFailed;
  }
  return kExitOk;
}

}  // namespace pmesh::topic_tool
