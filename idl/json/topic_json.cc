#include "idl/json/topic_json.h"

#include "idl/json/internal/decoder.h"
#include "idl/json/internal/encoder.h"
#include "idl/json/json_limits.h"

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
  if (json_nesting_depth(text) > kMaxJsonDepth) {
    throw JsonError("JSON nested deeper than " + std::to_string(kMaxJsonDepth) +
                    " levels (no sample needs more): '" + excerpt(text) + "'");
  }
  try {
    return nlohmann::ordered_json::parse(text.begin(), text.end());
  } catch (const nlohmann::ordered_json::out_of_range& e) {
    // A number too large for a double ("1e999999"): nlohmann throws this, not a parse_error.
    std::string what = e.what();
    if (what.size() > 160) what = what.substr(0, 157) + "...";
    throw JsonError("malformed JSON: " + what);
  } catch (const nlohmann::ordered_json::parse_error& e) {
    // nlohmann's message says "at line L, column C" and quotes the last token read, which can
    // be a whole long string: keep the message short.
    std::string what = e.what();
    if (what.size() > 160) what = what.substr(0, 157) + "...";
    const std::size_t at = e.byte > 0 ? e.byte - 1 : 0;
    throw JsonError("malformed JSON at byte " + std::to_string(e.byte) + " (near '" +
                    excerpt(text, at > 10 ? at - 10 : 0, 30) + "'): " + what);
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
