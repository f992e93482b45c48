#include "idl/runtime/qos_profile.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace pmesh {
namespace {

using std::chrono::milliseconds;
using std::chrono::nanoseconds;

// Reliable writers block at most this long when a reader's history is full, so that a stuck
// reader can slow a writer down but never freeze it.
constexpr auto kMaxBlocking = milliseconds(100);

constexpr double kMaxQosSeconds = 86400;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t'))
    s.remove_suffix(1);
  return s;
}

std::optional<nanoseconds> parse_duration(std::string_view key, std::string_view value) {
  if (value == "none" || value == "inf" || value == "infinite") return std::nullopt;
  double seconds = 0;
  auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), seconds);
  // Capped at a day: beyond, the nanosecond count would overflow (at about 292 years) long
  // before the setting meant anything.
  if (ec != std::errc() || end != value.data() + value.size() || !(seconds > 0) ||
      !(seconds <= kMaxQosSeconds)) {
    throw std::invalid_argument(
        "QoS " + std::string(key) + ": '" + std::string(value.substr(0, 40)) +
        "' is not a positive number of seconds up to 86400 (a day), or 'none'");
  }
  return nanoseconds(static_cast<int64_t>(seconds * 1e9));
}

}  // namespace

QosSettings default_qos(QosKind kind, nanoseconds nominal_period) {
  QosSettings s;
  switch (kind) {
    case QosKind::SensorData:
      s.reliability = Reliability::BestEffort;
      // "A little over the sensor period": two and a half periods tolerate one lost sample
      // and jitter, and flag a sensor that has really gone quiet.
      s.deadline = nominal_period * 5 / 2;
      break;
    case QosKind::CameraFrames:
      s.reliability = Reliability::BestEffort;
      s.deadline = nominal_period * 5 / 2;
      break;
    case QosKind::Command:
      s.reliability = Reliability::Reliable;
      s.deadline = nominal_period * 5 / 2;
      // A command older than five periods must not move the robot: readers drop it.
      s.lifespan = nominal_period * 5;
      // One writer drives at a time: the strongest live one (a writer that goes away, or stops
      // writing for its liveliness lease, see make_dds_qos, hands over to the next).
      s.exclusive_ownership = true;
      s.ownership_strength = kControllerStrength;
      break;
    case QosKind::State:
      s.reliability = Reliability::Reliable;
      s.transient_local = true;
      break;
  }
  s.history_depth = 1;
  return s;
}

QosOverride parse_qos_override(std::string_view spec) {
  QosOverride o;
  std::string_view body = trim(spec);
  const auto colon = body.find(':');
  if (colon != std::string_view::npos) {
    o.topic = std::string(trim(body.substr(0, colon)));
    body = body.substr(colon + 1);
    if (o.topic.empty())
      throw std::invalid_argument("QoS override '" + std::string(spec) +
                                  "': empty topic before ':'");
  }
  if (trim(body).empty())
    throw std::invalid_argument("QoS override '" + std::string(spec) + "': no key=value given");
  while (!body.empty()) {
    const auto comma = body.find(',');
    const std::string_view item = trim(body.substr(0, comma));
    body = comma == std::string_view::npos ? std::string_view() : body.substr(comma + 1);
    const auto eq = item.find('=');
    if (eq == std::string_view::npos) {
      throw std::invalid_argument("QoS override '" + std::string(spec) + "': '" +
                                  std::string(item) + "' is not key=value");
    }
    const std::string_view key = trim(item.substr(0, eq));
    const std::string_view value = trim(item.substr(eq + 1));
    if (key == "reliability") {
      if (value == "reliable")
        o.reliability = Reliability::Reliable;
      else if (value == "best-effort" || value == "besteffort")
        o.reliability = Reliability::BestEffort;
      else
        throw std::invalid_argument("QoS reliability: '" + std::string(value) +
                                    "' is not reliable or best-effort");
    } else if (key == "depth") {
      int depth = -1;
      auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), depth);
      if (ec != std::errc() || end != value.data() + value.size() || depth < 0 || depth > 100000) {
        throw std::invalid_argument("QoS depth: '" + std::string(value) +
                                    "' is not a count from 0 (keep all) to 100000");
      }
      o.history_depth = depth;
    } else if (key == "durability") {
      if (value == "transient-local")
        o.transient_local = true;
      else if (value == "volatile")
        o.transient_local = false;
      else
        throw std::invalid_argument("QoS durability: '" + std::string(value) +
                                    "' is not volatile or transient-local");
    } else if (key == "strength") {
      int strength = -1;
      auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), strength);
      if (ec != std::errc() || end != value.data() + value.size() || strength < 0 ||
          strength > kMaxStrength) {
        throw std::invalid_argument("QoS strength: '" + std::string(value.substr(0, 40)) +
                                    "' is not a count within [0, " + std::to_string(kMaxStrength) +
                                    "]");
      }
      o.ownership_strength = strength;
    } else if (key == "deadline") {
      o.deadline = parse_duration(key, value);
    } else if (key == "lifespan") {
      o.lifespan = parse_duration(key, value);
    } else {
      throw std::invalid_argument(
          "QoS override '" + std::string(spec) + "': unknown key '" + std::string(key) +
          "' (reliability, depth, durability, deadline, lifespan, strength)");
    }
  }
  return o;
}

QosSettings apply_overrides(QosSettings s, std::string_view topic,
                            const std::vector<QosOverride>& overrides) {
  for (const auto& o : overrides) {
    if (!o.topic.empty() && o.topic != topic) continue;
    if (o.reliability) s.reliability = *o.reliability;
    if (o.history_depth) s.history_depth = *o.history_depth;
    if (o.transient_local) s.transient_local = *o.transient_local;
    if (o.deadline) s.deadline = *o.deadline;
    if (o.lifespan) s.lifespan = *o.lifespan;
    if (o.ownership_strength) s.ownership_strength = *o.ownership_strength;
  }
  return s;
}

std::string describe(const QosSettings& s) {
  std::ostringstream out;
  out << (s.reliability == Reliability::Reliable ? "reliable" : "best-effort") << ' '
      << (s.history_depth == 0 ? std::string("keep-all")
                               : "keep-last-" + std::to_string(s.history_depth))
      << ' ' << (s.transient_local ? "transient-local" : "volatile");
  if (s.deadline) out << " deadline=" << s.deadline->count() * 1e-9 << "s";
  if (s.lifespan) out << " lifespan=" << s.lifespan->count() * 1e-9 << "s";
  if (s.exclusive_ownership) out << " exclusive strength=" << s.ownership_strength;
  return out.str();
}

QosPtr make_dds_qos(const QosSettings& s) {
  QosPtr q(dds_create_qos());
  dds_qset_reliability(q.get(),
                       s.reliability == Reliability::Reliable ? DDS_RELIABILITY_RELIABLE
                                                              : DDS_RELIABILITY_BEST_EFFORT,
                       std::chrono::duration_cast<nanoseconds>(kMaxBlocking).count());
  if (s.history_depth == 0)
    dds_qset_history(q.get(), DDS_HISTORY_KEEP_ALL, 0);
  else
    dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, s.history_depth);
  dds_qset_durability(q.get(),
                      s.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  if (s.transient_local) {
    // What a late joiner receives: the last `depth` samples of each instance.
    dds_qset_durability_service(q.get(), 0,
                                s.history_depth == 0 ? DDS_HISTORY_KEEP_ALL : DDS_HISTORY_KEEP_LAST,
                                s.history_depth == 0 ? 1 : s.history_depth, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  }
  dds_qset_deadline(q.get(), s.deadline ? s.deadline->count() : DDS_INFINITY);
  dds_qset_lifespan(q.get(), s.lifespan ? s.lifespan->count() : DDS_INFINITY);
  // Readers and writers must agree on the kind to match; the strength only matters on writers.
  dds_qset_ownership(q.get(),
                     s.exclusive_ownership ? DDS_OWNERSHIP_EXCLUSIVE : DDS_OWNERSHIP_SHARED);
  if (s.exclusive_ownership) {
    dds_qset_ownership_strength(q.get(), s.ownership_strength);
    // Cyclone passes the ownership on when the owner goes away or loses its liveliness, not when
    // it merely misses a deadline. So an exclusive writer's liveliness is asserted by writing
    // (manual by topic) with a lease of the lifespan (else twice the deadline): a writer that
    // stops writing without going away (a hung operator tool) hands the robot back that soon.
    const auto lease = s.lifespan ? *s.lifespan : s.deadline ? *s.deadline * 2 : nanoseconds(0);
    if (lease.count() > 0)
      dds_qset_liveliness(q.get(), DDS_LIVELINESS_MANUAL_BY_TOPIC, lease.count());
  }
  return q;
}

}  // namespace pmesh
