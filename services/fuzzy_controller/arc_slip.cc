#include "services/fuzzy_controller/arc_slip.h"

#include <cmath>

namespace pmesh::fuzzy {

OdometrySnapshot ArcSlipCorrection::apply(const OdometrySnapshot& raw) {
  if (last_raw_) {
    const double turn = std::remainder(raw.theta_rad - last_raw_->theta_rad, 2 * M_PI);
    const double mid = last_raw_->theta_rad + turn / 2;
    const double forward =
        (raw.x_m - last_raw_->x_m) * std::cos(mid) + (raw.y_m - last_raw_->y_m) * std::sin(mid);
    if (std::abs(forward) >= config_.min_radius_m * std::abs(turn)) {
      // Turning left (turn > 0) about a point ahead carries the centre to the right.
      const double aside = -config_.ahead_m * turn;
      shift_x_m_ -= aside * std::sin(mid);
      shift_y_m_ += aside * std::cos(mid);
    }
  }
  last_raw_ = raw;
  OdometrySnapshot corrected = raw;
  corrected.x_m += shift_x_m_;
  corrected.y_m += shift_y_m_;
  return corrected;
}

}  // namespace pmesh::fuzzy
