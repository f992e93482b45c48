#include "idl/tools/pmesh_topic/pub_command.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "idl/json/topic_json.h"
#include "idl/service/shutdown_signal.h"

namespace pmesh::topic_tool {
namespace {

std::string json_text(const std::string& argument) {
  if (argument.empty() || argument[0] != '@') return argument;
  const std::string path = argument.substr(1);
  std::ifstream in(path);
  if (!in) throw UsageError("cannot read JSON file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

CLI::App* add_pub_command(CLI::App& app, PubOptions& options) {
  auto* cmd = app.add_subcommand("pub", "Publish samples given as JSON");
  cmd->add_option("topic", options.topic, "Topic name, e.g. WheelCommand")->required();
  cmd->add_option("json", options.json,
                  "The sample as a JSON object, or @FILE; missing fields are zero")
      ->required();
  cmd->add_option("-r,--rate", options.rate_hz, "Publish at this rate in Hz (0: back to back)")
      ->check(CLI::Range(0.0, 10000.0))
      ->capture_default_str();
  cmd->add_option("-n,--count", options.count,
                  "Samples to publish (default: 1, or until interrupted with --rate; 0: "
                  "until interrupted)");
  cmd->add_option("--wait-for-readers", options.wait_for_readers_s,
                  "Seconds to wait for a matching reader before the first sample (0: do not wait)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_flag("-v,--verbose", options.verbose, "Print each sample as published");
  return cmd;
}

int run_pub(const ToolContext& context, const PubOptions& options) {
  const auto& entry = require_topic(options.topic);
  // All input errors before joining the mesh.
  const nlohmann::ordered_json j = json::parse_json_text(json_text(options.json));
  auto sample = entry.from_json(j);
  const bool fresh_stamps = sample->stamp_ns() == 0;
  const uint64_t count = options.count.value_or(options.rate_hz > 0 ? 0 : 1);

  Participant participant(context.common.participant_config());
  auto writer = entry.create_writer(participant, std::nullopt);
  if (options.wait_for_readers_s > 0) {
    if (writer->wait_for_readers(1, seconds(options.wait_for_readers_s))) {
      // Discovery is two-sided: the writer has matched the reader, but the reader may match the
      // writer a moment later and would drop (volatile) samples that arrive before. DDS shows the
      // writer nothing of that, so give the other side a moment.
      ShutdownSignal::wait_for(std::chrono::milliseconds(300));
    } else {
      std::fprintf(stderr,
                   "pmesh-topic pub: no reader of %s matched within %.1f s; publishing anyway\n",
                   std::string(entry.name).c_str(), options.wait_for_readers_s);
    }
  }

  const auto period =
      options.rate_hz > 0 ? seconds(1.0 / options.rate_hz) : std::chrono::nanoseconds(0);
  auto next = std::chrono::steady_clock::now();
  uint64_t published = 0;
  bool interrupted = false;
  while (count == 0 || published < count) {
    if (ShutdownSignal::requested()) {
      interrupted = true;
      break;
    }
    if (fresh_stamps) sample->stamp_ns() = 0;
    writer->write(*sample);
    ++published;
    if (options.verbose) {
      std::printf("%s\n", entry.to_json(sample->data()).dump().c_str());
      std::fflush(stdout);
    }
    if (period.count() > 0 && (count == 0 || published < count)) {
      next += period;
      if (!ShutdownSignal::wait_for(next - std::chrono::steady_clock::now())) {
        interrupted = true;
        break;
      }
    }
  }
  if (interrupted && entry.name == "WheelCommand" && options.rate_hz > 0) {
    // Whoever was driving by hand let go: stop the robot rather than let it coast on the last
    // command until the bridge notices the commands are stale.
    nlohmann::ordered_json stop = j;
    stop["left_mps"] = 0.0;
    stop["right_mps"] = 0.0;
    auto stop_sample = entry.from_json(stop);
    writer->write(*stop_sample);
    ++published;
  }
  // Reliable readers should have everything before the writer goes away.
  if (writer->qos().reliability == Reliability::Reliable)
    writer->wait_for_acks(std::chrono::seconds(2));
  std::fprintf(stderr, "pmesh-topic pub: published %llu %s sample%s\n",
               static_cast<unsigned long long>(published), std::string(entry.name).c_str(),
               published == 1 ? "" : "s");
  return kExitOk;
}

}  // namespace pmesh::topic_tool
