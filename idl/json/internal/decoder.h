// Decoder: the visitor that fills a zeroed sample from a JSON object, strictly: every member
// must be a field of the type, of the right JSON type and within the field's range and bounds.
// Missing members leave their fields zero. Sequences get memory of their own (allocate_elements),
// freed with the sample. Errors are JsonErrors naming the type and the field's path.
#pragma once

#include <nlohmann/json.hpp>

#include <cfloat>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "idl/json/base64.h"
#include "idl/json/fields.h"
#include "idl/json/internal/field_kinds.h"
#include "idl/json/json_error.h"
#include "idl/runtime/owned_sample.h"

namespace pmesh::json::internal {

class Decoder {
 public:
  // `path` is where `object` sits in the sample ("" for the sample itself, "readings[2]", ...).
  Decoder(const nlohmann::ordered_json& object, std::string_view type, std::string path)
      : object_(object), type_(type), path_(std::move(path)) {}

  template <typename F>
  void field(const char* name, F& value) {
    known_.push_back(name);
    const auto it = object_.find(name);
    if (it == object_.end()) return;
    decode_value(*it, value, child(name));
  }

  template <typename Seq>
  void sequence(const char* name, Seq& seq, uint32_t bound) {
    known_.push_back(name);
    const auto it = object_.find(name);
    if (it == object_.end()) return;
    const std::string path = child(name);
    if constexpr (is_octet_sequence_v<Seq>) {
      if (!it->is_string()) fail(path, "expected a base64 string, got " + describe(*it));
      std::vector<uint8_t> bytes;
      try {
        bytes = base64_decode(it->template get_ref<const std::string&>());
      } catch (const std::invalid_argument& e) {
        fail(path, std::string("not valid base64: ") + e.what());
      }
      check_bound(path, bytes.size(), bound, "bytes");
      allocate_elements(seq, static_cast<uint32_t>(bytes.size()));
      if (!bytes.empty()) std::memcpy(seq._buffer, bytes.data(), bytes.size());
    } else {
      if (!it->is_array()) fail(path, "expected an array, got " + describe(*it));
      check_bound(path, it->size(), bound, "elements");
      allocate_elements(seq, static_cast<uint32_t>(it->size()));
      for (std::size_t i = 0; i < it->size(); ++i) {
        decode_value((*it)[i], seq._buffer[i], path + "[" + std::to_string(i) + "]");
      }
    }
  }

  // After the fields were visited: every member of the object must have been one of them.
  void finish() const {
    for (const auto& [key, value] : object_.items()) {
      bool known = false;
      for (const char* k : known_)
        known = known || key == k;
      if (known) continue;
      const std::string shown = key.size() > 40 ? key.substr(0, 37) + "..." : key;
      std::string message = std::string(type_) + ": unknown field '" + shown + "'";
      if (!path_.empty()) message += " in " + path_;
      message += " (fields:";
      for (const char* k : known_)
        message += std::string(" ") + k;
      message += ")";
      throw JsonError(message);
    }
  }

  template <typename F>
  void decode_value(const nlohmann::ordered_json& j, F& value, const std::string& path) const {
    if constexpr (std::is_same_v<F, bool>) {
      if (!j.is_boolean()) fail(path, "expected true or false, got " + describe(j));
      value = j.template get<bool>();
    } else if constexpr (std::is_enum_v<F>) {
      decode_enum(j, value, path);
    } else if constexpr (std::is_integral_v<F>) {
      decode_integer(j, value, path);
    } else if constexpr (std::is_floating_point_v<F>) {
      decode_floating(j, value, path);
    } else if constexpr (is_bounded_string_v<F>) {
      if (!j.is_string()) fail(path, "expected a string, got " + describe(j));
      const auto& text = j.template get_ref<const std::string&>();
      constexpr std::size_t kMax = std::extent_v<F> - 1;
      if (text.size() > kMax) {
        fail(path, "string of " + std::to_string(text.size()) +
                       " characters is longer than its bound " + std::to_string(kMax));
      }
      std::memset(value, 0, sizeof value);
      std::memcpy(value, text.data(), text.size());
    } else {
      if (!j.is_object()) fail(path, "expected an object, got " + describe(j));
      Decoder nested(j, type_, path);
      visit_fields(nested, value);
      nested.finish();
    }
  }

  [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
    throw JsonError(std::string(type_) + ": field '" + path + "': " + problem);
  }

 private:
  std::string child(const char* name) const {
    return path_.empty() ? std::string(name) : path_ + "." + name;
  }

  // A short description: containers by their size (dumping them would copy, and recurse through,
  // all of the input), strings cut to a few characters.
  static std::string describe(const nlohmann::ordered_json& j) {
    std::string text;
    if (j.is_array()) {
      text = "of " + std::to_string(j.size()) + " elements";
    } else if (j.is_object()) {
      text = "with " + std::to_string(j.size()) + " keys";
    } else if (j.is_string()) {
      const std::string& s = j.get_ref<const std::string&>();
      text = nlohmann::ordered_json(s.substr(0, 37))
                 .dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) +
             (s.size() > 37 ? "..." : "");
    } else {
      text = j.dump();
    }
    return std::string(j.type_name()) + " " + text;
  }

  void check_bound(const std::string& path, std::size_t size, uint32_t bound,
                   const char* what) const {
    if (size > std::numeric_limits<uint32_t>::max() || (bound > 0 && size > bound)) {
      fail(path, std::to_string(size) + " " + what + " is more than its bound " +
                     (bound > 0 ? std::to_string(bound) : std::string("2^32-1")));
    }
  }

  template <typename F>
  void decode_integer(const nlohmann::ordered_json& j, F& value, const std::string& path) const {
    using Limits = std::numeric_limits<F>;
    const std::string range =
        "(" + std::to_string(+Limits::min()) + ".." + std::to_string(+Limits::max()) + ")";
    if (j.is_number_unsigned()) {
      const auto u = j.template get<uint64_t>();
      if (u > static_cast<uint64_t>(Limits::max()))
        fail(path, std::to_string(u) + " is out of range " + range);
      value = static_cast<F>(u);
    } else if (j.is_number_integer()) {
      const auto i = j.template get<int64_t>();
      if constexpr (std::is_unsigned_v<F>) {
        if (i < 0) fail(path, std::to_string(i) + " is out of range " + range);
      } else {
        if (i < static_cast<int64_t>(Limits::min()) || i > static_cast<int64_t>(Limits::max())) {
          fail(path, std::to_string(i) + " is out of range " + range);
        }
      }
      value = static_cast<F>(i);
    } else if (j.is_number_float()) {
      fail(path, "expected an integer " + range + ", got " + describe(j));
    } else {
      fail(path, "expected an integer, got " + describe(j));
    }
  }

  template <typename F>
  void decode_floating(const nlohmann::ordered_json& j, F& value, const std::string& path) const {
    if (j.is_string()) {
      const auto& s = j.template get_ref<const std::string&>();
      if (s == "nan")
        value = std::numeric_limits<F>::quiet_NaN();
      else if (s == "inf")
        value = std::numeric_limits<F>::infinity();
      else if (s == "-inf")
        value = -std::numeric_limits<F>::infinity();
      else
        fail(path, "expected a number (or \"nan\", \"inf\", \"-inf\"), got " + describe(j));
      return;
    }
    if (!j.is_number()) fail(path, "expected a number, got " + describe(j));
    const double d = j.template get<double>();
    if constexpr (std::is_same_v<F, float>) {
      if (d > FLT_MAX || d < -FLT_MAX) fail(path, j.dump() + " is out of range for a float");
    }
    value = static_cast<F>(d);
  }

  template <typename F>
  void decode_enum(const nlohmann::ordered_json& j, F& value, const std::string& path) const {
    std::string names;
    for (const auto& e : enum_names(value))
      names += (names.empty() ? "" : ", ") + std::string(e.name);
    if (j.is_string()) {
      for (const auto& e : enum_names(value)) {
        if (e.name == j.template get_ref<const std::string&>()) {
          value = e.value;
          return;
        }
      }
      fail(path, describe(j) + " is not one of " + names);
    }
    if (j.is_number_integer()) {
      const auto i = j.template get<int64_t>();
      for (const auto& e : enum_names(value)) {
        if (static_cast<int64_t>(e.value) == i) {
          value = e.value;
          return;
        }
      }
      fail(path, std::to_string(i) + " is not the value of one of " + names);
    }
    fail(path, "expected one of " + names + ", got " + describe(j));
  }

  const nlohmann::ordered_json& object_;
  std::string_view type_;
  std::string path_;
  std::vector<const char*> known_;
};

}  // namespace pmesh::json::internal
