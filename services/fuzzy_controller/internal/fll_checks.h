// The numbers of an imported FLL rule base, checked: fuzzylite accepts a reversed range
// ("range: 3 0") and NaN or infinite term parameters ("term: near Triangle nan 0 1"), which
// make every output NaN or a term that never fires. Each problem names the file and the line.
#pragma once

#include <string>

namespace fl {
class Engine;
}

namespace pmesh::fuzzy::internal {

// Throws RuleBaseError "<origin>:<line>: ..." for a variable whose range is not finite or not
// increasing, or a term with a NaN parameter, an infinite one other than a triangle's or
// trapezoid's outer corner (a shoulder), or corners out of order.
void check_fll_numbers(const fl::Engine& engine, const std::string& fll, const std::string& origin);

}  // namespace pmesh::fuzzy::internal
