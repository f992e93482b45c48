// Screen: where the dashboard draws. A grid of character cells, each written with an attribute
// that says what the text means (normal, emphasised, dim, or an alarm level), not how it looks:
// each implementation maps attributes to what its terminal can show. NcursesScreen draws on a
// real terminal, TextScreen into memory for tests and --once.
#pragma once

#include <cstdint>
#include <string_view>

namespace pmesh::dashboard {

enum class Attr : uint8_t {
  Normal,
  Bold,    // emphasis: values, headings
  Dim,     // stale or absent data, secondary text
  Good,    // healthy: alive, connected, far away
  Notice,  // worth a look: getting near, degraded
  Warn,    // near, lost samples, reconnecting
  Alarm,   // very near, gone, stopped, emergency
  Title,   // title bar and section headers
};

class Screen {
 public:
  virtual ~Screen() = default;
  virtual int rows() const = 0;
  virtual int cols() const = 0;
  // Writes `text` from (row, col) rightwards, on one row. What falls outside the screen is
  // dropped, never wrapped; bytes that are not printable ASCII are shown as '?'.
  virtual void put(int row, int col, std::string_view text, Attr attr = Attr::Normal) = 0;
  // Blanks the whole screen.
  virtual void clear() = 0;
};

}  // namespace pmesh::dashboard
