// The stream parser: packets split anywhere, garbage, bad checksums, impossible counts,
// truncated packets; every case counted and followed by a good packet that still comes through.
#include "services/arcos/packet_parser.h"

#include <gtest/gtest.h>

#include <vector>

#include "services/arcos/packet.h"

namespace pmesh::arcos {
namespace {

using Bytes = std::vector<uint8_t>;

// VEL 300, framed by hand: FA FB, N = 6, 0B 3B 2C 01, checksum 0x0B3B + 0x2C01 = 0x373C.
Bytes vel300() {
  return {0xFA, 0xFB, 0x06, 0x0B, 0x3B, 0x2C, 0x01, 0x37, 0x3C};
}
Bytes vel300_payload() {
  return {0x0B, 0x3B, 0x2C, 0x01};
}
// SYNC1: FA FB 03 01 00 01.
Bytes sync1() {
  return {0xFA, 0xFB, 0x03, 0x01, 0x00, 0x01};
}

std::vector<Bytes> drain(PacketParser& p) {
  std::vector<Bytes> out;
  while (auto payload = p.next())
    out.push_back(*payload);
  return out;
}

Bytes cat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const Bytes& b : parts)
    out.insert(out.end(), b.begin(), b.end());
  return out;
}

TEST(ArcosParser, WholePackets) {
  PacketParser p;
  p.feed(cat({vel300(), sync1()}));
  auto got = drain(p);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0], vel300_payload());
  EXPECT_EQ(got[1], Bytes{0x01});
  EXPECT_EQ(p.stats().packets, 2u);
  EXPECT_EQ(p.stats().garbage_bytes, 0u);
  EXPECT_EQ(p.stats().dropped(), 0u);
}

TEST(ArcosParser, ByteByByte) {
  PacketParser p;
  const Bytes stream = cat({vel300(), sync1(), vel300()});
  std::vector<Bytes> got;
  for (uint8_t b : stream) {
    p.feed(std::span(&b, 1));
    for (auto& x : drain(p))
      got.push_back(x);
  }
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[2], vel300_payload());
  EXPECT_EQ(p.stats().dropped(), 0u);
}

TEST(ArcosParser, GarbageBeforeAndBetween) {
  PacketParser p;
  // 00 11 FA 22: the FA is not followed by FB, so all four are garbage; then 2 more between.
  p.feed(cat({{0x00, 0x11, 0xFA, 0x22}, vel300(), {0xFB, 0xFB}, sync1()}));
  auto got = drain(p);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(p.stats().garbage_bytes, 6u);
  EXPECT_EQ(p.stats().packets, 2u);
}

TEST(ArcosParser, LoneHeaderByteAtTheEndWaits) {
  PacketParser p;
  p.feed(Bytes{0x55, 0xFA});
  EXPECT_FALSE(p.next());
  EXPECT_EQ(p.stats().garbage_bytes, 1u);
  const Bytes vel = vel300();
  p.feed(Bytes(vel.begin() + 1, vel.end()));
  auto got = drain(p);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], vel300_payload());
}

TEST(ArcosParser, BadChecksumIsDroppedAndCounted) {
  PacketParser p;
  Bytes bad = vel300();
  bad.back() ^= 0x01;
  p.feed(cat({bad, sync1()}));
  auto got = drain(p);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], Bytes{0x01});
  EXPECT_EQ(p.stats().bad_checksums, 1u);
  EXPECT_EQ(p.stats().packets, 1u);
}

TEST(ArcosParser, CorruptPayloadByteIsABadChecksum) {
  PacketParser p;
  Bytes bad = vel300();
  bad[5] = 0x2D;  // 300 -> 301 without fixing the checksum
  p.feed(cat({bad, vel300()}));
  auto got = drain(p);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(p.stats().bad_checksums, 1u);
}

TEST(ArcosParser, ImpossibleCountsAreDropped) {
  PacketParser p;
  // N = 0, 1, 2 cannot hold a type byte and a checksum.
  p.feed(cat({{0xFA, 0xFB, 0x00}, {0xFA, 0xFB, 0x01}, {0xFA, 0xFB, 0x02}, sync1()}));
  auto got = drain(p);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(p.stats().bad_lengths, 3u);
  EXPECT_EQ(p.stats().garbage_bytes, 3u);  // the three count bytes
}

TEST(ArcosParser, PacketCutShortByTheNextOne) {
  PacketParser p;
  // The first 4 bytes of a VEL, then a whole VEL: the parser takes 9 bytes for the first, finds
  // the checksum wrong and the next header inside, and resumes there.
  const Bytes vel = vel300();
  p.feed(cat({Bytes(vel.begin(), vel.begin() + 4), vel300()}));
  auto got = drain(p);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], vel300_payload());
  EXPECT_EQ(p.stats().truncated, 1u);
  EXPECT_EQ(p.stats().bad_checksums, 0u);
}

TEST(ArcosParser, FakeHeaderWithLongCountDoesNotLoseWhatFollows) {
  PacketParser p;
  // Garbage that looks like a header announcing 200 bytes, then a good packet, then filler.
  p.feed(cat({{0xFA, 0xFB, 0xC8, 0x10, 0x20}, vel300()}));
  EXPECT_FALSE(p.next());  // still waiting for 200 bytes
  p.feed(Bytes(200, 0x00));
  auto got = drain(p);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], vel300_payload());
  EXPECT_EQ(p.stats().truncated, 1u);
  EXPECT_GE(p.stats().garbage_bytes, 190u);
}

TEST(ArcosParser, ResetCountsThePendingPacket) {
  PacketParser p;
  const Bytes vel = vel300();
  p.feed(Bytes(vel.begin(), vel.begin() + 5));
  EXPECT_FALSE(p.next());
  p.reset();
  EXPECT_EQ(p.stats().truncated, 1u);
  p.feed(vel300());
  EXPECT_EQ(drain(p).size(), 1u);
}

TEST(ArcosParser, FramedPayloadsOfEveryLengthComeBack) {
  PacketParser p;
  for (std::size_t n = 1; n <= kMaxPayload; n += 13) {
    Bytes payload(n);
    for (std::size_t i = 0; i < n; ++i)
      payload[i] = static_cast<uint8_t>(i * 37 + n);
    p.feed(frame_packet(payload));
    auto got = p.next();
    ASSERT_TRUE(got) << n;
    EXPECT_EQ(*got, payload);
  }
  EXPECT_EQ(p.stats().dropped(), 0u);
}

}  // namespace
}  // namespace pmesh::arcos
