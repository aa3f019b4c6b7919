// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// For the tests that walk the parameter table: a value of each parameter that is not its default,
// in its range, so that a place which drops or mistakes a parameter shows it.
#include <cmath>

#include "headway/pipeline/parameter_table.hpp"

namespace headway::test {

/// A value of `row` other than its default: the other switch position, the next choice, a number
/// between the default and an end of the range (whole for integers), a number for an unset one.
inline ParameterValue other_value(const ParameterRow& row) {
  const ParameterValue d = row.get(Parameters{});
  if (const bool* b = std::get_if<bool>(&d)) return !*b;
  if (row.kind == ParameterKind::choice) {
    const std::string now = std::holds_alternative<std::string>(d) ? std::get<std::string>(d) : std::string();
    for (std::string_view c : row.choices) {
      if (c != now) return std::string(c);
    }
  }
  const double lo = std::max(row.min, -1000.0), hi = std::min(row.max, 1000.0);
  const double v = std::holds_alternative<double>(d) ? std::get<double>(d) : (lo + hi) / 2.0 + 0.25;
  double other = v < hi ? v + (hi - v) / 4.0 : v - (v - lo) / 4.0;
  if (row.kind == ParameterKind::integer) other = std::round(other) == v ? v + (v < hi ? 1.0 : -1.0) : std::round(other);
  return other;
}

/// Parameters with every parameter at its other value.
inline Parameters every_parameter_changed() {
  Parameters p;
  for (const ParameterRow& row : parameter_table()) set_parameter(row, p, other_value(row));
  return p;
}

}  // namespace headway::test
