#include "sim_ode/sim_clock.h"

#include <cmath>
#include <stdexcept>

namespace pmesh::sim {

SimPacer::SimPacer(std::optional<double> speed)
    : speed_(speed), start_(std::chrono::steady_clock::now()) {}

std::optional<double> SimPacer::parse_speed(const std::string& text) {
  if (text == "max") return std::nullopt;
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(v > 0) || !std::isfinite(v)) {
    throw std::invalid_argument("--speed: expected a positive number or 'max', got '" + text + "'");
  }
  return v;
}

bool SimPacer::wait_until(std::chrono::nanoseconds sim_time,
                          const std::function<bool(std::chrono::nanoseconds)>& sleep) {
  if (!speed_) return true;
  const auto due =
      start_ + std::chrono::nanoseconds(static_cast<int64_t>(sim_time.count() / *speed_));
  const auto now = std::chrono::steady_clock::now();
  if (due <= now) return true;
  return sleep(due - now);
}

std::chrono::nanoseconds SimPacer::wall_elapsed() const {
  return std::chrono::steady_clock::now() - start_;
}

double SimPacer::real_time_factor(std::chrono::nanoseconds sim_time) const {
  const double wall = std::chrono::duration<double>(wall_elapsed()).count();
  return wall > 0 ? std::chrono::duration<double>(sim_time).count() / wall : 0.0;
}

}  // namespace pmesh::sim
