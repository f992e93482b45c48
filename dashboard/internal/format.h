// Small drawing and formatting helpers the widgets share: section headers, numbers with units,
// centre-zero bars, sparklines and the attribute that goes with a distance or an age.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "dashboard/canvas.h"
#include "dashboard/robot_view.h"

namespace pmesh::dashboard::internal {

// printf into a std::string.
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

// Row 0: "-- Title ------------ tag" across the canvas, the tag (e.g. "STALE 2.1s") at the right.
void draw_header(Canvas& canvas, std::string_view title, std::string_view tag = {},
                 Attr tag_attr = Attr::Title);

// The header tag for data of this freshness: "" when fresh, "STALE 2.1s" when stale.
std::string stale_tag(const Freshness& f);
// "no data" header tag and the attribute for absent data.
inline constexpr std::string_view kNoData = "no data";

// Nearer is more alarming: Alarm under 0.3 m, Warn under 0.6 m, Notice under 1 m, else Good.
// Stale data is Dim whatever its value.
Attr distance_attr(float metres, bool stale);

// A centre-zero bar `width` cells wide (made odd): '|' in the middle, '#' from the middle
// towards the side of the sign, one cell per (full_scale / half-width); '>' or '<' at the end
// when the value is beyond full scale. Returns the bar's text.
std::string bar(float value, float full_scale, int width);

// One character per value, from "_.-~=+*#" (low to high) between lo and hi.
std::string sparkline(const std::vector<float>& values, float lo, float hi);

const char* mode_name(ControllerMode mode);
const char* source_name(InputSource source);
const char* link_name(LinkStatus link);
const char* state_name(ServiceState state);

// "0.42" for a range; "far" when there was no echo.
std::string range_text(const SonarBeam& beam);

}  // namespace pmesh::dashboard::internal
