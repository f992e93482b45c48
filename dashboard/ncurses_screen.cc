#include "dashboard/ncurses_screen.h"

// Functions, not macros: the macros (clear, erase, timeout...) would rewrite our own names.
#define NCURSES_NOMACROS
#include <curses.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "dashboard/internal/printable.h"

namespace pmesh::dashboard {
namespace {

enum Pair : short { kGood = 1, kNotice, kWarn, kAlarm, kTitle };

// The look of each attribute, with and without colour.
chtype look(Attr attr, bool colour) {
  if (colour) {
    switch (attr) {
      case Attr::Normal:
        return A_NORMAL;
      case Attr::Bold:
        return A_BOLD;
      case Attr::Dim:
        return A_DIM;
      case Attr::Good:
        return COLOR_PAIR(kGood);
      case Attr::Notice:
        return COLOR_PAIR(kNotice);
      case Attr::Warn:
        return COLOR_PAIR(kWarn) | A_BOLD;
      case Attr::Alarm:
        return COLOR_PAIR(kAlarm) | A_BOLD;
      case Attr::Title:
        return COLOR_PAIR(kTitle) | A_BOLD;
    }
    return A_NORMAL;
  }
  switch (attr) {
    case Attr::Normal:
      return A_NORMAL;
    case Attr::Bold:
      return A_BOLD;
    case Attr::Dim:
      return A_DIM;
    case Attr::Good:
      return A_NORMAL;
    case Attr::Notice:
      return A_UNDERLINE;
    case Attr::Warn:
      return A_BOLD;
    case Attr::Alarm:
      return A_REVERSE | A_BOLD;
    case Attr::Title:
      return A_REVERSE;
  }
  return A_NORMAL;
}

}  // namespace

NcursesScreen::NcursesScreen() {
  if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO)) {
    throw std::runtime_error("pioneer-dashboard needs a terminal; use --once for plain text");
  }
  // newterm instead of initscr: initscr exits the process on a bad TERM, newterm lets us report it.
  screen_ = newterm(nullptr, stdout, stdin);
  if (screen_ == nullptr) {
    const char* term = std::getenv("TERM");
    throw std::runtime_error(std::string("cannot use terminal type '") + (term ? term : "(unset)") +
                             "'");
  }
  set_escdelay(25);  // Esc closes the help at once, not after ncurses' default second
  cbreak();  // keys one at a time; Ctrl-C still signals, and the signal thread stops the loop
  noecho();
  keypad(stdscr, TRUE);
  curs_set(0);
  colour_ = has_colors();
  if (colour_) {
    start_color();
    // The terminal's own background where it allows that, black otherwise.
    const short background = use_default_colors() == OK ? -1 : COLOR_BLACK;
    init_pair(kGood, COLOR_GREEN, background);
    init_pair(kNotice, COLOR_YELLOW, background);
    init_pair(kWarn, COLOR_YELLOW, background);
    init_pair(kAlarm, COLOR_RED, background);
    init_pair(kTitle, COLOR_WHITE, COLOR_BLUE);
  }
}

NcursesScreen::~NcursesScreen() {
  curs_set(1);
  endwin();
  delscreen(static_cast<SCREEN*>(screen_));
  std::fflush(stdout);
}

int NcursesScreen::rows() const {
  return LINES;
}
int NcursesScreen::cols() const {
  return COLS;
}

void NcursesScreen::put(int row, int col, std::string_view text, Attr attr) {
  if (row < 0 || row >= LINES) return;
  const chtype a = look(attr, colour_);
  for (std::size_t i = 0; i < text.size(); ++i) {
    const int c = col + static_cast<int>(i);
    if (c < 0) continue;
    if (c >= COLS) break;
    // mvaddch at the bottom-right corner scrolls on some terminals; mvwaddch with scrollok off
    // returns an error there instead, which is harmless.
    mvaddch(row, c,
            static_cast<chtype>(static_cast<unsigned char>(internal::printable(text[i]))) | a);
  }
}

void NcursesScreen::clear() {
  ::erase();
}

void NcursesScreen::flush() {
  ::refresh();
}

bool NcursesScreen::check_size() {
  // ncurses learns of a resize through SIGWINCH, which another thread of this process may
  // receive; asking the terminal directly catches every case.
  winsize ws{};
  if (ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) != 0 || ws.ws_row == 0 || ws.ws_col == 0) return false;
  if (ws.ws_row == LINES && ws.ws_col == COLS) return false;
  resizeterm(ws.ws_row, ws.ws_col);
  return true;
}

std::optional<int> NcursesScreen::read_key(std::chrono::milliseconds wait) {
  if (check_size()) return kResized;
  ::timeout(static_cast<int>(wait.count()));
  const int key = getch();
  if (key == KEY_RESIZE) {
    check_size();
    return kResized;
  }
  if (key == ERR) {
    if (check_size()) return kResized;
    return std::nullopt;
  }
  return key;
}

}  // namespace pmesh::dashboard
