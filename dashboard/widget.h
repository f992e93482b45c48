// Widget: one panel of the dashboard (a "meter" in htop's sense). It says how many rows it would
// like at a given width and draws one robot's view into a Canvas of whatever size the layout
// gives it, cutting itself short when the canvas is smaller. Row 0 of every widget is its header.
#pragma once

#include <string>

#include "dashboard/canvas.h"
#include "dashboard/robot_view.h"

namespace pmesh::dashboard {

class Widget {
 public:
  virtual ~Widget() = default;
  virtual std::string title() const = 0;
  // Rows wanted at `width` columns, the header included.
  virtual int preferred_rows(const RobotView& view, int width) const = 0;
  // Fewer rows than this and the widget is not worth showing.
  virtual int min_rows() const { return 2; }
  virtual void draw(Canvas& canvas, const RobotView& view) const = 0;
};

}  // namespace pmesh::dashboard
