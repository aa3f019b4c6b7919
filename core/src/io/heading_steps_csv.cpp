// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/io/heading_steps_csv.hpp"

#include "headway/io/csv_table.hpp"

namespace headway {

HeadingStepsTable read_heading_steps_csv(std::string_view text, const std::string& path) {
  const CsvLayout layout = read_csv_layout(text, path);
  const auto heading_col = find_column(layout, {"heading_deg", "heading_raw_deg"});
  const auto gyro_col = find_column(layout, {"gyro_z_sum_deg"});
  const auto length_col = find_column(layout, {"length_m"});
  if (!heading_col) throw InputError(path, layout.header_line, "no 'heading_deg' column in the header");
  if (!gyro_col) throw InputError(path, layout.header_line, "no 'gyro_z_sum_deg' column in the header");
  std::vector<CsvColumn> cols{{*heading_col, true}, {*gyro_col, true}};
  if (length_col) cols.push_back({*length_col, true});
  HeadingStepsTable t;
  t.has_length = length_col.has_value();
  DiagnosticSink sink;
  for_each_csv_row(text, path, layout, cols, sink, [&](std::span<const double> v, std::size_t) {
    t.heading_deg.push_back(v[0]);
    t.gyro_z_sum_deg.push_back(v[1]);
    if (t.has_length) t.length_m.push_back(v[2]);
  });
  t.warnings = sink.take();
  if (t.heading_deg.empty()) throw InputError(path, 0, "no steps in the file");
  return t;
}

}  // namespace headway
