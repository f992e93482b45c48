// RobotPanel: pose and odometry as the robot reports it (RobotState), the simulator's ground truth
// when there is one (SimTruth), and the bridge's link to the robot's microcontroller.
#pragma once

#include "dashboard/widget.h"

namespace pmesh::dashboard {

class RobotPanel final : public Widget {
 public:
  std::string title() const override;
  int preferred_rows(const RobotView& view, int width) const override;
  int min_rows() const override { return 2; }
  void draw(Canvas& canvas, const RobotView& view) const override;
};

}  // namespace pmesh::dashboard
