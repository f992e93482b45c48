#include "dashboard/canvas.h"

#include <algorithm>
#include <string>

namespace pmesh::dashboard {

Canvas::Canvas(Screen& parent, int top, int left, int rows, int cols)
    : parent_(parent),
      top_(std::max(0, top)),
      left_(std::max(0, left)),
      rows_(std::max(0, std::min(rows, parent.rows() - std::max(0, top)))),
      cols_(std::max(0, std::min(cols, parent.cols() - std::max(0, left)))) {}

void Canvas::put(int row, int col, std::string_view text, Attr attr) {
  if (row < 0 || row >= rows_ || col >= cols_) return;
  if (col < 0) {
    if (static_cast<std::size_t>(-col) >= text.size()) return;
    text.remove_prefix(static_cast<std::size_t>(-col));
    col = 0;
  }
  const auto room = static_cast<std::size_t>(cols_ - col);
  if (text.size() > room) text = text.substr(0, room);
  parent_.put(top_ + row, left_ + col, text, attr);
}

void Canvas::clear() {
  const std::string blank(static_cast<std::size_t>(cols_), ' ');
  for (int r = 0; r < rows_; ++r)
    parent_.put(top_ + r, left_, blank, Attr::Normal);
}

}  // namespace pmesh::dashboard
