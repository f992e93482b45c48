#include "idl/validation/checked_number.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace pmesh::validation {

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  const bool above_min = min_open ? v > min : v >= min;
  const bool below_max = max_open ? v < max : v <= max;
  return above_min && below_max;
}

std::string Range::describe() const {
  // Appended piece by piece: GCC 12 warns (-Wrestrict, wrongly) on "(" + std::string.
  std::string s(1, min_open ? '(' : '[');
  s += format_number(min);
  s += ", ";
  s += format_number(max);
  s += max_open ? ')' : ']';
  if (!unit.empty()) {
    s += ' ';
    s.append(unit);
  }
  return s;
}

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc() ? std::string(buffer, end) : std::string("?");
}

std::string range_error(double value, const Range& range) {
  if (range.contains(value)) return {};
  std::string s = format_number(value);
  s += " is not a finite number within ";
  s += range.describe();
  return s;
}

double check_number(std::string_view what, double value, const Range& range) {
  const std::string why = range_error(value, range);
  if (!why.empty()) throw std::invalid_argument(std::string(what) + ": " + why);
  return value;
}

std::chrono::nanoseconds checked_seconds(std::string_view what, double seconds,
                                         const Range& range) {
  check_number(what, seconds, range);
  const double capped = std::min(seconds, kMaxDurationS);  // a range past the cap is a bug
  return std::chrono::nanoseconds(static_cast<int64_t>(std::llround(capped * 1e9)));
}

}  // namespace pmesh::validation
