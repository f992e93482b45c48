#include "dashboard/dashboard.h"

#include <algorithm>

namespace pmesh::dashboard {

Dashboard::Dashboard(MeshModel& model, std::string robot, int domain)
    : model_(model), home_robot_(robot), robot_(std::move(robot)), domain_(domain) {}

std::vector<std::string> Dashboard::robots() const {
  std::vector<std::string> names = paused_ ? frozen_robots_ : model_.robots();
  // The robot asked for on the command line is always one of the choices, heard from or not.
  for (const std::string* name : {&home_robot_, &robot_}) {
    if (std::find(names.begin(), names.end(), *name) == names.end()) names.push_back(*name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

RobotView Dashboard::current_view(int64_t now_ns) const {
  if (paused_) {
    const auto it = frozen_.find(robot_);
    if (it != frozen_.end()) return it->second;
    return model_.view(robot_, paused_at_ns_);
  }
  return model_.view(robot_, now_ns);
}

Dashboard::KeyResult Dashboard::handle_key(int key, int64_t now_ns) {
  if (help_) {
    // Any key closes the help; q still quits.
    help_ = false;
    return key == 'q' || key == 'Q' ? KeyResult::Quit : KeyResult::Redraw;
  }
  switch (key) {
    case 'q':
    case 'Q':
      return KeyResult::Quit;
    case 'p':
    case 'P':
    case ' ':
      paused_ = !paused_;
      frozen_.clear();
      frozen_robots_.clear();
      if (paused_) {
        paused_at_ns_ = now_ns;
        frozen_robots_ = model_.robots();
        for (const auto& name : frozen_robots_)
          frozen_.emplace(name, model_.view(name, now_ns));
      }
      return KeyResult::Redraw;
    case 'r':
    case 'R':
      model_.reset_counters();
      return KeyResult::Redraw;
    case '\t': {
      const auto names = robots();
      auto it = std::find(names.begin(), names.end(), robot_);
      robot_ = (it == names.end() || std::next(it) == names.end()) ? names.front() : *std::next(it);
      return KeyResult::Redraw;
    }
    case '?':
    case 'h':
    case 'H':
      help_ = true;
      return KeyResult::Redraw;
    default:
      return KeyResult::Ignored;
  }
}

void Dashboard::render(Screen& screen, int64_t now_ns) {
  const RobotView view = current_view(now_ns);
  FrameInfo info;
  const auto names = robots();
  const auto it = std::find(names.begin(), names.end(), robot_);
  info.robot_index = static_cast<int>(it - names.begin());
  info.robot_count = static_cast<int>(names.size());
  info.domain = domain_;
  info.paused = paused_;
  info.help = help_;
  hidden_ = layout_.draw(screen, view, info);
}

}  // namespace pmesh::dashboard
