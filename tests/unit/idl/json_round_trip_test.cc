// Every topic type survives sample -> JSON -> text -> JSON -> sample with every field equal.
#include <gtest/gtest.h>

#include <cmath>

#include "idl/json/topic_json.h"
#include "tests/unit/idl/topic_samples.h"

namespace pmesh::json {
namespace {

template <typename T>
class JsonRoundTrip : public ::testing::Test {};

using TopicTypes = ::testing::Types<pmesh_SonarScan, pmesh_RobotState, pmesh_WheelCommand,
                                    pmesh_StereoFrame, pmesh_StereoObstacle, pmesh_ControllerTrace,
                                    pmesh_SimTruth, pmesh_ServiceStatus>;
TYPED_TEST_SUITE(JsonRoundTrip, TopicTypes);

TYPED_TEST(JsonRoundTrip, DecodeOfEncodeIsFieldEqual) {
  const auto original = testing::make_sample<TypeParam>("round-trip", 3);
  const nlohmann::ordered_json encoded = sample_to_json(*original);
  const auto decoded = sample_from_json<TypeParam>(encoded);
  testing::expect_equal(*original, *decoded, std::string(TopicTraits<TypeParam>::name));
}

TYPED_TEST(JsonRoundTrip, SurvivesTextForm) {
  const auto original = testing::make_sample<TypeParam>("text-form", 4);
  const std::string text = sample_to_json(*original).dump();
  const auto decoded = sample_from_json<TypeParam>(parse_json_text(text));
  testing::expect_equal(*original, *decoded, std::string(TopicTraits<TypeParam>::name));
}

TYPED_TEST(JsonRoundTrip, EmptyObjectIsAllZero) {
  const auto decoded = sample_from_json<TypeParam>(nlohmann::ordered_json::object());
  const OwnedSample<TypeParam> zero;
  testing::expect_equal(*zero, *decoded, "empty");
}

TYPED_TEST(JsonRoundTrip, EveryMemberIsAFieldAndSaltChangesIt) {
  // Two fixtures with different salts: the JSON of each has the same members (all fields, always
  // written) and the fixtures really differ.
  const auto a = sample_to_json(*testing::make_sample<TypeParam>("a", 1));
  const auto b = sample_to_json(*testing::make_sample<TypeParam>("a", 2));
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [key, value] : a.items())
    EXPECT_TRUE(b.contains(key)) << key;
  EXPECT_NE(a, b);
}

TEST(JsonEncoding, EnumsByNameOctetsAsBase64FloatsShortest) {
  auto frame = testing::make_stereo_frame("enc", 2, 2);
  frame->left._buffer[0] = 0xff;
  const auto j = sample_to_json(*frame);
  EXPECT_EQ(j["encoding"], "MONO8");
  EXPECT_TRUE(j["left"].is_string());
  EXPECT_EQ(j["left"].get<std::string>().size(), 8u);  // 4 bytes -> 8 base64 characters

  OwnedSample<pmesh_WheelCommand> command;
  command->left_mps = 0.1f;
  command->right_mps = NAN;
  const auto c = sample_to_json(*command);
  EXPECT_EQ(c["left_mps"].dump(), "0.1");
  EXPECT_EQ(c["right_mps"], "nan");
  const auto back = sample_from_json<pmesh_WheelCommand>(c);
  EXPECT_EQ(back->left_mps, 0.1f);
  EXPECT_TRUE(std::isnan(back->right_mps));
}

TEST(JsonEncoding, InfinitiesRoundTrip) {
  OwnedSample<pmesh_RobotState> state;
  state->x_m = INFINITY;
  state->y_m = -INFINITY;
  const auto back = sample_from_json<pmesh_RobotState>(sample_to_json(*state));
  EXPECT_EQ(back->x_m, INFINITY);
  EXPECT_EQ(back->y_m, -INFINITY);
}

TEST(JsonEncoding, FullSizeStereoPairRoundTrips) {
  const auto frame = testing::make_stereo_frame("vga", 640, 480, 9);
  const auto decoded =
      sample_from_json<pmesh_StereoFrame>(parse_json_text(sample_to_json(*frame).dump()));
  testing::expect_equal(*frame, *decoded, "vga");
}

TEST(JsonEncoding, EnumsAcceptTheirNumericValue) {
  const auto c = sample_from_json<pmesh_ControllerTrace>(nlohmann::ordered_json{{"mode", 2}});
  EXPECT_EQ(c->mode, pmesh_MODE_STOPPED);
}

TEST(OwnedSampleTest, MoveHandsOverTheBuffers) {
  auto a = testing::make_sample<pmesh_SonarScan>("move");
  const auto* buffer = a->readings._buffer;
  OwnedSample<pmesh_SonarScan> b = std::move(a);
  EXPECT_EQ(b->readings._buffer, buffer);
  EXPECT_EQ(a->readings._buffer, nullptr);  // NOLINT(bugprone-use-after-move): moved-from is zeroed
  allocate_elements(b->readings, 2);        // replacing frees the old buffer
  EXPECT_EQ(b->readings._length, 2u);
}

}  // namespace
}  // namespace pmesh::json
