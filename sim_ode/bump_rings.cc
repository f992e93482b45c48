#include "sim_ode/bump_rings.h"

#include <algorithm>
#include <cmath>

namespace pmesh::sim {

BumpRings::BumpRings(BumperGeometry geometry) : geometry_(geometry) {
  geometry_.segments = std::clamp(geometry_.segments, 1, 7);  // 7 bits per ring on the wire
}

void BumpRings::on_contacts(const std::vector<BodyContact>& contacts, const Pose2D& robot) {
  now_ = {};
  const double c = std::cos(robot.theta), s = std::sin(robot.theta);
  const double half_length = geometry_.body_length / 2;
  const double half_width = geometry_.body_width / 2;
  const double segment_width = geometry_.body_width / geometry_.segments;
  for (const BodyContact& contact : contacts) {
    const double dx = contact.x - robot.x, dy = contact.y - robot.y;
    const double along = c * dx + s * dy;    // robot frame: x forward
    const double across = -s * dx + c * dy;  // y left
    uint8_t* ring = nullptr;
    if (along >= half_length - geometry_.face_depth) ring = &now_.front;
    if (along <= -(half_length - geometry_.face_depth)) ring = &now_.rear;
    if (!ring) continue;
    const int segment =
        std::clamp(static_cast<int>(std::floor((half_width - across) / segment_width)), 0,
                   geometry_.segments - 1);
    *ring = static_cast<uint8_t>(*ring | (1u << segment));
  }
  since_take_.front |= now_.front;
  since_take_.rear |= now_.rear;
}

BumperState BumpRings::take() {
  const BumperState out = since_take_;
  since_take_ = now_;  // a contact that goes on shows in the next take too
  return out;
}

}  // namespace pmesh::sim
