#include "services/fuzzy_controller/drive_command.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace pmesh::fuzzy {

DriveCommand turn_on_the_spot(double error_rad, double turn_mps, double min_fraction,
                              std::string why) {
  const double fraction = std::clamp(std::abs(error_rad) / 0.5, min_fraction, 1.0);
  const double w = (error_rad > 0 ? 1 : -1) * fraction * turn_mps;
  return {-w, w, std::move(why)};
}

}  // namespace pmesh::fuzzy
