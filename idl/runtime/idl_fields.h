// Helpers for the C structs idlc generates: bounded strings (char arrays) and DDS sequences
// (`_maximum, _length, _buffer, _release`) seen as std::string_view and std::span.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <span>
#include <string>
#include <string_view>

namespace pmesh {

// The text of a bounded IDL string.
template <std::size_t N>
std::string_view text_of(const char (&field)[N]) {
  return std::string_view(field, strnlen(field, N));
}

// Copies `text` into a bounded IDL string, truncating to fit and always NUL-terminating.
// Returns false when it had to truncate.
template <std::size_t N>
bool set_text(char (&field)[N], std::string_view text) {
  const std::size_t n = std::min(text.size(), N - 1);
  std::memcpy(field, text.data(), n);
  std::memset(field + n, 0, N - n);
  return n == text.size();
}

// A read-only view of a DDS sequence's elements.
template <typename Seq>
auto elements_of(const Seq& seq) {
  using Element = std::remove_pointer_t<decltype(seq._buffer)>;
  return std::span<const Element>(seq._buffer, seq._length);
}

// A mutable view of a DDS sequence's elements.
template <typename Seq>
auto mutable_elements_of(Seq& seq) {
  using Element = std::remove_pointer_t<decltype(seq._buffer)>;
  return std::span<Element>(seq._buffer, seq._length);
}

// Points a sequence at memory the caller owns (a std::vector, an image buffer) without copying,
// for writing. The sequence does not own the memory: the caller keeps it alive across the write.
template <typename Seq, typename Element>
void borrow_into(Seq& seq, std::span<Element> data) {
  seq._buffer = const_cast<std::remove_const_t<Element>*>(data.data());
  seq._length = static_cast<uint32_t>(data.size());
  seq._maximum = static_cast<uint32_t>(data.size());
  seq._release = false;
}

}  // namespace pmesh
