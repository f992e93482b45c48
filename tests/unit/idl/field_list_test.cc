// The field lists of idl/json/fields.h cover each C struct idlc generates: every byte of a struct
// belongs to a listed field or is padding. A field added to an .idl file but not to fields.h
// usually leaves a hole here (or grows the struct past the last listed field).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "idl/json/fields.h"
#include "idl/json/json_error.h"
#include "idl/json/topic_registry.h"

namespace pmesh::json {
namespace {

struct Extent {
  std::size_t offset, size, align;
  std::string name;
};

class LayoutRecorder {
 public:
  explicit LayoutRecorder(const void* base) : base_(static_cast<const char*>(base)) {}
  template <typename F>
  void field(const char* name, F& value) {
    add(name, &value, sizeof(F), alignof(F));
  }
  template <typename Seq>
  void sequence(const char* name, Seq& seq, uint32_t) {
    add(name, &seq, sizeof(Seq), alignof(Seq));
  }
  std::vector<Extent> extents;
  std::set<std::string> names;

 private:
  void add(const char* name, const void* at, std::size_t size, std::size_t align) {
    extents.push_back(
        {static_cast<std::size_t>(static_cast<const char*>(at) - base_), size, align, name});
    names.insert(name);
  }
  const char* base_;
};

template <typename T>
void expect_covered(const char* type) {
  T sample{};
  LayoutRecorder recorder(&sample);
  visit_fields(recorder, sample);
  auto extents = recorder.extents;
  ASSERT_FALSE(extents.empty()) << type;
  EXPECT_EQ(recorder.names.size(), extents.size()) << type << ": a field name listed twice";
  EXPECT_TRUE(std::is_sorted(extents.begin(), extents.end(),
                             [](const Extent& a, const Extent& b) { return a.offset < b.offset; }))
      << type << ": fields not listed in IDL order";
  std::size_t end = 0;
  for (const auto& e : extents) {
    ASSERT_GE(e.offset, end) << type << "." << e.name << " overlaps the field before it";
    EXPECT_LT(e.offset - end, e.align) << type << ": bytes " << end << ".." << e.offset
                                       << " before '" << e.name << "' belong to no listed field";
    end = e.offset + e.size;
  }
  EXPECT_LT(sizeof(T) - end, alignof(T))
      << type << ": bytes after '" << extents.back().name << "' belong to no listed field";
}

TEST(FieldLists, CoverEveryStruct) {
  expect_covered<pmesh_Point3>("Point3");
  expect_covered<pmesh_SonarReading>("SonarReading");
  expect_covered<pmesh_RuleActivation>("RuleActivation");
  expect_covered<pmesh_Contact>("Contact");
  expect_covered<pmesh_SonarScan>("SonarScan");
  expect_covered<pmesh_RobotState>("RobotState");
  expect_covered<pmesh_WheelCommand>("WheelCommand");
  expect_covered<pmesh_StereoFrame>("StereoFrame");
  expect_covered<pmesh_StereoObstacle>("StereoObstacle");
  expect_covered<pmesh_ControllerTrace>("ControllerTrace");
  expect_covered<pmesh_SimTruth>("SimTruth");
  expect_covered<pmesh_ServiceStatus>("ServiceStatus");
}

TEST(FieldLists, EnumNamesCoverTheirValuesInOrder) {
  // idlc numbers enum values from 0 in IDL order; the name tables must list them all in order.
  auto check = [](auto names) {
    for (std::size_t i = 0; i < names.size(); ++i)
      EXPECT_EQ(static_cast<std::size_t>(names[i].value), i) << names[i].name;
  };
  check(enum_names(pmesh_InputSource{}));
  check(enum_names(pmesh_ControllerMode{}));
  check(enum_names(pmesh_LinkStatus{}));
  check(enum_names(pmesh_ServiceState{}));
  check(enum_names(pmesh_PixelEncoding{}));
  EXPECT_EQ(enum_names(pmesh_ServiceState{}).back().value, pmesh_SERVICE_STOPPED);
  EXPECT_EQ(enum_names(pmesh_ControllerMode{}).back().value, pmesh_MODE_EMERGENCY);
}

TEST(TopicRegistry, HasEveryTopicOnceWithItsTraits) {
  const auto topics = topic_registry();
  EXPECT_EQ(topics.size(), 8u);
  EXPECT_EQ(topic_names(),
            "ControllerTrace, RobotState, ServiceStatus, SimTruth, SonarScan, StereoFrame, "
            "StereoObstacle, WheelCommand");
  const auto* sonar = find_topic("SonarScan");
  ASSERT_NE(sonar, nullptr);
  EXPECT_EQ(sonar->type_name, "pmesh::SonarScan");
  EXPECT_EQ(sonar->descriptor, TopicTraits<pmesh_SonarScan>::descriptor());
  EXPECT_EQ(sonar->qos_kind, QosKind::SensorData);
  EXPECT_EQ(find_topic("WheelCommand")->default_qos().reliability, Reliability::Reliable);
  EXPECT_EQ(find_topic("sonarscan"), nullptr);
}

TEST(TopicRegistry, JsonThroughTheErasedInterface) {
  const auto* entry = find_topic("WheelCommand");
  ASSERT_NE(entry, nullptr);
  auto sample = entry->from_json(nlohmann::ordered_json{{"left_mps", 0.25}, {"source", "hand"}});
  EXPECT_EQ(sample->seq(), 0u);
  sample->stamp_ns() = 42;
  const auto back = entry->to_json(sample->data());
  EXPECT_EQ(back["left_mps"], 0.25);
  EXPECT_EQ(back["source"], "hand");
  EXPECT_EQ(back["stamp_ns"], 42);
  EXPECT_THROW(entry->from_json(nlohmann::ordered_json{{"left", 1}}), JsonError);
}

}  // namespace
}  // namespace pmesh::json
