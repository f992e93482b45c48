// The mesh's QoS profiles, defined in this one place (the top-level README, "QoS"), and the
// command-line overrides experiments use to change them.
//
//   kind            reliability   history      other
//   sensor data     best effort   keep last 1  deadline a little over the sensor period
//   camera frames   best effort   keep last 1  large samples, fragmented by DDS
//   wheel commands  reliable      keep last 1  exclusive ownership; deadline and lifespan:
//                                              stale commands never move the robot
//   state/status    reliable      keep last 1  transient-local, so late joiners see the last value
//
// A reader matches a writer only when the writer offers at least what the reader requests:
// reliable satisfies best effort but not the other way round, and the writer's deadline must be
// no longer than the reader's. Overrides that loosen a reader or tighten a writer are safe;
// the opposite makes endpoints silently refuse to match (see EndpointStatus::incompatible_qos).
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pmesh {

enum class QosKind { SensorData, CameraFrames, Command, State };

enum class Reliability { BestEffort, Reliable };

// Ownership strengths of WheelCommand writers (exclusive ownership: readers take the samples of
// the strongest live writer only). The controller drives at the normal strength; an operator's
// pmesh-topic pub writes below it unless told to take over, and then above it.
inline constexpr int kControllerStrength = 100;
inline constexpr int kOperatorStrength = 50;
inline constexpr int kTakeOverStrength = 200;
inline constexpr int kMaxStrength = 1000000;

struct QosSettings {
  Reliability reliability = Reliability::BestEffort;
  int history_depth = 1;  // keep last N; 0 means keep all
  bool transient_local = false;
  std::optional<std::chrono::nanoseconds> deadline;  // none: no deadline
  std::optional<std::chrono::nanoseconds> lifespan;  // none: samples never expire
  bool exclusive_ownership = false;                  // one writer per instance is obeyed (commands)
  int ownership_strength = 0;                        // this writer's strength when exclusive
};

// The profile of one kind of topic. `nominal_period` is how often the topic's writers publish;
// sensor deadlines are set a little over it.
QosSettings default_qos(QosKind kind, std::chrono::nanoseconds nominal_period);

// One override from the command line: `[TOPIC:]key=value[,key=value...]` where key is
// reliability (reliable | best-effort), depth (N, 0 = keep all), deadline (seconds, or "none"),
// lifespan (seconds, or "none"), durability (volatile | transient-local), strength (the
// ownership strength of this program's writers, 0..1000000). Seconds are within (0, 86400].
// Without TOPIC it applies to every topic.
struct QosOverride {
  std::string topic;  // empty: all topics
  std::optional<Reliability> reliability;
  std::optional<int> history_depth;
  std::optional<bool> transient_local;
  std::optional<std::optional<std::chrono::nanoseconds>> deadline;
  std::optional<std::optional<std::chrono::nanoseconds>> lifespan;
  std::optional<int> ownership_strength;
};

// Parses one override; throws std::invalid_argument naming the bad key or value.
QosOverride parse_qos_override(std::string_view spec);

// Applies the overrides that concern `topic`, in order (later ones win).
QosSettings apply_overrides(QosSettings settings, std::string_view topic,
                            const std::vector<QosOverride>& overrides);

// A one-line description, e.g. "reliable keep-last-1 transient-local deadline=0.25s".
std::string describe(const QosSettings& settings);

// Owning wrapper for dds_qos_t.
struct QosDeleter {
  void operator()(dds_qos_t* q) const { dds_delete_qos(q); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

// The Cyclone QoS object for `settings`.
QosPtr make_dds_qos(const QosSettings& settings);

}  // namespace pmesh
