#include "sim_ode/trajectory_csv.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace pmesh::sim {
namespace {
constexpr const char* kHeader =
    "t_s,x_m,y_m,theta_rad,odom_x_m,odom_y_m,odom_theta_rad,speed_mps,clearance_m,"
    "static_collisions,moving_collisions,front_distance_m";
}  // namespace

void write_trajectory_csv(const std::string& path, const std::vector<TrajectorySample>& samples) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error(path + ": cannot write the trajectory CSV");
  std::fprintf(f, "%s\n", kHeader);
  for (const TrajectorySample& s : samples) {
    std::fprintf(f, "%.3f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%u,%u,%.3f\n", s.time_s,
                 s.truth.x, s.truth.y, s.truth.theta, s.odometry.x, s.odometry.y, s.odometry.theta,
                 s.extras.forward_speed, s.extras.clearance, s.extras.static_collisions,
                 s.extras.moving_collisions, s.extras.front_distance);
  }
  if (std::fclose(f) != 0) throw std::runtime_error(path + ": error writing the trajectory CSV");
}

std::vector<TrajectorySample> read_trajectory_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the trajectory CSV");
  std::string line;
  if (!std::getline(in, line) || line != kHeader)
    throw std::runtime_error(path + ":1: not a trajectory CSV (expected the header '" +
                             std::string(kHeader) + "')");
  std::vector<TrajectorySample> out;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    std::stringstream row(line);
    double v[12];
    for (int i = 0; i < 12; ++i) {
      std::string cell;
      std::getline(row, cell, ',');
      char* end = nullptr;
      v[i] = std::strtod(cell.c_str(), &end);
      if (cell.empty() || *end != '\0' || !std::isfinite(v[i]))
        throw std::runtime_error(path + ":" + std::to_string(number) + ": column " +
                                 std::to_string(i + 1) + ": expected a number, got '" + cell + "'");
    }
    TrajectorySample s;
    s.time_s = v[0];
    s.truth = {v[1], v[2], v[3]};
    s.odometry = {v[4], v[5], v[6]};
    s.extras = {v[7], v[8], static_cast<uint32_t>(v[9]), static_cast<uint32_t>(v[10]), v[11]};
    out.push_back(s);
  }
  return out;
}

}  // namespace pmesh::sim
