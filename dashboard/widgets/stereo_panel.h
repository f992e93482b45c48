// StereoPanel: the stereo detector's front distance, how old it is, and how well the contours
// matched.
#pragma once

#include "dashboard/widget.h"

namespace pmesh::dashboard {

class StereoPanel final : public Widget {
 public:
  std::string title() const override;
  int preferred_rows(const RobotView& view, int width) const override;
  int min_rows() const override { return 2; }
  void draw(Canvas& canvas, const RobotView& view) const override;
};

}  // namespace pmesh::dashboard
