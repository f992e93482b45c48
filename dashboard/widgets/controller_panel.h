// ControllerPanel: the fuzzy controller's mode (normal, degraded, stopped, emergency) and why, its
// three inputs (left-front, right-front, front distance) with the source of each, and what the
// engine and the safety policy made of them.
#pragma once

#include "dashboard/widget.h"

namespace pmesh::dashboard {

class ControllerPanel final : public Widget {
 public:
  std::string title() const override;
  int preferred_rows(const RobotView& view, int width) const override;
  int min_rows() const override { return 2; }
  void draw(Canvas& canvas, const RobotView& view) const override;
};

}  // namespace pmesh::dashboard
