// Layout: composes the widgets into one frame: a title bar, the widgets in one, two or three
// columns depending on the width, a footer with the keys, and the help overlay on top when asked.
// Each column gives its widgets the rows they want, in order of importance; a widget that no
// longer fits is cut short or left out (and named in the footer), so any size from 80x24 up
// (and smaller, less gracefully) draws without overflowing.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dashboard/robot_view.h"
#include "dashboard/screen.h"
#include "dashboard/widget.h"

namespace pmesh::dashboard {

// What the frame says besides the robot's view.
struct FrameInfo {
  int robot_index = 0;  // of the robots known, 0-based; robot_count 0 when none
  int robot_count = 0;
  int domain = 0;
  bool paused = false;
  bool help = false;
};

class Layout {
 public:
  Layout();
  ~Layout();

  // Clears `screen` and draws the frame. Returns the titles of the widgets left out.
  std::vector<std::string> draw(Screen& screen, const RobotView& view, const FrameInfo& info) const;

  // The help overlay alone (drawn by draw() when info.help).
  static void draw_help(Screen& screen);

 private:
  std::vector<std::unique_ptr<Widget>> widgets_;
};

}  // namespace pmesh::dashboard
