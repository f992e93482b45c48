// Checked numbers: the one rule every number from a flag or a file goes through. A value is
// accepted only when it is finite and within the range the setting documents; a check like
// `value < 0` alone would let NaN through (every comparison with NaN is false), so the test
// here is written the other way round: inside the range, or refused.
#pragma once

#include <chrono>
#include <string>
#include <string_view>

namespace pmesh::validation {

// A closed or half-open interval of meaningful values, with the unit the error message names.
// Both bounds are finite: no setting of the mesh means anything at infinity.
struct Range {
  double min = 0;
  double max = 0;
  bool min_open = false;  // true: min itself is excluded, "(min, max]"
  bool max_open = false;
  std::string_view unit;  // "m", "s", "Hz", ... or empty

  // [min, max]
  static constexpr Range closed(double min, double max, std::string_view unit = {}) {
    return {min, max, false, false, unit};
  }
  // (min, max]: for sizes, periods and rates that must be strictly positive.
  static constexpr Range above(double min, double max, std::string_view unit = {}) {
    return {min, max, true, false, unit};
  }

  bool contains(double v) const;
  // "[0, 5] m", "(0, 60] s"
  std::string describe() const;
};

// The longest duration the mesh's nanosecond clock can hold with room to add to it: about 292
// years fit in int64 nanoseconds; settings are capped well below (a century).
inline constexpr double kMaxDurationS = 3.15e9;

// Empty when `value` is finite and within `range`; else the reason, e.g. "nan is not a finite
// number within [0, 5] m".
std::string range_error(double value, const Range& range);

// Throws std::invalid_argument "<what>: <reason>" when `value` is not finite or out of range;
// returns the value otherwise. `what` names the flag, or the file, line and field.
double check_number(std::string_view what, double value, const Range& range);

// Seconds to nanoseconds, checked against `range` (whose max must be <= kMaxDurationS) first, so
// that the conversion can neither overflow nor turn NaN into a garbage count.
std::chrono::nanoseconds checked_seconds(std::string_view what, double seconds, const Range& range);

// Formats a number the way the messages print bounds and values (shortest round-trip form).
std::string format_number(double value);

}  // namespace pmesh::validation
