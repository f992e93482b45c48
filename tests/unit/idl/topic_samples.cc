#include "tests/unit/idl/topic_samples.h"

#include <gtest/gtest.h>

#include "idl/runtime/idl_fields.h"

namespace pmesh::testing {
namespace {

// Distinct values: field k of a sample gets base + k * step, shifted by the salt.
struct Values {
  explicit Values(uint32_t salt) : salt_(salt) {}
  float f() { return 0.125f + static_cast<float>(++k_) * 1.5f + static_cast<float>(salt_) * 0.25f; }
  double d() { return -1234.0625 + static_cast<double>(++k_) * 3.75 + salt_ * 0.5; }
  uint32_t u32() { return 100000u + ++k_ * 17u + salt_; }
  uint64_t u64() { return 0x100000000ull * 7 + ++k_ * 31 + salt_; }
  int64_t i64() { return 1'700'000'000'000'000'000ll + ++k_ * 1001 + salt_; }
  std::string s(const char* base) { return std::string(base) + "-" + std::to_string(++k_ + salt_); }

 private:
  uint32_t salt_;
  uint32_t k_ = 0;
};

#define EQ(field) EXPECT_EQ(a.field, b.field) << where << "." #field
#define EQ_TEXT(field) EXPECT_EQ(text_of(a.field), text_of(b.field)) << where << "." #field
#define EQ_LENGTH(seq)                                                     \
  ASSERT_EQ(a.seq._length, b.seq._length) << where << "." #seq "._length"; \
  for (uint32_t i = 0; i < a.seq._length; ++i)

}  // namespace

template <>
OwnedSample<pmesh_SonarScan> make_sample(const std::string& robot, uint32_t salt) {
  Values v(salt);
  OwnedSample<pmesh_SonarScan> s;
  set_text(s->robot, robot);
  s->seq = v.u64();
  s->stamp_ns = v.i64();
  s->min_range_m = v.f();
  s->max_range_m = v.f();
  s->beam_width_rad = v.f();
  allocate_elements(s->readings, 8);
  for (uint32_t i = 0; i < 8; ++i) {
    auto& r = s->readings._buffer[i];
    r.index = static_cast<uint8_t>(i + 1 + salt);
    r.range_m = v.f();
    r.echo = i % 2 == 0;
    r.age_s = v.f();
    r.x_m = v.f();
    r.y_m = -v.f();
    r.heading_rad = v.f();
  }
  return s;
}

template <>
OwnedSample<pmesh_RobotState> make_sample(const std::string& robot, uint32_t salt) {
  Values v(salt);
  OwnedSample<pmesh_RobotState> s;
  set_text(s->robot, robot);
  s->seq = v.u64();
  s->stamp_ns = v.i64();
  s->link = salt % 2 ? pmesh_LINK_RECONNECTING : pmesh_LINK_CONNECTED;
  s->x_m = v.d();
  s->y_m = v.d();
  s->theta_rad = v.d();
  s->v_left_mps = v.f();
  s->v_right_mps = v.f();
  s->v_mps = v.f();
  s->omega_radps = -v.f();
  s->battery_v = v.f();
  s->stalled_left = true;
  s->stalled_right = salt % 2 == 0;
  s->motors_enabled = true;
  s->sonar_enabled = salt % 2 == 1;
  s->command_timeout = true;
  s->commanded_left_mps = v.f();
  s->commanded_right_mps = v.f();
  s->commands_clamped = v.u32();
  s->commands_rejected = v.u32();
  s->bad_packets = v.u32();
  s->sips_received = v.u32();
  s->reconnects = v.u32();
  return s;
}

template <>
OwnedSample<pmesh_WheelCommand> make_sample(const std::string& robot, uint32_t salt) {
  Values v(salt);
  OwnedSample<pmesh_WheelCommand> s;
  set_text(s->robot, robot);
  s->seq = v.u64();
  s->stamp_ns = v.i64();
  s->left_mps = v.f();
  s->right_mps = -v.f();
  set_text(s->source, v.s("fuzzy-controller"));
  return s;
}

OwnedSample<pmesh_StereoFrame> make_stereo_frame(const std::string& robot, uint32_t width,
                                                 uint32_t height, uint32_t salt) {
  Values v(salt);
  OwnedSample<pmesh_StereoFrame> s;
  set_text(s->robot, robot);
  set_text(s->camera, v.s("front-rig"));
  s->seq = v.u64();
  s->stamp_ns = v.i64();
  s->width = width;
  s->height = height;
  s->encoding = pmesh_MONO8;
  s->step = width;
  const uint32_t bytes = width * height;
  allocate_elements(s->left, bytes);
  allocate_elements(s->right, bytes);
  for (uint32_t i = 0; i < bytes; ++i) {
    s->left._buffer[i] = static_cast<uint8_t>((i * 7 + i / width + salt) & 0xff);
    s->right._buffer[i] = static_cast<uint8_t>((i * 13 + 5 + salt) & 0xff);
  }
  return s;
}

template <>
OwnedSample<pmesh_StereoFrame> make_sample(const std::string& robot, uint32_t salt) {
  auto s = make_stereo_frame(robot, 64, 48, salt);
  s->encoding = pmesh_BGR8;  // off the first enum value; the bytes need not be an image here
  s->step = 64 + 3;
  return s;
}

template <>
OwnedSample<pmesh_StereoObstacle> make_sample(const std::string& robot, uint32_t salt) {
  Values v(salt);
  OwnedSample<pmesh_StereoObstacle> s;
  set_text(s->robot, robot);
  s->seq = v.u64();
  s->stamp_ns = v.i64();
  s->frame_seq = v.u64();
  s->obstacle = true;
  s->front_distance_m = v.f();
  s->disparity_px = v.f();
  s->contour_points = v.u32();
  s->matched_points = v.u32();
  s->processing_time_s = v.f();
  allocate_elements(s->points, 20);
  for (uint32_t i = 0; i < 20; ++i)
    s->points._buffer[i] = {v.f(), -v.f(), v.f()};
  s->too_near = (salt & 1) != 0;
  return s;
}

template <>
OwnedSample<pmesh_ControllerTrace> make_sample(const std::string& robot, uint32_t salt) {
  Values v(salt);
  OwnedSample<pmesh_ControllerTrace> s;
  set_text(s->robot, robot);
  s->seq = v.u64();
  s->stamp_ns = v.i64();
  s->sonar_seq = v.u64();
  s->stereo_seq = v.u64();
  s->left_front_m = v.f();
  s->right_front_m = v.f();
  s->front_m = v.f();
  s->left_front_source = pmesh_SOURCE_SONAR;
  s->right_front_source = salt % 2 ? pmesh_SOURCE_SONAR : pmesh_SOURCE_STEREO;
  s->front_source = pmesh_SOURCE_STEREO;
  s->fuzzy_left_mps = v.f();
  s->fuzzy_right_mps = v.f();
  s->left_mps = v.f();
  s->right_mps = -v.f();
  s->mode = salt % 2 ? pmesh_MODE_EMERGENCY : pmesh_MODE_DEGRADED;
  set_text(s->reason, v.s("front sonar only: stereo stale for 0.6 s"));
  s->inference_time_s = v.f();
  allocate_elements(s->rules, 5);
  for (uint32_t i = 0; i < 5; ++i) {
    set_text(s->rules._buffer[i].rule,
             v.s("if front is near and left_front is far then left is slow"));
    s->rules._buffer[i].degree = v.f() / 100.0f;
  }
  return s;
}

template <>
OwnedSample<pmesh_SimTruth> make_sample(const std::string& robot, uint32_t salt) {
  Values v(salt);
  OwnedSample<pmesh_SimTruth> s;
  set_text(s->robot, robot);
  s->seq = v.u64();
  s->stamp_ns = v.i64();
  s->sim_time_s = v.d();
  s->x_m = v.d();
  s->y_m = v.d();
  s->theta_rad = v.d();
  s->vx_mps = v.f();
  s->vy_mps = -v.f();
  s->v_mps = v.f();
  s->omega_radps = v.f();
  s->clearance_m = v.f();
  s->distance_travelled_m = v.f();
  s->collision_count = v.u32();
  s->in_contact = true;
  allocate_elements(s->contacts, 3);
  for (uint32_t i = 0; i < 3; ++i) {
    s->contacts._buffer[i].x_m = v.f();
    s->contacts._buffer[i].y_m = v.f();
    set_text(s->contacts._buffer[i].obstacle, v.s("box"));
  }
  s->front_obstacle = true;
  s->front_distance_m = v.f();
  return s;
}

template <>
OwnedSample<pmesh_ServiceStatus> make_sample(const std::string& robot, uint32_t salt) {
  Values v(salt);
  OwnedSample<pmesh_ServiceStatus> s;
  set_text(s->robot, robot);
  set_text(s->service, v.s("stereo-depth"));
  s->seq = v.u64();
  s->stamp_ns = v.i64();
  s->pid = -static_cast<int32_t>(v.u32());
  set_text(s->host, v.s("host.example"));
  s->state = salt % 2 ? pmesh_SERVICE_STOPPING : pmesh_SERVICE_DEGRADED;
  s->uptime_s = v.d();
  set_text(s->version, v.s("0.1.0"));
  set_text(s->message, v.s("stereo stale: no frame for 0.5 s"));
  return s;
}

void expect_equal(const pmesh_SonarScan& a, const pmesh_SonarScan& b, const std::string& where) {
  EQ_TEXT(robot);
  EQ(seq);
  EQ(stamp_ns);
  EQ(min_range_m);
  EQ(max_range_m);
  EQ(beam_width_rad);
  EQ_LENGTH(readings) {
    const auto& x = a.readings._buffer[i];
    const auto& y = b.readings._buffer[i];
    const std::string at = where + ".readings[" + std::to_string(i) + "]";
    EXPECT_EQ(x.index, y.index) << at;
    EXPECT_EQ(x.range_m, y.range_m) << at;
    EXPECT_EQ(x.echo, y.echo) << at;
    EXPECT_EQ(x.age_s, y.age_s) << at;
    EXPECT_EQ(x.x_m, y.x_m) << at;
    EXPECT_EQ(x.y_m, y.y_m) << at;
    EXPECT_EQ(x.heading_rad, y.heading_rad) << at;
  }
}

void expect_equal(const pmesh_RobotState& a, const pmesh_RobotState& b, const std::string& where) {
  EQ_TEXT(robot);
  EQ(seq);
  EQ(stamp_ns);
  EQ(link);
  EQ(x_m);
  EQ(y_m);
  EQ(theta_rad);
  EQ(v_left_mps);
  EQ(v_right_mps);
  EQ(v_mps);
  EQ(omega_radps);
  EQ(battery_v);
  EQ(stalled_left);
  EQ(stalled_right);
  EQ(motors_enabled);
  EQ(sonar_enabled);
  EQ(command_timeout);
  EQ(commanded_left_mps);
  EQ(commanded_right_mps);
  EQ(commands_clamped);
  EQ(commands_rejected);
  EQ(bad_packets);
  EQ(sips_received);
  EQ(reconnects);
}

void expect_equal(const pmesh_WheelCommand& a, const pmesh_WheelCommand& b,
                  const std::string& where) {
  EQ_TEXT(robot);
  EQ(seq);
  EQ(stamp_ns);
  EQ(left_mps);
  EQ(right_mps);
  EQ_TEXT(source);
}

void expect_equal(const pmesh_StereoFrame& a, const pmesh_StereoFrame& b,
                  const std::string& where) {
  EQ_TEXT(robot);
  EQ_TEXT(camera);
  EQ(seq);
  EQ(stamp_ns);
  EQ(width);
  EQ(height);
  EQ(encoding);
  EQ(step);
  ASSERT_EQ(a.left._length, b.left._length) << where << ".left._length";
  ASSERT_EQ(a.right._length, b.right._length) << where << ".right._length";
  // One EXPECT per image, not per byte: a 640x480 mismatch should not print 300000 lines.
  EXPECT_TRUE(a.left._length == 0 ||
              std::memcmp(a.left._buffer, b.left._buffer, a.left._length) == 0)
      << where << ".left bytes differ";
  EXPECT_TRUE(a.right._length == 0 ||
              std::memcmp(a.right._buffer, b.right._buffer, a.right._length) == 0)
      << where << ".right bytes differ";
}

void expect_equal(const pmesh_StereoObstacle& a, const pmesh_StereoObstacle& b,
                  const std::string& where) {
  EQ_TEXT(robot);
  EQ(seq);
  EQ(stamp_ns);
  EQ(frame_seq);
  EQ(obstacle);
  EQ(front_distance_m);
  EQ(disparity_px);
  EQ(contour_points);
  EQ(matched_points);
  EQ(processing_time_s);
  EQ_LENGTH(points) {
    const std::string at = where + ".points[" + std::to_string(i) + "]";
    EXPECT_EQ(a.points._buffer[i].x, b.points._buffer[i].x) << at;
    EXPECT_EQ(a.points._buffer[i].y, b.points._buffer[i].y) << at;
    EXPECT_EQ(a.points._buffer[i].z, b.points._buffer[i].z) << at;
  }
  EQ(too_near);
}

void expect_equal(const pmesh_ControllerTrace& a, const pmesh_ControllerTrace& b,
                  const std::string& where) {
  EQ_TEXT(robot);
  EQ(seq);
  EQ(stamp_ns);
  EQ(sonar_seq);
  EQ(stereo_seq);
  EQ(left_front_m);
  EQ(right_front_m);
  EQ(front_m);
  EQ(left_front_source);
  EQ(right_front_source);
  EQ(front_source);
  EQ(fuzzy_left_mps);
  EQ(fuzzy_right_mps);
  EQ(left_mps);
  EQ(right_mps);
  EQ(mode);
  EQ_TEXT(reason);
  EQ(inference_time_s);
  EQ_LENGTH(rules) {
    const std::string at = where + ".rules[" + std::to_string(i) + "]";
    EXPECT_EQ(text_of(a.rules._buffer[i].rule), text_of(b.rules._buffer[i].rule)) << at;
    EXPECT_EQ(a.rules._buffer[i].degree, b.rules._buffer[i].degree) << at;
  }
}

void expect_equal(const pmesh_SimTruth& a, const pmesh_SimTruth& b, const std::string& where) {
  EQ_TEXT(robot);
  EQ(seq);
  EQ(stamp_ns);
  EQ(sim_time_s);
  EQ(x_m);
  EQ(y_m);
  EQ(theta_rad);
  EQ(vx_mps);
  EQ(vy_mps);
  EQ(v_mps);
  EQ(omega_radps);
  EQ(clearance_m);
  EQ(distance_travelled_m);
  EQ(collision_count);
  EQ(in_contact);
  EQ_LENGTH(contacts) {
    const std::string at = where + ".contacts[" + std::to_string(i) + "]";
    EXPECT_EQ(a.contacts._buffer[i].x_m, b.contacts._buffer[i].x_m) << at;
    EXPECT_EQ(a.contacts._buffer[i].y_m, b.contacts._buffer[i].y_m) << at;
    EXPECT_EQ(text_of(a.contacts._buffer[i].obstacle), text_of(b.contacts._buffer[i].obstacle))
        << at;
  }
  EQ(front_obstacle);
  EQ(front_distance_m);
}

void expect_equal(const pmesh_ServiceStatus& a, const pmesh_ServiceStatus& b,
                  const std::string& where) {
  EQ_TEXT(robot);
  EQ_TEXT(service);
  EQ(seq);
  EQ(stamp_ns);
  EQ(pid);
  EQ_TEXT(host);
  EQ(state);
  EQ(uptime_s);
  EQ_TEXT(version);
  EQ_TEXT(message);
}

}  // namespace pmesh::testing
