#include "deploy/experiments/probe/metrics_json.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace pmesh::probe {
namespace {

std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string number(uint64_t v) {
  return std::to_string(v);
}

void field(std::string& out, const char* key, const std::string& value, bool last = false) {
  out += '"';
  out += key;
  out += "\": ";
  out += value;
  if (!last) out += ", ";
}

std::string link_json(const LinkSummary& l) {
  std::string out = "{";
  field(out, "written", number(l.written));
  field(out, "received", number(l.received));
  field(out, "lost", number(l.lost));
  field(out, "delivered_share", number(l.delivered_share));
  field(out, "latency_p50_ms", number(l.latency_p50_ms));
  field(out, "latency_p99_ms", number(l.latency_p99_ms));
  field(out, "latency_max_ms", number(l.latency_max_ms));
  field(out, "mean_bytes", number(l.mean_bytes));
  field(out, "deadline_missed", number(l.deadline_missed));
  field(out, "writers", number(static_cast<uint64_t>(l.writers)), true);
  out += "}";
  return out;
}

}  // namespace

std::string to_json(const RunSummary& s) {
  std::string out = "{";
  field(out, "window_open", s.window_open ? "true" : "false");
  field(out, "complete", s.complete ? "true" : "false");
  field(out, "window_start_sim_s", number(s.window_start_sim_s));
  field(out, "measured_sim_s", number(s.measured_sim_s));
  field(out, "measured_wall_s", number(s.measured_wall_s));
  field(out, "collisions", number(static_cast<uint64_t>(s.collisions)));
  field(out, "min_clearance_m", number(s.min_clearance_m));
  field(out, "distance_m", number(s.distance_m));
  field(out, "mean_speed_mps", number(s.mean_speed_mps));
  field(out, "truth_samples", number(s.truth_samples));
  field(out, "time_normal_s", number(s.time_normal_s));
  field(out, "time_degraded_s", number(s.time_degraded_s));
  field(out, "time_stopped_s", number(s.time_stopped_s));
  field(out, "time_emergency_s", number(s.time_emergency_s));
  field(out, "time_command_timeout_s", number(s.time_command_timeout_s));
  field(out, "traces", number(s.traces));
  out += "\"links\": {";
  bool first = true;
  for (const auto& [name, link] : s.links) {
    if (!first) out += ", ";
    first = false;
    out += '"';
    out += name;
    out += "\": ";
    out += link_json(link);
  }
  out += "}}\n";
  return out;
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (f == nullptr) throw std::runtime_error(tmp + ": " + std::strerror(errno));
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error(tmp + ": write failed");
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error(path + ": " + std::strerror(errno));
}

}  // namespace pmesh::probe
