// Command-line side of the checked numbers: a CLI11 validator that refuses NaN, infinities and
// values outside a documented range with a message naming the flag and the range, and
// add_checked_option(), the way every program of the mesh declares a numeric flag. Its help
// line reads "... within [min, max] unit", which the flag-walking test relies on to find a
// numeric flag that forgot its range.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "idl/validation/checked_number.h"

namespace pmesh::validation {

// Validates each given value (lists too): parsed as a number, finite, within `range`.
CLI::Validator checked(const Range& range);

// Adds `--name` bound to `variable` (a number or a vector of numbers), checked against `range`,
// with its default shown.
template <typename T>
CLI::Option* add_checked_option(CLI::App& app, const std::string& name, T& variable,
                                const std::string& description, const Range& range) {
  return app.add_option(name, variable, description)->check(checked(range))->capture_default_str();
}

}  // namespace pmesh::validation
