// TextScreen and Canvas: what is put is what is read back, clipped, never wrapped.
#include <gtest/gtest.h>

#include "dashboard/canvas.h"
#include "dashboard/text_screen.h"

namespace pmesh::dashboard {
namespace {

TEST(TextScreen, PutTextIsReadBackWithItsAttribute) {
  TextScreen screen(3, 10);
  screen.put(1, 2, "abc", Attr::Alarm);
  EXPECT_EQ(screen.line(1), "  abc     ");
  EXPECT_EQ(screen.attr_at(1, 3), Attr::Alarm);
  EXPECT_EQ(screen.attr_at(1, 5), Attr::Normal);
  EXPECT_EQ(screen.text(), "\n  abc\n\n");
  EXPECT_EQ(screen.find("bc"), std::make_pair(1, 3));
}

TEST(TextScreen, ClipsAtEveryEdgeAndReplacesControlCharacters) {
  TextScreen screen(2, 5);
  screen.put(0, 3, "overflow");
  screen.put(1, -2, "xyz");
  screen.put(2, 0, "outside");
  screen.put(-1, 0, "outside");
  EXPECT_EQ(screen.line(0), "   ov");
  EXPECT_EQ(screen.line(1), "z    ");
  screen.put(0, 0, "\x1b[2J\n");
  EXPECT_EQ(screen.line(0), "?[2J?");
}

TEST(Canvas, DrawsAtItsOffsetAndNeverOutsideItsRectangle) {
  TextScreen screen(4, 10);
  Canvas canvas(screen, 1, 2, 2, 4);
  canvas.put(0, 0, "123456");
  canvas.put(1, 3, "ab");
  canvas.put(2, 0, "no");
  EXPECT_EQ(screen.line(0), "          ");
  EXPECT_EQ(screen.line(1), "  1234    ");
  EXPECT_EQ(screen.line(2), "     a    ");
  EXPECT_EQ(screen.line(3), "          ");
  Canvas beyond(screen, 3, 8, 5, 5);  // cut to the screen
  EXPECT_EQ(beyond.rows(), 1);
  EXPECT_EQ(beyond.cols(), 2);
}

}  // namespace
}  // namespace pmesh::dashboard
