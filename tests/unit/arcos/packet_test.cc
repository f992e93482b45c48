// Framing and checksum against vectors computed by hand (each one's arithmetic is in its comment).
#include "services/arcos/packet.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace pmesh::arcos {
namespace {

using Bytes = std::vector<uint8_t>;

TEST(ArcosChecksum, EmptyPayloadIsZero) {
  EXPECT_EQ(checksum(Bytes{}), 0x0000);
}

TEST(ArcosChecksum, OddSingleByteIsXoredIntoLowByte) {
  // No pairs: sum 0; leftover 0x01 XOR 0 = 0x0001 (SYNC1).
  EXPECT_EQ(checksum(Bytes{0x01}), 0x0001);
  // Leftover 0x02: 0x0002 (SYNC2).
  EXPECT_EQ(checksum(Bytes{0x02}), 0x0002);
}

TEST(ArcosChecksum, EvenLengthAddsBigEndianWords) {
  // OPEN as ARIA sends it (comInt(OPEN, 1)): 01 3B 01 00 -> 0x013B + 0x0100 = 0x023B.
  EXPECT_EQ(checksum(Bytes{0x01, 0x3B, 0x01, 0x00}), 0x023B);
  // VEL 300: 0B 3B 2C 01 -> 0x0B3B + 0x2C01 = 0x373C.
  EXPECT_EQ(checksum(Bytes{0x0B, 0x3B, 0x2C, 0x01}), 0x373C);
}

TEST(ArcosChecksum, EvenLengthKeepsSixteenBits) {
  // VEL2 argument -251: 20 1B FB 00 -> 0x201B + 0xFB00 = 0x11B1B, kept to 16 bits: 0x1B1B.
  EXPECT_EQ(checksum(Bytes{0x20, 0x1B, 0xFB, 0x00}), 0x1B1B);
}

TEST(ArcosChecksum, OddLengthXorsNotAdds) {
  // 12 34 56: 0x1234, then 0x56 XOR: 0x1234 ^ 0x0056 = 0x1262.
  EXPECT_EQ(checksum(Bytes{0x12, 0x34, 0x56}), 0x1262);
  // 00 01 01: 0x0001 ^ 0x01 = 0x0000 (an addition would give 0x0002).
  EXPECT_EQ(checksum(Bytes{0x00, 0x01, 0x01}), 0x0000);
  // FF FF FF FF 01: 0xFFFF + 0xFFFF = 0x1FFFE -> 0xFFFE; 0xFFFE ^ 0x01 = 0xFFFF.
  EXPECT_EQ(checksum(Bytes{0xFF, 0xFF, 0xFF, 0xFF, 0x01}), 0xFFFF);
}

TEST(ArcosFrame, SyncPackets) {
  // Header, N = 1 + 2 = 3, payload, checksum high byte first.
  EXPECT_EQ(frame_packet(Bytes{0x00}), (Bytes{0xFA, 0xFB, 0x03, 0x00, 0x00, 0x00}));
  EXPECT_EQ(frame_packet(Bytes{0x01}), (Bytes{0xFA, 0xFB, 0x03, 0x01, 0x00, 0x01}));
  EXPECT_EQ(frame_packet(Bytes{0x02}), (Bytes{0xFA, 0xFB, 0x03, 0x02, 0x00, 0x02}));
}

TEST(ArcosFrame, CommandWithArgument) {
  // VEL 300: N = 4 + 2 = 6; checksum 0x373C sent as 37 3C.
  EXPECT_EQ(frame_packet(Bytes{0x0B, 0x3B, 0x2C, 0x01}),
            (Bytes{0xFA, 0xFB, 0x06, 0x0B, 0x3B, 0x2C, 0x01, 0x37, 0x3C}));
  // String argument "ab" to command 0x50: 50 2B 02 61 62 -> 0x502B + 0x0261 = 0x528C,
  // ^ 0x62 = 0x52EE; N = 5 + 2 = 7.
  EXPECT_EQ(frame_packet(Bytes{0x50, 0x2B, 0x02, 0x61, 0x62}),
            (Bytes{0xFA, 0xFB, 0x07, 0x50, 0x2B, 0x02, 0x61, 0x62, 0x52, 0xEE}));
}

TEST(ArcosFrame, LongestPayloadFitsAndLongerThrows) {
  const Bytes longest(kMaxPayload, 0x00);
  const Bytes framed = frame_packet(longest);
  ASSERT_EQ(framed.size(), kMaxPayload + 5);
  EXPECT_EQ(framed[2], 0xFF);  // 253 + 2
  EXPECT_THROW(frame_packet(Bytes(kMaxPayload + 1, 0x00)), std::length_error);
}

}  // namespace
}  // namespace pmesh::arcos
