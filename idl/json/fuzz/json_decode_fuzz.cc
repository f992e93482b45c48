// libFuzzer target: arbitrary text given to pmesh-topic's JSON path, as `pmesh-topic pub` does:
// parse_json_text (nesting bounded first), then decoding into every topic type. Checks its
// promises: it never crashes, overflows the stack or throws anything but JsonError, and what
// decodes encodes, prints and decodes again to the same JSON.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "idl/json/topic_json.h"

namespace {

using pmesh::json::JsonError;

template <typename T>
void decode_as(const nlohmann::ordered_json& j) {
  pmesh::OwnedSample<T> sample;
  try {
    sample = pmesh::json::sample_from_json<T>(j);
  } catch (const JsonError&) {
    return;  // refused, with a message: fine
  }
  const nlohmann::ordered_json encoded = pmesh::json::sample_to_json(sample.get());
  // What pmesh-topic echo prints: strings cut to their bound must still print.
  const std::string text =
      encoded.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
  try {
    pmesh::OwnedSample<T> again = pmesh::json::sample_from_json<T>(encoded);
    if (pmesh::json::sample_to_json(again.get()) != encoded) std::abort();
  } catch (const JsonError&) {
    std::abort();  // the decoder refused what the encoder wrote
  }
  (void)pmesh::json::parse_json_text(text);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  nlohmann::ordered_json j;
  try {
    j = pmesh::json::parse_json_text(text);
  } catch (const JsonError&) {
    return 0;
  }
  decode_as<pmesh_WheelCommand>(j);
  decode_as<pmesh_SonarScan>(j);
  decode_as<pmesh_RobotState>(j);
  decode_as<pmesh_StereoObstacle>(j);
  decode_as<pmesh_StereoFrame>(j);
  decode_as<pmesh_ControllerTrace>(j);
  decode_as<pmesh_SimTruth>(j);
  decode_as<pmesh_ServiceStatus>(j);
  return 0;
}
