// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/io/csv_table.hpp"

#include <algorithm>
#include <limits>

#include "headway/io/text_scan.hpp"

namespace headway {
namespace {
constexpr std::size_t kMaxCsvColumns = 10000;  // more is no table of samples
}  // namespace

CsvLayout read_csv_layout(std::string_view text, const std::string& path) {
  reject_utf16(text, path);
  LineCursor lines(text);
  std::string_view header;
  while (lines.next(header) && trim(header).empty()) {
  }
  if (trim(header).empty()) throw InputError(path, 0, "file is empty");
  if (header.starts_with("\xEF\xBB\xBF")) header.remove_prefix(3);  // UTF-8 byte order mark

  CsvLayout layout;
  layout.header_line = lines.line_number();
  std::size_t commas = 0, semicolons = 0, tabs = 0;
  bool quoted = false;
  for (char c : header) {
    if (c == '"') quoted = !quoted;
    if (quoted) continue;
    commas += c == ',';
    semicolons += c == ';';
    tabs += c == '\t';
  }
  if (tabs >= commas && tabs >= semicolons && tabs > 0) layout.separator = '\t';
  else if (semicolons > commas) layout.separator = ';';
  else layout.separator = ',';
  layout.decimal_comma = layout.separator != ',';

  // A header line of millions of fields (a binary file, a log with no line ends) is no table: stop
  // before keeping a name for each.
  const std::size_t separators = layout.separator == '\t' ? tabs : layout.separator == ';' ? semicolons : commas;
  if (separators >= kMaxCsvColumns) {
    throw InputError(path, layout.header_line, "the header has " + std::to_string(separators + 1) + " columns (at most " +
                                                   std::to_string(kMaxCsvColumns) + "): not a table of samples");
  }
  FieldCursor fields(header, layout.separator);
  std::string_view f;
  while (fields.next(f)) layout.columns.emplace_back(trim(f));
  return layout;
}

std::optional<std::size_t> find_column(const CsvLayout& layout, std::initializer_list<std::string_view> names,
                                       std::initializer_list<std::string_view> prefixes) {
  for (std::string_view wanted : names) {
    for (std::size_t i = 0; i < layout.columns.size(); ++i) {
      if (to_lower(layout.columns[i]) == wanted) return i;
    }
  }
  for (std::string_view prefix : prefixes) {
    for (std::size_t i = 0; i < layout.columns.size(); ++i) {
      const std::string name = to_lower(layout.columns[i]);
      if (name.size() > prefix.size() && name.starts_with(prefix) &&
          (name[prefix.size()] == ' ' || name[prefix.size()] == '(' || name[prefix.size()] == '_')) {
        return i;
      }
    }
  }
  return std::nullopt;
}

void for_each_csv_row(std::string_view text, const std::string& path, const CsvLayout& layout,
                      std::span<const CsvColumn> wanted, DiagnosticSink& sink,
                      const std::function<void(std::span<const double>, std::size_t line)>& row) {
  std::size_t max_col = 0;
  for (const CsvColumn& c : wanted) max_col = std::max(max_col, c.index);
  std::vector<std::string_view> cells(max_col + 1);
  std::vector<double> values(wanted.size());
  LineCursor lines(text);
  std::string_view line;
  while (lines.next(line)) {
    if (lines.line_number() <= layout.header_line || trim(line).empty()) continue;
    FieldCursor fields(line, layout.separator);
    std::size_t n = 0;
    std::string_view f;
    while (n <= max_col && fields.next(f)) cells[n++] = f;
    bool truncated = false;
    for (std::size_t k = 0; k < wanted.size(); ++k) {
      const std::size_t col = wanted[k].index;
      if (col >= n) {
        if (!wanted[k].required) {
          values[k] = std::numeric_limits<double>::quiet_NaN();
          continue;
        }
        truncated = true;
        break;
      }
      const NumberStatus st = parse_number(cells[col], values[k], layout.decimal_comma);
      if (st == NumberStatus::empty && !wanted[k].required) {
        values[k] = std::numeric_limits<double>::quiet_NaN();
      } else if (st != NumberStatus::ok) {
        if (lines.last_line_unterminated() && st != NumberStatus::not_finite) {
          truncated = true;
          break;
        }
        throw InputError(path, lines.line_number(),
                         "column '" + layout.columns[col] + "': " + describe_number_problem(st, cells[col]));
      }
    }
    if (truncated) {
      if (lines.last_line_unterminated()) {
        sink.warn(path, lines.line_number(), "truncated last line ignored");
        continue;
      }
      throw InputError(path, lines.line_number(),
                       "row has " + std::to_string(n) + " fields, fewer than the header's columns");
    }
    row(values, lines.line_number());
  }
}

}  // namespace headway
