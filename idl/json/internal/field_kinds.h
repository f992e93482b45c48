// How the JSON visitors tell the kinds of IDL fields apart in the C structs idlc generates.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace pmesh::json::internal {

// A bounded IDL string: char name[N + 1].
template <typename F>
inline constexpr bool is_bounded_string_v =
    std::is_array_v<F>&& std::is_same_v<std::remove_extent_t<F>, char>;

// A DDS sequence: {_maximum, _length, _buffer, _release}.
template <typename Seq>
concept DdsSequence = requires(Seq s) {
  s._maximum;
  s._length;
  s._buffer;
  s._release;
};

template <typename Seq>
using element_of = std::remove_pointer_t<decltype(std::declval<Seq&>()._buffer)>;

// sequence<octet>: bytes, shown as base64.
template <typename Seq>
inline constexpr bool is_octet_sequence_v = std::is_same_v<element_of<Seq>, uint8_t>;

}  // namespace pmesh::json::internal
