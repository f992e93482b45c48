// SIP encoding against a hand-written payload, round trips with and without the optional
// trailing fields, truncated SIPs, and the SYNC2 reply.
#include "services/arcos/sip.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace pmesh::arcos {
namespace {

using Bytes = std::vector<uint8_t>;

StandardSip example() {
  StandardSip s;
  s.moving = true;
  s.x = 0x0102;
  s.y = 0x0304;
  s.heading = -2;
  s.left_vel = 300;
  s.right_vel = -300;
  s.battery = 125;
  s.stall_bumpers = 0x0101;
  s.control = 0;
  s.flags = 0x0003;
  s.compass = 45;
  s.sonars = {{3, 1000}};
  return s;
}

// The example, byte by byte (integers little-endian):
//   33            moving
//   02 01         x 0x0102
//   04 03         y 0x0304
//   FE FF         heading -2
//   2C 01         left 300 = 0x012C
//   D4 FE         right -300 = 0x10000 - 300 = 0xFED4
//   7D            battery 125 (12.5 V)
//   01 01         stall: left (bit 0) and right (bit 8)
//   00 00         control
//   03 00         flags: motors enabled, sonar
//   2D            compass 45
//   01            one reading
//   03 E8 03      sonar 3, 1000 mm = 0x03E8
const Bytes kExampleBytes = {0x33, 0x02, 0x01, 0x04, 0x03, 0xFE, 0xFF, 0x2C, 0x01, 0xD4, 0xFE, 0x7D,
                             0x01, 0x01, 0x00, 0x00, 0x03, 0x00, 0x2D, 0x01, 0x03, 0xE8, 0x03};

void expect_same(const StandardSip& a, const StandardSip& b) {
  EXPECT_EQ(a.moving, b.moving);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.heading, b.heading);
  EXPECT_EQ(a.left_vel, b.left_vel);
  EXPECT_EQ(a.right_vel, b.right_vel);
  EXPECT_EQ(a.battery, b.battery);
  EXPECT_EQ(a.stall_bumpers, b.stall_bumpers);
  EXPECT_EQ(a.control, b.control);
  EXPECT_EQ(a.flags, b.flags);
  EXPECT_EQ(a.compass, b.compass);
  ASSERT_EQ(a.sonars.size(), b.sonars.size());
  for (std::size_t i = 0; i < a.sonars.size(); ++i) {
    EXPECT_EQ(a.sonars[i].index, b.sonars[i].index);
    EXPECT_EQ(a.sonars[i].range, b.sonars[i].range);
  }
  EXPECT_EQ(a.grip_state, b.grip_state);
  EXPECT_EQ(a.anport, b.anport);
  EXPECT_EQ(a.analog, b.analog);
  EXPECT_EQ(a.digin, b.digin);
  EXPECT_EQ(a.digout, b.digout);
  EXPECT_EQ(a.battery_x10, b.battery_x10);
  EXPECT_EQ(a.charge_state, b.charge_state);
  EXPECT_EQ(a.rot_vel, b.rot_vel);
  EXPECT_EQ(a.fault_flags, b.fault_flags);
}

TEST(ArcosSip, EncodesTheHandWrittenBytes) {
  EXPECT_EQ(encode_sip(example()), kExampleBytes);
  EXPECT_EQ(kExampleBytes.size(), kSipMandatoryBytes + 3);
}

TEST(ArcosSip, DecodesTheHandWrittenBytes) {
  std::string error;
  auto sip = decode_sip(kExampleBytes, &error);
  ASSERT_TRUE(sip) << error;
  expect_same(*sip, example());
  EXPECT_FALSE(sip->rot_vel);
  EXPECT_FALSE(sip->grip_state);
}

TEST(ArcosSip, StoppedType) {
  StandardSip s = example();
  s.moving = false;
  const Bytes b = encode_sip(s);
  EXPECT_EQ(b[0], 0x32);
  auto d = decode_sip(b);
  ASSERT_TRUE(d);
  EXPECT_FALSE(d->moving);
}

TEST(ArcosSip, RoundTripWithAllOptionalFields) {
  StandardSip s = example();
  s.sonars = {{0, 5000}, {7, 150}, {4, 0xFFFF}};
  s.grip_state = 1;
  s.anport = 2;
  s.analog = 3;
  s.digin = 4;
  s.digout = 5;
  s.battery_x10 = 131;
  s.charge_state = 2;
  s.rot_vel = -123;
  s.fault_flags = 0x8001;
  const Bytes b = encode_sip(s);
  // 20 mandatory + 3 readings * 3 + 5 + 2 + 1 + 2 + 2 optional.
  EXPECT_EQ(b.size(), 20u + 9u + 12u);
  auto d = decode_sip(b);
  ASSERT_TRUE(d);
  expect_same(*d, s);
}

TEST(ArcosSip, OnlyRotVelWritesZerosBeforeIt) {
  StandardSip s = example();
  s.rot_vel = -123;  // 0xFF85
  const Bytes b = encode_sip(s);
  ASSERT_EQ(b.size(), kExampleBytes.size() + 10);
  // grip anport analog digin digout, battery_x10 (2), charge: all zero; then 85 FF.
  const Bytes tail(b.end() - 10, b.end());
  EXPECT_EQ(tail, (Bytes{0, 0, 0, 0, 0, 0, 0, 0, 0x85, 0xFF}));
  auto d = decode_sip(b);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->rot_vel, -123);
  EXPECT_EQ(d->charge_state, 0);
  EXPECT_FALSE(d->fault_flags);
}

TEST(ArcosSip, OptionalFieldsAreReadOnlyWhileBytesRemain) {
  Bytes b = kExampleBytes;
  b.push_back(0x07);  // grip state only
  auto one = decode_sip(b);
  ASSERT_TRUE(one);
  EXPECT_EQ(one->grip_state, 7);
  EXPECT_FALSE(one->anport);
  // Five I/O bytes and half of battery_x10: the half field is ignored.
  b.insert(b.end(), {0x01, 0x02, 0x03, 0x04, 0x99});
  auto half = decode_sip(b);
  ASSERT_TRUE(half);
  EXPECT_EQ(half->digout, 4);
  EXPECT_FALSE(half->battery_x10);
  // The byte left over is not the next field (charge_state) either: fields are positional.
  EXPECT_FALSE(half->charge_state);
  EXPECT_FALSE(half->rot_vel);
}

TEST(ArcosSip, NoSonars) {
  StandardSip s = example();
  s.sonars.clear();
  auto d = decode_sip(encode_sip(s));
  ASSERT_TRUE(d);
  EXPECT_TRUE(d->sonars.empty());
}

TEST(ArcosSip, TruncatedSipsAreRejectedNamingTheField) {
  // Every cut inside the mandatory part or the announced sonar readings fails.
  for (std::size_t n = 0; n < kExampleBytes.size(); ++n) {
    std::string error;
    EXPECT_FALSE(decode_sip(std::span(kExampleBytes.data(), n), &error)) << n;
    EXPECT_FALSE(error.empty());
  }
  std::string error;
  decode_sip(std::span(kExampleBytes.data(), 2), &error);  // type and one byte of x
  EXPECT_NE(error.find("'x'"), std::string::npos) << error;
  decode_sip(std::span(kExampleBytes.data(), 10), &error);  // 1 + 4 * 2 + 1
  EXPECT_NE(error.find("'right_vel'"), std::string::npos) << error;
  decode_sip(std::span(kExampleBytes.data(), 21), &error);
  EXPECT_NE(error.find("sonar reading 1 of 1"), std::string::npos) << error;
}

TEST(ArcosSip, WrongTypeIsRejected) {
  Bytes b = kExampleBytes;
  b[0] = 0x90;
  std::string error;
  EXPECT_FALSE(decode_sip(b, &error));
  EXPECT_NE(error.find("144"), std::string::npos) << error;
}

TEST(ArcosSync2, ReplyBytes) {
  // 02, "ab" NUL, "P" NUL, "p3at" NUL.
  EXPECT_EQ(sync2_reply_payload("ab", "P", "p3at"),
            (Bytes{0x02, 'a', 'b', 0, 'P', 0, 'p', '3', 'a', 't', 0}));
}

TEST(ArcosSync2, ParseRoundTripAndTolerance) {
  auto id = parse_sync2_reply(sync2_reply_payload("pioneer-sim", "Pioneer", "p3at"));
  ASSERT_TRUE(id);
  EXPECT_EQ(id->name, "pioneer-sim");
  EXPECT_EQ(id->type, "Pioneer");
  EXPECT_EQ(id->subtype, "p3at");
  // Without the last NUL.
  auto loose = parse_sync2_reply(Bytes{0x02, 'r', 0, 'P', 0, 'x'});
  ASSERT_TRUE(loose);
  EXPECT_EQ(loose->subtype, "x");
  EXPECT_FALSE(parse_sync2_reply(Bytes{0x02}));
  EXPECT_FALSE(parse_sync2_reply(Bytes{0x01, 'r', 0}));
  EXPECT_FALSE(parse_sync2_reply(Bytes{}));
}

}  // namespace
}  // namespace pmesh::arcos
