// WheelBars: left and right wheel speed, commanded (WheelCommand) against measured (RobotState), as
// centre-zero bars: forward to the right of the middle, backward to the left.
#pragma once

#include "dashboard/widget.h"

namespace pmesh::dashboard {

class WheelBars final : public Widget {
 public:
  // Speed at which a bar is full: the Pioneer 3-AT's top speed.
  static constexpr float kFullScaleMps = 0.7f;
  std::string title() const override;
  int preferred_rows(const RobotView& view, int width) const override;
  int min_rows() const override { return 3; }
  void draw(Canvas& canvas, const RobotView& view) const override;
};

}  // namespace pmesh::dashboard
