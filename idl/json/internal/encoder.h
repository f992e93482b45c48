// Encoder: the visitor that turns a sample into a JSON object, one member per IDL field.
//
// Numbers stay numbers (floats printed in their shortest exact form); non-finite floats become
// the strings "nan", "inf" and "-inf", which JSON has no numbers for; enums become their IDL
// names; bounded strings become strings; sequences become arrays, except octet sequences, which
// become base64 strings.
#pragma once

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <span>
#include <string>

#include "idl/json/base64.h"
#include "idl/json/fields.h"
#include "idl/json/internal/field_kinds.h"
#include "idl/runtime/idl_fields.h"

namespace pmesh::json::internal {

template <typename F>
nlohmann::ordered_json encode_value(const F& value);

class Encoder {
 public:
  explicit Encoder(nlohmann::ordered_json& out) : out_(out) {}

  template <typename F>
  void field(const char* name, const F& value) {
    out_[name] = encode_value(value);
  }

  template <typename Seq>
  void sequence(const char* name, const Seq& seq, uint32_t /*bound*/) {
    if constexpr (is_octet_sequence_v<Seq>) {
      out_[name] = base64_encode(std::span<const uint8_t>(seq._buffer, seq._length));
    } else {
      nlohmann::ordered_json array = nlohmann::ordered_json::array();
      for (const auto& element : elements_of(seq))
        array.push_back(encode_value(element));
      out_[name] = std::move(array);
    }
  }

 private:
  nlohmann::ordered_json& out_;
};

inline nlohmann::ordered_json encode_floating(double value, bool is_float) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (!is_float) return value;
  // A float widened to double prints as 0.10000000149011612; its shortest decimal form (0.1)
  // reads back as the same float, and is what a person expects to see.
  char text[32];
  const auto [end, ec] = std::to_chars(text, text + sizeof text, static_cast<float>(value));
  double shortest = value;
  if (ec == std::errc()) std::from_chars(text, end, shortest);
  return shortest;
}

template <typename F>
nlohmann::ordered_json encode_value(const F& value) {
  if constexpr (std::is_same_v<F, bool>) {
    return value;
  } else if constexpr (std::is_enum_v<F>) {
    for (const auto& e : enum_names(value)) {
      if (e.value == value) return std::string(e.name);
    }
    return static_cast<int64_t>(value);  // a value this build does not know (a newer peer)
  } else if constexpr (std::is_integral_v<F>) {
    return value;
  } else if constexpr (std::is_floating_point_v<F>) {
    return encode_floating(value, std::is_same_v<F, float>);
  } else if constexpr (is_bounded_string_v<F>) {
    return std::string(text_of(value));
  } else {
    nlohmann::ordered_json object = nlohmann::ordered_json::object();
    Encoder encoder(object);
    visit_fields(encoder, const_cast<F&>(value));  // the encoder only reads
    return object;
  }
}

}  // namespace pmesh::json::internal
