#include "idl/tools/pmesh_topic/hz_command.h"

#include <cstdio>

#include "idl/service/shutdown_signal.h"
#include "idl/tools/pmesh_topic/rate_meter.h"
#include "idl/validation/cli_checks.h"

namespace pmesh::topic_tool {
namespace {

void print_report(const char* label, const std::string& topic, const RateReport& r,
                  uint64_t dds_lost) {
  std::printf(
      "%s %s: rate %.2f Hz  min %.4f s  max %.4f s  samples %llu  lost %llu (seq gaps %llu, dds "
      "%llu)\n",
      label, topic.c_str(), r.rate_hz, r.min_interval_s, r.max_interval_s,
      static_cast<unsigned long long>(r.samples),
      static_cast<unsigned long long>(r.seq_gaps + dds_lost),
      static_cast<unsigned long long>(r.seq_gaps), static_cast<unsigned long long>(dds_lost));
  std::fflush(stdout);
}

}  // namespace

CLI::App* add_hz_command(CLI::App& app, HzOptions& options) {
  auto* cmd = app.add_subcommand("hz", "Measure a topic's rate, intervals and lost samples");
  cmd->add_option("topic", options.topic, "Topic name, e.g. SonarScan")->required();
  cmd->add_option("--window", options.window_s, "Seconds per report line")
      ->check(validation::checked(validation::Range::closed(0.05, 3600, "s")))
      ->capture_default_str();
  cmd->add_option("--duration", options.duration_s,
                  "Stop after this many seconds and print the total; exit code 1 when no sample "
                  "came (0: until "
                  "interrupted)")
      ->check(validation::checked(validation::Range::closed(0, 1e9, "s")))
      ->capture_default_str();
  return cmd;
}

int run_hz(const ToolContext& context, const HzOptions& options) {
  const auto& entry = require_topic(options.topic);
  Participant participant(context.common.participant_config());
  auto reader = entry.create_reader(
      participant, {.qos = tool_reader_qos(entry, participant.config().qos_overrides),
                    .robot = context.robot_given ? context.common.robot : ""});
  const std::string topic(entry.name);
  RateMeter meter;
  const auto started = RateMeter::Clock::now();
  auto window_end = started + seconds(options.window_s);
  const auto end = started + seconds(options.duration_s);
  // Cyclone's own lost count is what the reader reports beyond the sequence gaps it counted,
  // which are the same gaps the meter counts.
  auto dds_lost = [&] {
    const uint64_t lost = reader->status().samples_lost;
    const uint64_t gaps = meter.total().seq_gaps;
    return lost > gaps ? lost - gaps : 0;
  };
  uint64_t dds_lost_before = 0;
  while (!ShutdownSignal::requested()) {
    const auto now = RateMeter::Clock::now();
    if (options.duration_s > 0 && now >= end) break;
    if (now >= window_end) {
      const uint64_t lost = dds_lost();
      print_report("window", topic, meter.take_window(), lost - dds_lost_before);
      dds_lost_before = lost;
      window_end += seconds(options.window_s);
    }
    reader->take_each(
        [&](const json::SampleView& sample) {
          meter.add(sample.info.publication_handle, sample.seq, RateMeter::Clock::now());
        },
        std::chrono::milliseconds(20));
  }
  const RateReport total = meter.total();
  print_report("total", topic, total, dds_lost());
  if (total.samples == 0) {
    std::fprintf(stderr, "pmesh-topic hz: no samples of %s (%u writers matched)\n", topic.c_str(),
                 reader->status().matched_writers);
    return kExitFailed;
  }
  return kExitOk;
}

}  // namespace pmesh::topic_tool
