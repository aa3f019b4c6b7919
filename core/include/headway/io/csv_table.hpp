// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Header-driven reading of delimited text tables (phyphox, Sensor Logger, plain CSV, steps.csv):
// the separator (',', ';' or tab) is detected from the header, columns are found by name
// (case-insensitive), and with a non-comma separator a decimal comma is accepted.
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "headway/base/diagnostics.hpp"

namespace headway {

struct CsvLayout {
  char separator = ',';
  bool decimal_comma = false;
  std::vector<std::string> columns;  ///< names as written, quotes and blanks trimmed
  std::size_t header_line = 1;
};

/// Layout from the first non-empty line of `text`. Throws InputError when the text is empty.
CsvLayout read_csv_layout(std::string_view text, const std::string& path);

/// Index of the first column whose lower-cased name equals one of `names`, or starts with one of
/// `prefixes` (e.g. "x" matches "X (m/s^2)" when followed by a blank or '('). nullopt if none.
std::optional<std::size_t> find_column(const CsvLayout& layout, std::initializer_list<std::string_view> names,
                                       std::initializer_list<std::string_view> prefixes = {});

/// A column to read: its index in the header, and whether every row must hold a number there.
struct CsvColumn {
  std::size_t index = 0;
  bool required = true;
};

/// Calls `row` for every data line with the values of `wanted` columns (NaN where a column is
/// optional and the field empty).
/// Bad numbers throw InputError with file, line and column name; a truncated last line is a warning.
void for_each_csv_row(std::string_view text, const std::string& path, const CsvLayout& layout,
                      std::span<const CsvColumn> wanted, DiagnosticSink& sink,
                      const std::function<void(std::span<const double>, std::size_t line)>& row);

}  // namespace headway
