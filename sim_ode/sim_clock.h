// SimPacer: keeps simulated time in step with the wall clock at a chosen speed: 1 is real time,
// K runs K times faster (or slower for K < 1), and "max" never waits. The simulation itself never
// reads the wall clock; only this does, to decide how long the loop sleeps.
#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <string>

namespace pmesh::sim {

class SimPacer {
 public:
  // `speed`: nullopt for as fast as possible.
  explicit SimPacer(std::optional<double> speed);

  // Parses "--speed": a positive number or "max"; throws std::invalid_argument naming the value.
  static std::optional<double> parse_speed(const std::string& text);

  // Sleeps (through `sleep`, which returns false when the program should stop) until the wall
  // clock reaches the moment `sim_time` is due. Returns false when `sleep` did.
  bool wait_until(std::chrono::nanoseconds sim_time,
                  const std::function<bool(std::chrono::nanoseconds)>& sleep);

  std::chrono::nanoseconds wall_elapsed() const;
  double real_time_factor(std::chrono::nanoseconds sim_time) const;  // simulated / wall seconds

 private:
  std::optional<double> speed_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace pmesh::sim
