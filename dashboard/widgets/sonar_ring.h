// SonarRing: a picture of the front sonar ring: the robot's outline with its eight beams fanned
// out around it (front up), each ray marked where its echo is and labelled with the range. Nearer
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
