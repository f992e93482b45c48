// The field list of every topic type, written once. Each visit_fields() names the fields of one
// IDL struct in IDL order; the JSON encoder and decoder (and the tests' layout check) are
// visitors over these lists, so a field added to an .idl file is one line here.
//
// A visitor V provides:
//   v.field(name, member)            a number, boolean, enum, bounded string or nested struct
//   v.sequence(name, member, bound)  a sequence; bound 0 means unbounded; octet sequences are bytes
// visit_fields takes the sample by non-const reference; visitors that only read (the encoder)
// never modify it.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include "ControllerTrace.h"
#include "RobotState.h"
#include "ServiceStatus.h"
#include "SimTruth.h"
#include "SonarScan.h"
#include "StereoFrame.h"
#include "StereoObstacle.h"
#include "WheelCommand.h"
#include "common.h"

namespace pmesh::json {

// ---- enums: every value with its IDL name ---------------------------------------------------

template <typename E>
struct EnumName {
  E value;
  std::string_view name;
};

#define PMESH_ENUM_VALUE(name) \
  { pmesh_##name, #name }

inline constexpr EnumName<pmesh_InputSource> kInputSourceNames[] = {
    PMESH_ENUM_VALUE(SOURCE_NONE), PMESH_ENUM_VALUE(SOURCE_SONAR), PMESH_ENUM_VALUE(SOURCE_STEREO)};
inline constexpr EnumName<pmesh_ControllerMode> kControllerModeNames[] = {
    PMESH_ENUM_VALUE(MODE_NORMAL), PMESH_ENUM_VALUE(MODE_DEGRADED), PMESH_ENUM_VALUE(MODE_STOPPED),
    PMESH_ENUM_VALUE(MODE_EMERGENCY)};
inline constexpr EnumName<pmesh_LinkStatus> kLinkStatusNames[] = {
    PMESH_ENUM_VALUE(LINK_DISCONNECTED), PMESH_ENUM_VALUE(LINK_CONNECTING),
    PMESH_ENUM_VALUE(LINK_CONNECTED), PMESH_ENUM_VALUE(LINK_RECONNECTING)};
inline constexpr EnumName<pmesh_ServiceState> kServiceStateNames[] = {
    PMESH_ENUM_VALUE(SERVICE_STARTING), PMESH_ENUM_VALUE(SERVICE_RUNNING),
    PMESH_ENUM_VALUE(SERVICE_DEGRADED), PMESH_ENUM_VALUE(SERVICE_STOPPING),
    PMESH_ENUM_VALUE(SERVICE_STOPPED)};
inline constexpr EnumName<pmesh_PixelEncoding> kPixelEncodingNames[] = {
    PMESH_ENUM_VALUE(MONO8), PMESH_ENUM_VALUE(BGR8), PMESH_ENUM_VALUE(JPEG), PMESH_ENUM_VALUE(PNG)};

#undef PMESH_ENUM_VALUE

constexpr std::span<const EnumName<pmesh_InputSource>> enum_names(pmesh_InputSource) {
  return kInputSourceNames;
}
constexpr std::span<const EnumName<pmesh_ControllerMode>> enum_names(pmesh_ControllerMode) {
  return kControllerModeNames;
}
constexpr std::span<const EnumName<pmesh_LinkStatus>> enum_names(pmesh_LinkStatus) {
  return kLinkStatusNames;
}
constexpr std::span<const EnumName<pmesh_ServiceState>> enum_names(pmesh_ServiceState) {
  return kServiceStateNames;
}
constexpr std::span<const EnumName<pmesh_PixelEncoding>> enum_names(pmesh_PixelEncoding) {
  return kPixelEncodingNames;
}

// ---- nested structs -------------------------------------------------------------------------

template <class V>
void visit_fields(V& v, pmesh_Point3& s) {
  v.field("x", s.x);
  v.field("y", s.y);
  v.field("z", s.z);
}

template <class V>
void visit_fields(V& v, pmesh_SonarReading& s) {
  v.field("index", s.index);
  v.field("range_m", s.range_m);
  v.field("echo", s.echo);
  v.field("age_s", s.age_s);
  v.field("x_m", s.x_m);
  v.field("y_m", s.y_m);
  v.field("heading_rad", s.heading_rad);
}

template <class V>
void visit_fields(V& v, pmesh_RuleActivation& s) {
  v.field("rule", s.rule);
  v.field("degree", s.degree);
}

template <class V>
void visit_fields(V& v, pmesh_Contact& s) {
  v.field("x_m", s.x_m);
  v.field("y_m", s.y_m);
  v.field("obstacle", s.obstacle);
}

// ---- topic types ----------------------------------------------------------------------------

template <class V>
void visit_fields(V& v, pmesh_SonarScan& s) {
  v.field("robot", s.robot);
  v.field("seq", s.seq);
  v.field("stamp_ns", s.stamp_ns);
  v.field("min_range_m", s.min_range_m);
  v.field("max_range_m", s.max_range_m);
  v.field("beam_width_rad", s.beam_width_rad);
  v.sequence("readings", s.readings, 32);
}

template <class V>
void visit_fields(V& v, pmesh_RobotState& s) {
  v.field("robot", s.robot);
  v.field("seq", s.seq);
  v.field("stamp_ns", s.stamp_ns);
  v.field("link", s.link);
  v.field("x_m", s.x_m);
  v.field("y_m", s.y_m);
  v.field("theta_rad", s.theta_rad);
  v.field("v_left_mps", s.v_left_mps);
  v.field("v_right_mps", s.v_right_mps);
  v.field("v_mps", s.v_mps);
  v.field("omega_radps", s.omega_radps);
  v.field("battery_v", s.battery_v);
  v.field("stalled_left", s.stalled_left);
  v.field("stalled_right", s.stalled_right);
  v.field("motors_enabled", s.motors_enabled);
  v.field("sonar_enabled", s.sonar_enabled);
  v.field("command_timeout", s.command_timeout);
  v.field("commanded_left_mps", s.commanded_left_mps);
  v.field("commanded_right_mps", s.commanded_right_mps);
  v.field("commands_clamped", s.commands_clamped);
  v.field("commands_rejected", s.commands_rejected);
  v.field("bad_packets", s.bad_packets);
  v.field("sips_received", s.sips_received);
  v.field("reconnects", s.reconnects);
}

template <class V>
void visit_fields(V& v, pmesh_WheelCommand& s) {
  v.field("robot", s.robot);
  v.field("seq", s.seq);
  v.field("stamp_ns", s.stamp_ns);
  v.field("left_mps", s.left_mps);
  v.field("right_mps", s.right_mps);
  v.field("source", s.source);
}

template <class V>
void visit_fields(V& v, pmesh_StereoFrame& s) {
  v.field("robot", s.robot);
  v.field("camera", s.camera);
  v.field("seq", s.seq);
  v.field("stamp_ns", s.stamp_ns);
  v.field("width", s.width);
  v.field("height", s.height);
  v.field("encoding", s.encoding);
  v.field("step", s.step);
  v.sequence("left", s.left, 0);
  v.sequence("right", s.right, 0);
}

template <class V>
void visit_fields(V& v, pmesh_StereoObstacle& s) {
  v.field("robot", s.robot);
  v.field("seq", s.seq);
  v.field("stamp_ns", s.stamp_ns);
  v.field("frame_seq", s.frame_seq);
  v.field("obstacle", s.obstacle);
  v.field("front_distance_m", s.front_distance_m);
  v.field("disparity_px", s.disparity_px);
  v.field("contour_points", s.contour_points);
  v.field("matched_points", s.matched_points);
  v.field("processing_time_s", s.processing_time_s);
  v.sequence("points", s.points, 512);
  v.field("too_near", s.too_near);
}

template <class V>
void visit_fields(V& v, pmesh_ControllerTrace& s) {
  v.field("robot", s.robot);
  v.field("seq", s.seq);
  v.field("stamp_ns", s.stamp_ns);
  v.field("sonar_seq", s.sonar_seq);
  v.field("stereo_seq", s.stereo_seq);
  v.field("left_front_m", s.left_front_m);
  v.field("right_front_m", s.right_front_m);
  v.field("front_m", s.front_m);
  v.field("left_front_source", s.left_front_source);
  v.field("right_front_source", s.right_front_source);
  v.field("front_source", s.front_source);
  v.field("fuzzy_left_mps", s.fuzzy_left_mps);
  v.field("fuzzy_right_mps", s.fuzzy_right_mps);
  v.field("left_mps", s.left_mps);
  v.field("right_mps", s.right_mps);
  v.field("mode", s.mode);
  v.field("reason", s.reason);
  v.field("inference_time_s", s.inference_time_s);
  v.sequence("rules", s.rules, 128);
  v.field("sonar_received_ns", s.sonar_received_ns);
}

template <class V>
void visit_fields(V& v, pmesh_SimTruth& s) {
  v.field("robot", s.robot);
  v.field("seq", s.seq);
  v.field("stamp_ns", s.stamp_ns);
  v.field("sim_time_s", s.sim_time_s);
  v.field("x_m", s.x_m);
  v.field("y_m", s.y_m);
  v.field("theta_rad", s.theta_rad);
  v.field("vx_mps", s.vx_mps);
  v.field("vy_mps", s.vy_mps);
  v.field("v_mps", s.v_mps);
  v.field("omega_radps", s.omega_radps);
  v.field("clearance_m", s.clearance_m);
  v.field("distance_travelled_m", s.distance_travelled_m);
  v.field("collision_count", s.collision_count);
  v.field("in_contact", s.in_contact);
  v.sequence("contacts", s.contacts, 16);
}

template <class V>
void visit_fields(V& v, pmesh_ServiceStatus& s) {
  v.field("robot", s.robot);
  v.field("service", s.service);
  v.field("seq", s.seq);
  v.field("stamp_ns", s.stamp_ns);
  v.field("pid", s.pid);
  v.field("host", s.host);
  v.field("state", s.state);
  v.field("uptime_s", s.uptime_s);
  v.field("version", s.version);
  v.field("message", s.message);
}

}  // namespace pmesh::json
