// SonarNumbers: every transducer's range as numbers, index by index, with the nearest marked.
#pragma once

#include "dashboard/widget.h"

namespace pmesh::dashboard {

class SonarNumbers final : public Widget {
 public:
  std::string title() const override;
  int preferred_rows(const RobotView& view, int width) const override;
  int min_rows() const override { return 2; }
  void draw(Canvas& canvas, const RobotView& view) const override;
};

}  // namespace pmesh::dashboard
