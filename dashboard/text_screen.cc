#include "dashboard/text_screen.h"

#include <algorithm>

#include "dashboard/internal/printable.h"

namespace pmesh::dashboard {

TextScreen::TextScreen(int rows, int cols) : rows_(std::max(0, rows)), cols_(std::max(0, cols)) {
  clear();
}

void TextScreen::put(int row, int col, std::string_view text, Attr attr) {
  if (row < 0 || row >= rows_) return;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const int c = col + static_cast<int>(i);
    if (c < 0) continue;
    if (c >= cols_) break;
    chars_[row][c] = internal::printable(text[i]);
    attrs_[row][c] = attr;
  }
}

void TextScreen::clear() {
  chars_.assign(rows_, std::string(cols_, ' '));
  attrs_.assign(rows_, std::vector<Attr>(cols_, Attr::Normal));
}

std::string TextScreen::line(int row) const {
  if (row < 0 || row >= rows_) return {};
  return chars_[row];
}

std::string TextScreen::text() const {
  std::string out;
  for (const auto& row : chars_) {
    const auto end = row.find_last_not_of(' ');
    if (end != std::string::npos) out.append(row, 0, end + 1);
    out += '\n';
  }
  return out;
}

Attr TextScreen::attr_at(int row, int col) const {
  if (row < 0 || row >= rows_ || col < 0 || col >= cols_) return Attr::Normal;
  return attrs_[row][col];
}

bool TextScreen::contains(std::string_view needle) const {
  return find(needle).first >= 0;
}

std::pair<int, int> TextScreen::find(std::string_view needle) const {
  for (int r = 0; r < rows_; ++r) {
    const auto pos = chars_[r].find(needle);
    if (pos != std::string::npos) return {r, static_cast<int>(pos)};
  }
  return {-1, -1};
}

}  // namespace pmesh::dashboard
