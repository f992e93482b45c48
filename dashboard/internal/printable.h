// What a screen shows for one byte of text: printable ASCII as it is, anything else (control
// characters, bytes of multi-byte sequences from a sample's strings) as '?', so text published by
// anyone on the mesh can never move the cursor or change the terminal's state.
#pragma once

namespace pmesh::dashboard::internal {

inline char printable(char c) {
  const auto u = static_cast<unsigned char>(c);
  return (u >= 0x20 && u < 0x7f) ? c : '?';
}

}  // namespace pmesh::dashboard::internal
