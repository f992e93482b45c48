#include "idl/tools/pmesh_topic/pub_command.h"

#include <cstdio>

#include "idl/json/topic_json.h"
#include "idl/service/shutdown_signal.h"
#include "idl/validation/bounded_file.h"
#include "idl/validation/cli_checks.h"

namespace pmesh::topic_tool {
namespace {

std::string json_text(const std::string& argument) {
  if (argument.empty() || argument[0] != '@') return argument;
  const std::string path = argument.substr(1);
  try {
    return validation::read_bounded_file(path, validation::kMaxJsonFileBytes, "JSON file");
  } catch (const validation::FileLimitError& e) {
    throw UsageError("cannot read JSON file '" + path + "' (" + e.what() + ")");
  }
}

// The strength of this writer: explicit, else above the controller to take over, else below it.
int writer_strength(const PubOptions& options) {
  if (options.strength) return *options.strength;
  return options.take_over ? kTakeOverStrength : kOperatorStrength;
}

}  // namespace

CLI::App* add_pub_command(CLI::App& app, PubOptions& options) {
  auto* cmd = app.add_subcommand("pub", "Publish samples given as JSON");
  cmd->add_option("topic", options.topic, "Topic name, e.g. WheelCommand")->required();
  cmd->add_option("json", options.json,
                  "The sample as a JSON object, or @FILE; missing fields are zero")
      ->required();
  using validation::checked;
  using validation::Range;
  cmd->add_option("-r,--rate", options.rate_hz, "Publish at this rate in Hz (0: back to back)")
      ->check(checked(Range::closed(0, 10000, "Hz")))
      ->capture_default_str();
  cmd->add_option("-n,--count", options.count,
                  "Samples to publish (default: 1, or until interrupted with --rate; 0: "
                  "until interrupted)")
      ->check(checked(Range::closed(0, 1e15)));
  cmd->add_option("--wait-for-readers", options.wait_for_readers_s,
                  "Seconds to wait for a matching reader before the first sample (0: do not wait)")
      ->check(checked(Range::closed(0, 3600, "s")))
      ->capture_default_str();
  auto* take_over = cmd->add_flag(
      "--take-over", options.take_over,
      "WheelCommand: write above the controller's ownership strength (" +
          std::to_string(kTakeOverStrength) + " > " + std::to_string(kControllerStrength) +
          ") so the robot obeys this writer; without it the writer has strength " +
          std::to_string(kOperatorStrength) + " and drives only when no controller does");
  cmd->add_option("--strength", options.strength,
                  "WheelCommand: this writer's ownership strength (the controller's is " +
                      std::to_string(kControllerStrength) + ")")
      ->check(checked(Range::closed(0, kMaxStrength)))
      ->excludes(take_over);
  cmd->add_flag("-v,--verbose", options.verbose, "Print each sample as published");
  return cmd;
}

int run_pub(const ToolContext& context, const PubOptions& options) {
  const auto& entry = require_topic(options.topic);
  // All input errors before joining the mesh.
  nlohmann::ordered_json j = json::parse_json_text(json_text(options.json));
  if (entry.name == "WheelCommand" && j.is_object() && !j.contains("source")) {
    // The dashboard shows who drives by this field ("pmesh-topic@200": an operator, strength 200).
    j["source"] = "pmesh-topic@" + std::to_string(writer_strength(options));
  }
  auto sample = entry.from_json(j);
  const bool fresh_stamps = sample->stamp_ns() == 0;
  const uint64_t count = options.count.value_or(options.rate_hz > 0 ? 0 : 1);

  Participant participant(context.common.participant_config());
  std::optional<QosSettings> qos;
  if (entry.qos_kind == QosKind::Command) {
    // The topic's profile, with this writer's strength; a --qos strength= override still wins.
    QosSettings settings = entry.default_qos();
    settings.ownership_strength = writer_strength(options);
    qos = apply_overrides(settings, entry.name, participant.config().qos_overrides);
    std::fprintf(stderr, "pmesh-topic pub: %s writer with ownership strength %d%s\n",
                 std::string(entry.name).c_str(), qos->ownership_strength,
                 qos->ownership_strength > kControllerStrength ? " (takes over from the controller)"
                 : qos->ownership_strength < kControllerStrength
                     ? " (drives only while no controller does; --take-over to override)"
                     : " (equal to the controller's: the bridge warns)");
  }
  auto writer = entry.create_writer(participant, qos);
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
