// Sparklines: the last minute or so of front distance and wheel speeds, one character per quarter
// second, newest at the right.
#pragma once

#include "dashboard/widget.h"

namespace pmesh::dashboard {

class Sparklines final : public Widget {
 public:
  std::string title() const override;
  int preferred_rows(const RobotView& view, int width) const override;
  int min_rows() const override { return 2; }
  void draw(Canvas& canvas, const RobotView& view) const override;
};

}  // namespace pmesh::dashboard
