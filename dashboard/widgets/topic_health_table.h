// TopicHealthTable: per topic, for this robot: samples per second, age of the last sample, samples
// lost (sequence gaps), and, from the dashboard's reader, deadline misses and matched writers.
#pragma once

#include "dashboard/widget.h"

namespace pmesh::dashboard {

class TopicHealthTable final : public Widget {
 public:
  std::string title() const override;
  int preferred_rows(const RobotView& view, int width) const override;
  int min_rows() const override { return 3; }
  void draw(Canvas& canvas, const RobotView& view) const override;
};

}  // namespace pmesh::dashboard
