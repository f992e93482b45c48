#include "idl/json/topic_json.h"

#include "idl/json/internal/decoder.h"
#include "idl/json/internal/encoder.h"

namespace pmesh::json {

template <typename T>
nlohmann::ordered_json sample_to_json(const T& sample) {
  return internal::encode_value(sample);
}

template <typename T>
void fill_from_json(const nlohmann::ordered_json& json, OwnedSample<T>& out) {
  const std::string_view type = TopicTraits<T>::name;
  if (!json.is_object()) {
    throw JsonError(std::string(type) + ": expected a JSON object, got " + json.type_name());
  }
  internal::Decoder decoder(json, type, "");
  visit_fields(decoder, out.get());
  decoder.finish();
}

template <typename T>
OwnedSample<T> sample_from_json(const nlohmann::ordered_json& json) {
  OwnedSample<T> out;
  fill_from_json(json, out);
  return out;
}

nlohmann::ordered_json parse_json_text(std::string_view text) {
  try {
    return nlohmann::ordered_json::parse(text.begin(), text.end());
  } catch (const nlohmann::ordered_json::parse_error& e) {
    // nlohmann's message already says "at line L, column C"; the byte offset helps with long
    // one-line samples.
    throw JsonError("malformed JSON at byte " + std::to_string(e.byte) + ": " + e.what());
  }
}

#define PMESH_INSTANTIATE(T)                                                       \
  template nlohmann::ordered_json sample_to_json<T>(const T&);                     \
  template void fill_from_json<T>(const nlohmann::ordered_json&, OwnedSample<T>&); \
  template OwnedSample<T> sample_from_json<T>(const nlohmann::ordered_json&)

PMESH_INSTANTIATE(pmesh_SonarScan);
PMESH_INSTANTIATE(pmesh_RobotState);
PMESH_INSTANTIATE(pmesh_WheelCommand);
PMESH_INSTANTIATE(pmesh_StereoFrame);
PMESH_INSTANTIATE(pmesh_StereoObstacle);
PMESH_INSTANTIATE(pmesh_ControllerTrace);
PMESH_INSTANTIATE(pmesh_SimTruth);
PMESH_INSTANTIATE(pmesh_ServiceStatus);

#undef PMESH_INSTANTIATE

}  // namespace pmesh::json
