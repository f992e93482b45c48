// TopicTraits<T>: what the mesh knows about each topic type: its Cyclone type descriptor, its
// topic name, its kind of QoS and how often it is published. Types and traits live together so
// that a topic cannot be created with the wrong name or profile.
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <string_view>

#include "ControllerTrace.h"
#include "RobotState.h"
#include "ServiceStatus.h"
#include "SimTruth.h"
#include "SonarScan.h"
#include "StereoFrame.h"
#include "StereoObstacle.h"
#include "WheelCommand.h"
#include "idl/runtime/qos_profile.h"

namespace pmesh {

template <typename T>
struct TopicTraits;  // specialised below for every topic type

#define PMESH_DEFINE_TOPIC(Type, Kind, PeriodMs)                                       \
  template <>                                                                          \
  struct TopicTraits<pmesh_##Type> {                                                   \
    static constexpr std::string_view name = #Type;                                    \
    static constexpr QosKind qos_kind = QosKind::Kind;                                 \
    static constexpr std::chrono::milliseconds nominal_period{PeriodMs};               \
    static const dds_topic_descriptor_t* descriptor() { return &pmesh_##Type##_desc; } \
  }

// Topic             kind          nominal period (ms)
PMESH_DEFINE_TOPIC(SonarScan, SensorData, 100);       // one per SIP
PMESH_DEFINE_TOPIC(StereoObstacle, SensorData, 200);  // one per processed frame, 5+ Hz
PMESH_DEFINE_TOPIC(StereoFrame, CameraFrames, 200);
PMESH_DEFINE_TOPIC(WheelCommand, Command, 100);  // one per controller step
PMESH_DEFINE_TOPIC(RobotState, State, 100);
PMESH_DEFINE_TOPIC(ControllerTrace, State, 100);
PMESH_DEFINE_TOPIC(SimTruth, State, 100);
PMESH_DEFINE_TOPIC(ServiceStatus, State, 1000);  // the heartbeat

#undef PMESH_DEFINE_TOPIC

// Every mesh topic type has these members; the runtime relies on them.
template <typename T>
concept MeshSample = requires(T t) {
  TopicTraits<T>::name;
  t.robot;
  t.seq;
  t.stamp_ns;
};

}  // namespace pmesh
