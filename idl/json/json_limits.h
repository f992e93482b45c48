// Limits on JSON text before it is parsed. nlohmann's parser is iterative, but printing,
// comparing or destroying a value recurses once per level, so a few hundred thousand '[' would
// overflow the stack long after parsing succeeded. No mesh sample nests deeper than a handful of
// levels; the limit leaves room for hand-written JSON.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace pmesh::json {

inline constexpr std::size_t kMaxJsonDepth = 64;

// The deepest nesting of arrays and objects in `text` (brackets inside strings do not count),
// scanning no further than needed to exceed `limit`.
std::size_t json_nesting_depth(std::string_view text, std::size_t limit = kMaxJsonDepth);

// At most `max_chars` of `text` from `offset`, on one line, with "..." when cut: what an error
// message may quote of the offending input.
std::string excerpt(std::string_view text, std::size_t offset = 0, std::size_t max_chars = 40);

}  // namespace pmesh::json
