// Test fixtures for the topic types: one sample of each type with a distinctive value in every
// field (no two fields alike, no field zero, every enum off its first value, sequences filled),
// and a field-by-field comparison written out by hand from the IDL, independent of the JSON
// layer's field lists, so that a field the JSON layer forgot shows up as a difference.
#pragma once

#include <cstdint>
#include <string>

#include "idl/runtime/owned_sample.h"
#include "idl/runtime/topic_traits.h"

namespace pmesh::testing {

// A distinctive sample of T for `robot`; `salt` varies every value (two samples with different
// salts differ in every field).
template <typename T>
OwnedSample<T> make_sample(const std::string& robot, uint32_t salt = 0);

// A stereo pair of MONO8 images of the given size with a pattern in every byte.
OwnedSample<pmesh_StereoFrame> make_stereo_frame(const std::string& robot, uint32_t width,
                                                 uint32_t height, uint32_t salt = 0);

// GoogleTest EXPECTs, one per field (sequences element by element); `where` labels failures.
void expect_equal(const pmesh_SonarScan& a, const pmesh_SonarScan& b,
                  const std::string& where = "");
void expect_equal(const pmesh_RobotState& a, const pmesh_RobotState& b,
                  const std::string& where = "");
void expect_equal(const pmesh_WheelCommand& a, const pmesh_WheelCommand& b,
                  const std::string& where = "");
void expect_equal(const pmesh_StereoFrame& a, const pmesh_StereoFrame& b,
                  const std::string& where = "");
void expect_equal(const pmesh_StereoObstacle& a, const pmesh_StereoObstacle& b,
                  const std::string& where = "");
void expect_equal(const pmesh_ControllerTrace& a, const pmesh_ControllerTrace& b,
                  const std::string& where = "");
void expect_equal(const pmesh_SimTruth& a, const pmesh_SimTruth& b, const std::string& where = "");
void expect_equal(const pmesh_ServiceStatus& a, const pmesh_ServiceStatus& b,
                  const std::string& where = "");

}  // namespace pmesh::testing
