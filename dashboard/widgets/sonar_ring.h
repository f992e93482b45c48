// SonarRing: a picture of the sonar ring: the robot's outline with the front ring's eight beams
// fanned out above it (front up) and, when the scan has them and there is room, the rear ring's
// eight below it, each ray marked where its echo is and labelled with the range. Nearer
// is more alarming (the colour of the ray and label); a stale scan is drawn dim and tagged STALE.
#pragma once

#include "dashboard/widget.h"

namespace pmesh::dashboard {

class SonarRing final : public Widget {
 public:
  std::string title() const override;
  int preferred_rows(const RobotView& view, int width) const override;
  int min_rows() const override { return 6; }
  void draw(Canvas& canvas, const RobotView& view) const override;
};

}  // namespace pmesh::dashboard
