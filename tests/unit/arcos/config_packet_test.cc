// The configuration packet, read back by the tests' own decoder (config_decoder.h), written from
// the packet's description, not from the encoder.
#include "services/arcos/config_packet.h"

#include <gtest/gtest.h>

#include "config_decoder.h"
#include "services/arcos/packet.h"

namespace pmesh::arcos {
namespace {

ConfigPacket distinct_values() {
  // Every numeric field a different value, so a field read from the wrong place shows.
  ConfigPacket c;
  c.type = "Pioneer";
  c.subtype = "p3at";
  c.serial = "SIM";
  c.rot_vel_top = 301;
  c.trans_vel_top = 1202;
  c.rot_accel_top = 303;
  c.trans_accel_top = 1004;
  c.pwm_max = 1005;
  c.name = "pioneer-sim";
  c.sip_cycle_ms = 100;
  c.host_baud = 4;
  c.aux1_baud = 2;
  c.has_gripper = 0;
  c.front_sonar = 1;
  c.rear_sonar = 1;
  c.low_battery_dv = 110;
  c.rev_count = 16570;
  c.watchdog_ms = 2000;
  c.normal_motor_packets = 0;
  c.stall_value = 255;
  c.stall_count = 41;
  c.joy_vel = 300;
  c.joy_rot_vel = 50;
  c.rot_vel_max = 100;
  c.trans_vel_max = 700;
  c.rot_accel = 101;
  c.rot_decel = 102;
  c.rot_kp = 40;
  c.rot_kv = 20;
  c.rot_ki = 1;
  c.trans_accel = 300;
  c.trans_decel = 301;
  c.trans_kp = 42;
  c.trans_kv = 21;
  c.trans_ki = 2;
  c.front_bumpers = 5;
  c.rear_bumpers = 6;
  c.has_charger = 0;
  c.sonar_cycle_ms = 40;
  c.reset_baud = 2;
  c.gyro_type = 0;
  c.drift_factor = -7;
  c.aux2_baud = 1;
  c.aux3_baud = 3;
  c.ticks_per_mm = 128;
  c.shutdown_voltage_dv = 105;
  c.firmware_version = "pioneer-sim";
  c.gyro_cw = 11;
  c.gyro_ccw = 12;
  c.kinematics_delay = 9;
  return c;
}

TEST(ConfigPacket, DecodesFieldForFieldInTheDocumentedOrder) {
  const ConfigPacket c = distinct_values();
  const std::vector<uint8_t> payload = encode_config_packet(c);
  testing::ConfigDecoder d;
  ASSERT_TRUE(d.decode(payload)) << d.error;
  EXPECT_EQ(d.text("type"), "Pioneer");
  EXPECT_EQ(d.text("subtype"), "p3at");
  EXPECT_EQ(d.text("serial"), "SIM");
  EXPECT_EQ(d.num("constant_4"), 4);
  EXPECT_EQ(d.num("rot_vel_top"), 301);
  EXPECT_EQ(d.num("trans_vel_top"), 1202);
  EXPECT_EQ(d.num("rot_accel_top"), 303);
  EXPECT_EQ(d.num("trans_accel_top"), 1004);
  EXPECT_EQ(d.num("pwm_max"), 1005);
  EXPECT_EQ(d.text("name"), "pioneer-sim");
  EXPECT_EQ(d.num("sip_cycle"), 100);
  EXPECT_EQ(d.num("host_baud"), 4);
  EXPECT_EQ(d.num("aux1_baud"), 2);
  EXPECT_EQ(d.num("has_gripper"), 0);
  EXPECT_EQ(d.num("front_sonar"), 1);
  EXPECT_EQ(d.num("rear_sonar"), 1);
  EXPECT_EQ(d.num("low_battery"), 110);
  EXPECT_EQ(d.num("rev_count"), 16570);
  EXPECT_EQ(d.num("watchdog"), 2000);
  EXPECT_EQ(d.num("normal_motor_packets"), 0);
  EXPECT_EQ(d.num("stall_value"), 255);
  EXPECT_EQ(d.num("stall_count"), 41);
  EXPECT_EQ(d.num("joy_vel"), 300);
  EXPECT_EQ(d.num("joy_rot_vel"), 50);
  EXPECT_EQ(d.num("rot_vel_max"), 100);
  EXPECT_EQ(d.num("trans_vel_max"), 700);
  EXPECT_EQ(d.num("rot_accel"), 101);
  EXPECT_EQ(d.num("rot_decel"), 102);
  EXPECT_EQ(d.num("rot_kp"), 40);
  EXPECT_EQ(d.num("rot_kv"), 20);
  EXPECT_EQ(d.num("rot_ki"), 1);
  EXPECT_EQ(d.num("trans_accel"), 300);
  EXPECT_EQ(d.num("trans_decel"), 301);
  EXPECT_EQ(d.num("trans_kp"), 42);
  EXPECT_EQ(d.num("trans_kv"), 21);
  EXPECT_EQ(d.num("trans_ki"), 2);
  EXPECT_EQ(d.num("front_bumpers"), 5);
  EXPECT_EQ(d.num("rear_bumpers"), 6);
  EXPECT_EQ(d.num("has_charger"), 0);
  EXPECT_EQ(d.num("sonar_cycle"), 40);
  EXPECT_EQ(d.num("reset_baud"), 2);
  EXPECT_EQ(d.num("gyro_type"), 0);
  EXPECT_EQ(d.num("drift_factor"), -7);
  EXPECT_EQ(d.num("aux2_baud"), 1);
  EXPECT_EQ(d.num("aux3_baud"), 3);
  EXPECT_EQ(d.num("ticks_per_mm"), 128);
  EXPECT_EQ(d.num("shutdown_voltage"), 105);
  EXPECT_EQ(d.text("firmware_version"), "pioneer-sim");
  EXPECT_EQ(d.num("gyro_cw"), 11);
  EXPECT_EQ(d.num("gyro_ccw"), 12);
  EXPECT_EQ(d.num("kinematics_delay"), 9);
  EXPECT_EQ(d.order.size(), 51u);
  // The newer firmware's fields follow; the whole packet fits one frame.
  EXPECT_GT(payload.size(), d.consumed());
  EXPECT_LE(payload.size(), kMaxPayload);
}

TEST(ConfigPacket, LongStringsAreCutSoThePacketFits) {
  ConfigPacket c = distinct_values();
  c.name = std::string(300, 'n');
  c.firmware_version = std::string(300, 'f');
  c.bootloader_version = std::string(300, 'b');
  const std::vector<uint8_t> payload = encode_config_packet(c);
  EXPECT_LE(payload.size(), kMaxPayload);
  testing::ConfigDecoder d;
  ASSERT_TRUE(d.decode(payload)) << d.error;
  EXPECT_EQ(d.text("name"), std::string(40, 'n'));
  EXPECT_EQ(d.num("trans_vel_max"), 700);
}

}  // namespace
}  // namespace pmesh::arcos
