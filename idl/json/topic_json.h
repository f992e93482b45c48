// Every topic type to and from JSON, one JSON member per IDL field in IDL order (hence
// nlohmann::ordered_json: robot, seq and stamp_ns come first), derived from the field lists in
// fields.h.
//
//   sample_to_json(scan)                   {"robot": "pioneer", "seq": 7, ..., "readings": [{...}]}
//   sample_from_json<pmesh_SonarScan>(j)   an OwnedSample, or a JsonError naming type and field
//
// Enums are written by name; octet sequences (images) as base64; non-finite floats as "nan",
// "inf", "-inf". Decoding is strict (unknown fields, wrong JSON types, out-of-range integers,
// over-long strings and over-long sequences are errors) and missing fields are zero.
#pragma once

#include <nlohmann/json.hpp>

#include <string_view>

#include "idl/json/json_error.h"
#include "idl/runtime/owned_sample.h"
#include "idl/runtime/topic_traits.h"

namespace pmesh::json {

// Defined for the eight topic types.
template <typename T>
nlohmann::ordered_json sample_to_json(const T& sample);

template <typename T>
OwnedSample<T> sample_from_json(const nlohmann::ordered_json& json);

// Fills `out` (which should be freshly zeroed) from `json`. On error `out` may be half-filled,
// but still owns everything it holds.
template <typename T>
void fill_from_json(const nlohmann::ordered_json& json, OwnedSample<T>& out);

// Parses JSON text; a JsonError says where it broke ("malformed JSON at byte 17: ...").
nlohmann::ordered_json parse_json_text(std::string_view text);

}  // namespace pmesh::json
