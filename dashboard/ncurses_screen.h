// NcursesScreen: the Screen on a real terminal. Construction takes the terminal over (alternate
// screen, no echo, keys unbuffered, cursor hidden); destruction gives it back exactly as it was,
// also when the program stops on SIGINT or SIGTERM (the service skeleton turns those into a
// stop request, so the destructor runs) or unwinds from an exception. Colours are used when the
// terminal has them, bold/dim/reverse otherwise. Resizes arrive as KEY_RESIZE or are noticed by
// polling the terminal's size, and the screen adopts the new size before the next frame.
#pragma once

#include <chrono>
#include <optional>

#include "dashboard/screen.h"

namespace pmesh::dashboard {

class NcursesScreen final : public Screen {
 public:
  NcursesScreen();
  ~NcursesScreen() override;
  NcursesScreen(const NcursesScreen&) = delete;
  NcursesScreen& operator=(const NcursesScreen&) = delete;

  int rows() const override;
  int cols() const override;
  void put(int row, int col, std::string_view text, Attr attr = Attr::Normal) override;
  void clear() override;

  // Shows what was drawn since the last flush.
  void flush();

  // Waits up to `timeout` for a key; nullopt when none came. A terminal resize is handled here
  // and reported as kResized.
  std::optional<int> read_key(std::chrono::milliseconds wait);
  static constexpr int kResized = -2;

  bool has_colour() const { return colour_; }

 private:
  bool check_size();
  void* screen_ = nullptr;  // ncurses' SCREEN, kept opaque so that curses.h stays out of headers
  bool colour_ = false;
};

}  // namespace pmesh::dashboard
