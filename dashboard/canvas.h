// Canvas: a rectangle of a Screen that a widget draws into with its own (0, 0) origin. Whatever a
// widget writes outside its rectangle is cut off, so no widget can spill into another's space.
#pragma once

#include <string_view>

#include "dashboard/screen.h"

namespace pmesh::dashboard {

class Canvas final : public Screen {
 public:
  // The part of `parent` from (top, left) of the given size, itself clipped to the parent.
  Canvas(Screen& parent, int top, int left, int rows, int cols);

  int rows() const override { return rows_; }
  int cols() const override { return cols_; }
  void put(int row, int col, std::string_view text, Attr attr = Attr::Normal) override;
  // Blanks this rectangle only.
  void clear() override;

 private:
  Screen& parent_;
  int top_;
  int left_;
  int rows_;
  int cols_;
};

}  // namespace pmesh::dashboard
