// ServicesPanel: each service's heartbeat for this robot: state, alive or gone (no heartbeat for
// more than 3 s, or STOPPED), age of the last beat, and its message.
#pragma once

#include "dashboard/widget.h"

namespace pmesh::dashboard {

class ServicesPanel final : public Widget {
 public:
  std::string title() const override;
  int preferred_rows(const RobotView& view, int width) const override;
  int min_rows() const override { return 2; }
  void draw(Canvas& canvas, const RobotView& view) const override;
};

}  // namespace pmesh::dashboard
