// Bad JSON is refused with a message that names the type, the field path and the problem.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "idl/json/topic_json.h"

namespace pmesh::json {
namespace {

using ::testing::HasSubstr;

template <typename T>
std::string error_of(const std::string& text) {
  try {
    sample_from_json<T>(parse_json_text(text));
  } catch (const JsonError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(JsonErrors, UnknownFieldInANestedElementIsNamedWithItsPath) {
  const auto message = error_of<pmesh_SonarScan>(R"({"readings": [{}, {}, {"rnage_m": 1.0}]})");
  EXPECT_THAT(message, HasSubstr("SonarScan: unknown field 'rnage_m' in readings[2]"));
  EXPECT_THAT(message, HasSubstr("range_m"));  // the fields it could have meant
}

TEST(JsonErrors, UnknownTopLevelField) {
  EXPECT_THAT(error_of<pmesh_WheelCommand>(R"({"left_mps": 0.2, "speed": 1})"),
              HasSubstr("WheelCommand: unknown field 'speed' (fields: robot seq stamp_ns left_mps "
                        "right_mps source)"));
}

TEST(JsonErrors, WrongJsonTypeNamesTheFieldPath) {
  EXPECT_THAT(error_of<pmesh_SonarScan>(R"({"readings": [{"range_m": "far"}]})"),
              HasSubstr("SonarScan: field 'readings[0].range_m': expected a number"));
  EXPECT_THAT(error_of<pmesh_RobotState>(R"({"stalled_left": 1})"),
              HasSubstr("RobotState: field 'stalled_left': expected true or false, got number 1"));
  EXPECT_THAT(error_of<pmesh_WheelCommand>(R"({"source": 7})"),
              HasSubstr("WheelCommand: field 'source': expected a string"));
  EXPECT_THAT(error_of<pmesh_SimTruth>(R"({"contacts": {"x_m": 1}})"),
              HasSubstr("SimTruth: field 'contacts': expected an array, got object"));
  EXPECT_THAT(error_of<pmesh_SimTruth>(R"({"contacts": [3]})"),
              HasSubstr("SimTruth: field 'contacts[0]': expected an object, got number"));
  EXPECT_THAT(error_of<pmesh_StereoFrame>(R"({"left": [1, 2, 3]})"),
              HasSubstr("StereoFrame: field 'left': expected a base64 string"));
  EXPECT_THAT(error_of<pmesh_WheelCommand>("[1, 2]"),
              HasSubstr("WheelCommand: expected a JSON object, got array"));
}

TEST(JsonErrors, IntegersOutOfRange) {
  EXPECT_THAT(error_of<pmesh_SonarScan>(R"({"readings": [{"index": 256}]})"),
              HasSubstr("SonarScan: field 'readings[0].index': 256 is out of range (0..255)"));
  EXPECT_THAT(error_of<pmesh_SonarScan>(R"({"seq": -1})"),
              HasSubstr("field 'seq': -1 is out of range"));
  EXPECT_THAT(error_of<pmesh_ServiceStatus>(R"({"pid": 2147483648})"),
              HasSubstr("field 'pid': 2147483648 is out of range (-2147483648..2147483647)"));
  EXPECT_THAT(error_of<pmesh_RobotState>(R"({"reconnects": 1.5})"),
              HasSubstr("field 'reconnects': expected an integer"));
  EXPECT_THAT(error_of<pmesh_WheelCommand>(R"({"left_mps": 1e300})"),
              HasSubstr("field 'left_mps': 1e+300 is out of range for a float"));
}

TEST(JsonErrors, BoundsOfStringsAndSequences) {
  EXPECT_THAT(
      error_of<pmesh_WheelCommand>(R"({"robot": "a-robot-name-that-is-far-too-long-to-fit"})"),
      HasSubstr(
          "WheelCommand: field 'robot': string of 40 characters is longer than its bound 31"));
  nlohmann::ordered_json scan{{"readings", nlohmann::ordered_json::array()}};
  for (int i = 0; i < 33; ++i)
    scan["readings"].push_back(nlohmann::ordered_json::object());
  EXPECT_THAT(error_of<pmesh_SonarScan>(scan.dump()),
              HasSubstr("SonarScan: field 'readings': 33 elements is more than its bound 32"));
  // Exactly at the bounds is fine.
  scan["readings"].erase(0);
  EXPECT_NO_THROW(sample_from_json<pmesh_SonarScan>(scan));
  EXPECT_NO_THROW(sample_from_json<pmesh_WheelCommand>(
      nlohmann::ordered_json{{"robot", std::string(31, 'r')}}));
}

TEST(JsonErrors, EnumsAndBase64) {
  EXPECT_THAT(
      error_of<pmesh_ControllerTrace>(R"({"mode": "MODE_TURBO"})"),
      HasSubstr("field 'mode': string \"MODE_TURBO\" is not one of MODE_NORMAL, MODE_DEGRADED, "
                "MODE_STOPPED, MODE_EMERGENCY"));
  EXPECT_THAT(error_of<pmesh_ControllerTrace>(R"({"mode": 9})"),
              HasSubstr("field 'mode': 9 is not the value"));
  EXPECT_THAT(error_of<pmesh_StereoFrame>(R"({"right": "abc"})"),
              HasSubstr("StereoFrame: field 'right': not valid base64"));
  EXPECT_THAT(error_of<pmesh_StereoFrame>(R"({"right": "ab!d"})"), HasSubstr("position 2"));
}

TEST(JsonErrors, MalformedTextSaysWhere) {
  const auto message = error_of<pmesh_WheelCommand>(R"({"left_mps": 0.2,, "right_mps": 0.2})");
  EXPECT_THAT(message, HasSubstr("malformed JSON at byte 18"));
  EXPECT_THAT(message, HasSubstr("line 1, column 18"));
}

TEST(JsonErrors, HalfDecodedSampleDoesNotLeak) {
  // The error comes after the first sequence was allocated; the sample still frees it (the leak
  // check idl_json_leak_check, this test binary under valgrind, would see it otherwise).
  EXPECT_THROW(
      sample_from_json<pmesh_StereoFrame>(parse_json_text(R"({"left": "AAAA", "right": 5})")),
      JsonError);
}

}  // namespace
}  // namespace pmesh::json
