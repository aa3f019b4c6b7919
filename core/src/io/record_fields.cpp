// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/io/record_fields.hpp"

namespace headway {

bool read_number_fields(FieldCursor& fields, std::span<double> out, std::string_view record,
                        std::string& problem, bool& missing, bool decimal_comma) {
  missing = false;
  std::string_view f;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (fields.next_simple_number(out[i]) == FieldCursor::Simple::ok) continue;
    if (!fields.next(f)) {
      missing = true;
      problem = std::string(record) + " record ends after " + std::to_string(i) + " of " +
                std::to_string(out.size()) + " numeric fields";
      return false;
    }
    const NumberStatus st = parse_number(f, out[i], decimal_comma);
    if (st != NumberStatus::ok) {
      problem = std::string(record) + " field " + std::to_string(i + 1) + ": " + describe_number_problem(st, f);
      return false;
    }
  }
  return true;
}

}  // namespace headway
