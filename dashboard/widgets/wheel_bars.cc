#include "dashboard/widgets/wheel_bars.h"

#include "dashboard/internal/format.h"

namespace pmesh::dashboard {
namespace {

void bar_row(Canvas& canvas, int row, const char* label, std::optional<float> value, bool stale) {
  canvas.put(row, 0, label, Attr::Normal);
  const int width = canvas.cols() - 7 - 7;
  if (!value) {
    canvas.put(row, 7, internal::bar(0, WheelBars::kFullScaleMps, width), Attr::Dim);
    canvas.put(row, canvas.cols() - 6, "   --", Attr::Dim);
    return;
  }
  canvas.put(row, 7, internal::bar(*value, WheelBars::kFullScaleMps, width),
             stale ? Attr::Dim : Attr::Bold);
  canvas.put(row, canvas.cols() - 6, internal::format("%+.2f", *value),
             stale ? Attr::Dim : Attr::Normal);
}

}  // namespace

std::string WheelBars::title() const {
  return "Wheels (m/s)";
}

int WheelBars::preferred_rows(const RobotView&, int) const {
  return 5;
}

void WheelBars::draw(Canvas& canvas, const RobotView& view) const {
  const auto& cmd = view.command;
  const auto& state = view.state;
  std::string tag;
  Attr tag_attr = Attr::Alarm;
  if (!cmd && !state) {
    tag = std::string(internal::kNoData);
    tag_attr = Attr::Dim;
  } else if ((cmd && cmd->fresh.stale) || (state && state->fresh.stale)) {
    tag = "STALE";
  } else if (state && (state->stalled_left || state->stalled_right)) {
    tag = state->stalled_left && state->stalled_right
              ? "STALL L+R"
              : (state->stalled_left ? "STALL L" : "STALL R");
  } else if (cmd && !cmd->source.empty()) {
    tag = std::string("by ").append(cmd->source);
    tag_attr = Attr::Dim;
  }
  internal::draw_header(canvas, title(), tag, tag_attr);
  const bool cmd_stale = cmd && cmd->fresh.stale;
  const bool state_stale = state && state->fresh.stale;
  bar_row(canvas, 1, "L cmd", cmd ? std::optional<float>(cmd->left_mps) : std::nullopt, cmd_stale);
  bar_row(canvas, 2, "L meas", state ? std::optional<float>(state->v_left_mps) : std::nullopt,
          state_stale);
  bar_row(canvas, 3, "R cmd", cmd ? std::optional<float>(cmd->right_mps) : std::nullopt, cmd_stale);
  bar_row(canvas, 4, "R meas", state ? std::optional<float>(state->v_right_mps) : std::nullopt,
          state_stale);
}

}  // namespace pmesh::dashboard
