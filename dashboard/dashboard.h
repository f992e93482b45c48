// Dashboard: the interactive state around the model: which robot is shown, paused or not, the
// help overlay, and what each key does. It renders a frame into any Screen, so the keys can be
// tested on a TextScreen; the ncurses loop in main only feeds it keys and time.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "dashboard/layout.h"
#include "dashboard/mesh_model.h"
#include "dashboard/screen.h"

namespace pmesh::dashboard {

class Dashboard {
 public:
  // Shows `robot` first (the --robot flag); tab moves on to the others the model has heard of.
  Dashboard(MeshModel& model, std::string robot, int domain);

  enum class KeyResult { Ignored, Redraw, Quit };
  // q quits, p pauses, r resets counters, tab switches robot, ? toggles help (any key closes it).
  KeyResult handle_key(int key, int64_t now_ns);

  // Draws the current frame (the frozen one while paused) into `screen`.
  void render(Screen& screen, int64_t now_ns);

  const std::string& robot() const { return robot_; }
  bool paused() const { return paused_; }
  bool help() const { return help_; }
  // Widgets the last frame had to leave out.
  const std::vector<std::string>& hidden() const { return hidden_; }

 private:
  std::vector<std::string> robots() const;
  RobotView current_view(int64_t now_ns) const;

  MeshModel& model_;
  std::string home_robot_;  // the --robot one: always a choice, heard from or not
  std::string robot_;
  int domain_;
  bool paused_ = false;
  bool help_ = false;
  int64_t paused_at_ns_ = 0;
  std::map<std::string, RobotView> frozen_;  // every robot's view when pause was pressed
  std::vector<std::string> frozen_robots_;
  Layout layout_;
  std::vector<std::string> hidden_;
};

}  // namespace pmesh::dashboard
