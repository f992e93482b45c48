# pmesh_json: every topic type to and from JSON, and the registry of topics by name.
add_library(pmesh_json
  base64.cc
  json_limits.cc
  topic_json.cc
  topic_registry.cc)
target_link_libraries(pmesh_json PUBLIC pmesh_runtime nlohmann_json::nlohmann_json)
pmesh_export_headers(pmesh_json HEADERS fields.h json_error.h internal/decoder.h internal/encoder.h
                     internal/field_kinds.h)

# fuzz/: the libFuzzer target of the JSON decoding, run by the CTest json_fuzz.
add_subdirectory(fuzz)
