#include "dashboard/layout.h"

#include <algorithm>
#include <ctime>

#include "dashboard/canvas.h"
#include "dashboard/internal/format.h"
#include "dashboard/widgets/controller_panel.h"
#include "dashboard/widgets/robot_panel.h"
#include "dashboard/widgets/services_panel.h"
#include "dashboard/widgets/sonar_numbers.h"
#include "dashboard/widgets/sonar_ring.h"
#include "dashboard/widgets/sparklines.h"
#include "dashboard/widgets/stereo_panel.h"
#include "dashboard/widgets/topic_health_table.h"
#include "dashboard/widgets/wheel_bars.h"

namespace pmesh::dashboard {
namespace {

// Indices into widgets_, in the order they are made in the constructor.
enum W : int { kRing, kNumbers, kController, kStereo, kWheels, kRobot, kHealth, kServices, kSpark };

// Which widgets go in which column, most important first within each.
std::vector<std::vector<int>> columns_for(int width) {
  if (width >= 120)
    return {
        {kRing, kNumbers, kSpark}, {kController, kStereo, kWheels, kRobot}, {kHealth, kServices}};
  if (width >= 76)
    return {{kRing, kNumbers, kHealth, kSpark}, {kController, kStereo, kWheels, kRobot, kServices}};
  return {{kController, kWheels, kRing, kNumbers, kStereo, kRobot, kServices, kHealth, kSpark}};
}

std::string clock_text(int64_t now_ns) {
  const std::time_t t = static_cast<std::time_t>(now_ns / 1'000'000'000);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[16];
  std::strftime(buf, sizeof buf, "%H:%M:%S", &tm);
  return buf;
}

void draw_title(Screen& screen, const RobotView& view, const FrameInfo& info) {
  std::string robots = info.robot_count > 0
                           ? internal::format(" (%d/%d)", info.robot_index + 1, info.robot_count)
                           : std::string(" (nothing heard yet)");
  std::string line = " pioneer-dashboard | robot ";
  line.append(view.robot)
      .append(robots)
      .append(
          internal::format(" | domain %d | %s UTC", info.domain, clock_text(view.now_ns).c_str()));
  if (static_cast<int>(line.size()) < screen.cols())
    line.append(static_cast<std::size_t>(screen.cols()) - line.size(), ' ');
  screen.put(0, 0, line, Attr::Title);
  if (info.paused) screen.put(0, std::max(0, screen.cols() - 9), " PAUSED ", Attr::Alarm);
}

void draw_footer(Screen& screen, const std::vector<std::string>& hidden) {
  const int row = screen.rows() - 1;
  std::string line = internal::format(" q quit  p pause  r reset  tab robot  ? help | %dx%d",
                                      screen.cols(), screen.rows());
  screen.put(row, 0, line, Attr::Dim);
  if (!hidden.empty()) {
    std::string names;
    for (const auto& h : hidden)
      names += (names.empty() ? "" : ", ") + h;
    screen.put(row, static_cast<int>(line.size()), std::string(" | hidden: ").append(names),
               Attr::Notice);
  }
}

}  // namespace

Layout::Layout() {
  widgets_.push_back(std::make_unique<SonarRing>());
  widgets_.push_back(std::make_unique<SonarNumbers>());
  widgets_.push_back(std::make_unique<ControllerPanel>());
  widgets_.push_back(std::make_unique<StereoPanel>());
  widgets_.push_back(std::make_unique<WheelBars>());
  widgets_.push_back(std::make_unique<RobotPanel>());
  widgets_.push_back(std::make_unique<TopicHealthTable>());
  widgets_.push_back(std::make_unique<ServicesPanel>());
  widgets_.push_back(std::make_unique<Sparklines>());
}

Layout::~Layout() = default;

std::vector<std::string> Layout::draw(Screen& screen, const RobotView& view,
                                      const FrameInfo& info) const {
  screen.clear();
  std::vector<std::string> hidden;
  if (screen.rows() <= 0 || screen.cols() <= 0) return hidden;
  draw_title(screen, view, info);
  const int top = 1;
  const int bottom = screen.rows() - 1;  // the footer's row
  const auto columns = columns_for(screen.cols());
  const int n = static_cast<int>(columns.size());
  const int gap = 1;
  const int width = (screen.cols() - gap * (n - 1)) / n;
  for (int c = 0; c < n; ++c) {
    const int left = c * (width + gap);
    // The last column takes what rounding left over.
    const int w = c == n - 1 ? screen.cols() - left : width;
    int row = top;
    for (int index : columns[static_cast<std::size_t>(c)]) {
      const Widget& widget = *widgets_[static_cast<std::size_t>(index)];
      const int want = widget.preferred_rows(view, w);
      const int room = bottom - row;
      if (room < widget.min_rows()) {
        hidden.push_back(widget.title());
        continue;
      }
      Canvas canvas(screen, row, left, std::min(want, room), w);
      widget.draw(canvas, view);
      row += std::min(want, room);
    }
  }
  if (screen.rows() >= 2) draw_footer(screen, hidden);
  if (info.help) draw_help(screen);
  return hidden;
}

void Layout::draw_help(Screen& screen) {
  static const char* const kLines[] = {
      "pioneer-dashboard: what the mesh says about one robot",
      "",
      "  q        quit (the terminal is restored)",
      "  p        pause / resume the display (data keeps arriving)",
      "  r        reset counters: received, lost, deadline misses, rates",
      "  tab      next robot, when several share the domain",
      "  ?        this help; any key closes it",
      "",
      "Sonar ring: beams around the robot (front up), '*' marks the echo,",
      "  nearer is more alarming. Stale data is dim and tagged STALE.",
      "Controller: mode, the three fuzzy inputs and their sources.",
      "Wheels: commanded (WheelCommand) vs measured (RobotState).",
      "Topic health: rate, age of last sample, lost (sequence gaps),",
      "  deadline misses (dl) and matched writers (w) of each topic.",
      "Services: heartbeats; GONE when silent > 3 s or STOPPED.",
  };
  constexpr int kCount = static_cast<int>(sizeof kLines / sizeof kLines[0]);
  const int w = std::min(screen.cols(), 72);
  const int h = std::min(screen.rows(), kCount + 2);
  const int top = std::max(0, (screen.rows() - h) / 2);
  const int left = std::max(0, (screen.cols() - w) / 2);
  Canvas box(screen, top, left, h, w);
  box.clear();
  std::string edge(static_cast<std::size_t>(std::max(2, w)), '-');
  edge.front() = '+';
  edge.back() = '+';
  box.put(0, 0, edge, Attr::Title);
  box.put(0, 2, " Help ", Attr::Title);
  Canvas inside(box, 1, 2, h - 2, w - 4);  // keeps long lines off the right edge
  for (int i = 0; i < kCount && i + 1 < h - 1; ++i) {
    box.put(i + 1, 0, "|", Attr::Title);
    inside.put(i, 0, kLines[i], i == 0 ? Attr::Bold : Attr::Normal);
    box.put(i + 1, w - 1, "|", Attr::Title);
  }
  box.put(h - 1, 0, edge, Attr::Title);
}

}  // namespace pmesh::dashboard
