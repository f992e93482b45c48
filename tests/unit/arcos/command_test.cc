// Command argument encoding and decoding against hand-computed payloads.
#include "services/arcos/command.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace pmesh::arcos {
namespace {

using Bytes = std::vector<uint8_t>;

TEST(ArcosCommand, NoArgument) {
  EXPECT_EQ(command_payload(Cmd::Pulse), (Bytes{0x00}));
  EXPECT_EQ(command_payload(Cmd::SetO), (Bytes{0x07}));
}

TEST(ArcosCommand, PositiveIntegerIsLittleEndianMagnitude) {
  // 300 = 0x012C -> 3B 2C 01.
  EXPECT_EQ(command_payload(Cmd::Vel, 300), (Bytes{0x0B, 0x3B, 0x2C, 0x01}));
  // 0 is non-negative: 3B 00 00.
  EXPECT_EQ(command_payload(Cmd::Enable, 0), (Bytes{0x04, 0x3B, 0x00, 0x00}));
  // 1 -> 3B 01 00.
  EXPECT_EQ(command_payload(Cmd::Sonar, 1), (Bytes{0x1C, 0x3B, 0x01, 0x00}));
}

TEST(ArcosCommand, NegativeIntegerIsTypeAndMagnitude) {
  // -300: 1B, magnitude 0x012C -> 1B 2C 01 (not two's complement).
  EXPECT_EQ(command_payload(Cmd::Vel, -300), (Bytes{0x0B, 0x1B, 0x2C, 0x01}));
  // RVEL -15 = 21 (0x15): 15 1B 0F 00.
  EXPECT_EQ(command_payload(Cmd::RVel, -15), (Bytes{0x15, 0x1B, 0x0F, 0x00}));
}

TEST(ArcosCommand, OutOfRangeIsClampedNotWrapped) {
  // 70000 would wrap to 0x1170; clamped to 65535 = FF FF.
  EXPECT_EQ(command_payload(Cmd::Vel, 70000), (Bytes{0x0B, 0x3B, 0xFF, 0xFF}));
  EXPECT_EQ(command_payload(Cmd::Vel, -70000), (Bytes{0x0B, 0x1B, 0xFF, 0xFF}));
}

TEST(ArcosCommand, StringArgument) {
  // "p3at": 2B, length 4, 'p' 0x70 '3' 0x33 'a' 0x61 't' 0x74.
  EXPECT_EQ(command_payload(uint8_t{0x50}, std::string_view("p3at")),
            (Bytes{0x50, 0x2B, 0x04, 0x70, 0x33, 0x61, 0x74}));
  const std::string long_text(300, 'x');
  EXPECT_EQ(command_payload(uint8_t{0x50}, long_text).size(), 3 + kMaxStringArg);
}

TEST(ArcosCommand, Vel2ArgumentFollowsAria) {
  // left 15, right -15 (0xF1): 0x0FF1 = 4081, positive.
  EXPECT_EQ(vel2_argument(15, -15), 4081);
  // left -1 (0xFF), right 5: 0xFF05 as a signed short = -(0x10000 - 0xFF05) = -251.
  EXPECT_EQ(vel2_argument(-1, 5), -251);
  // Its payload: 20 1B FB 00.
  EXPECT_EQ(command_payload(Cmd::Vel2, vel2_argument(-1, 5)), (Bytes{0x20, 0x1B, 0xFB, 0x00}));
  // left -128 (0x80), right 0: 0x8000 = -32768, magnitude 0x8000 -> 1B 00 80.
  EXPECT_EQ(command_payload(Cmd::Vel2, vel2_argument(-128, 0)), (Bytes{0x20, 0x1B, 0x00, 0x80}));
}

TEST(ArcosCommand, Vel2WheelsInvertsTheArgument) {
  const Vel2Wheels a = vel2_wheels(-251);
  EXPECT_EQ(a.left, -1);
  EXPECT_EQ(a.right, 5);
  const Vel2Wheels b = vel2_wheels(4081);
  EXPECT_EQ(b.left, 15);
  EXPECT_EQ(b.right, -15);
  // A client that sends the 16 bits as an unsigned magnitude (0xFF05 = 65285) means the same.
  const Vel2Wheels c = vel2_wheels(65285);
  EXPECT_EQ(c.left, -1);
  EXPECT_EQ(c.right, 5);
  for (int l = -128; l <= 127; l += 5) {
    for (int r = -128; r <= 127; r += 7) {
      const Vel2Wheels w =
          vel2_wheels(vel2_argument(static_cast<int8_t>(l), static_cast<int8_t>(r)));
      EXPECT_EQ(w.left, l);
      EXPECT_EQ(w.right, r);
    }
  }
}

TEST(ArcosCommand, ParseHandVectors) {
  auto none = parse_command(Bytes{0x02});
  ASSERT_TRUE(none);
  EXPECT_EQ(none->number, 2);
  EXPECT_EQ(none->arg, Command::Arg::None);

  auto pos = parse_command(Bytes{0x0B, 0x3B, 0x2C, 0x01});
  ASSERT_TRUE(pos);
  EXPECT_EQ(pos->number, 11);
  EXPECT_EQ(pos->arg, Command::Arg::Int);
  EXPECT_EQ(pos->value, 300);

  auto neg = parse_command(Bytes{0x15, 0x1B, 0x0F, 0x00});
  ASSERT_TRUE(neg);
  EXPECT_EQ(neg->value, -15);

  auto str = parse_command(Bytes{0x50, 0x2B, 0x02, 0x61, 0x62});
  ASSERT_TRUE(str);
  EXPECT_EQ(str->arg, Command::Arg::String);
  EXPECT_EQ(str->text, "ab");

  // Trailing bytes after a complete argument are ignored.
  auto trailing = parse_command(Bytes{0x0B, 0x3B, 0x01, 0x00, 0x99});
  ASSERT_TRUE(trailing);
  EXPECT_EQ(trailing->value, 1);
}

TEST(ArcosCommand, ParseRejectsMalformed) {
  EXPECT_FALSE(parse_command(Bytes{}));
  EXPECT_FALSE(parse_command(Bytes{0x0B, 0x3B}));        // magnitude missing
  EXPECT_FALSE(parse_command(Bytes{0x0B, 0x3B, 0x01}));  // one byte of it
  EXPECT_FALSE(parse_command(Bytes{0x0B, 0x1B, 0x01}));
  EXPECT_FALSE(parse_command(Bytes{0x0B, 0x42, 0x01, 0x00}));  // unknown argument type
  EXPECT_FALSE(parse_command(Bytes{0x50, 0x2B}));              // no length
  EXPECT_FALSE(parse_command(Bytes{0x50, 0x2B, 0x03, 0x61}));  // string cut short
}

TEST(ArcosCommand, RoundTripOverTheRange) {
  for (int v = -65535; v <= 65535; v += 257) {
    auto c = parse_command(command_payload(Cmd::Vel, v));
    ASSERT_TRUE(c);
    EXPECT_EQ(c->value, v);
  }
}

}  // namespace
}  // namespace pmesh::arcos
