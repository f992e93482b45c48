// TextScreen: a Screen in memory. Tests draw widgets into it and read back the characters and
// attributes; --once prints it as plain text.
#pragma once

#include <string>
#include <vector>

#include "dashboard/screen.h"

namespace pmesh::dashboard {

class TextScreen final : public Screen {
 public:
  TextScreen(int rows, int cols);

  int rows() const override { return rows_; }
  int cols() const override { return cols_; }
  void put(int row, int col, std::string_view text, Attr attr = Attr::Normal) override;
  void clear() override;

  // One row exactly as wide as the screen.
  std::string line(int row) const;
  // Every row with trailing blanks removed, joined by '\n' (and ending with one).
  std::string text() const;
  Attr attr_at(int row, int col) const;
  // Whether `needle` occurs on any row (a match never spans two rows).
  bool contains(std::string_view needle) const;
  // The first (row, col) where `needle` starts, or (-1, -1).
  std::pair<int, int> find(std::string_view needle) const;

 private:
  int rows_;
  int cols_;
  std::vector<std::string> chars_;
  std::vector<std::vector<Attr>> attrs_;
};

}  // namespace pmesh::dashboard
