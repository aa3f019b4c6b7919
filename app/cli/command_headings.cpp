// headway-cli headings STEPS.csv --directions LIST --out OUT.csv: the four heading methods on
// per-step data (raw heading and accumulated z-gyro), without a recording.
#include <filesystem>
#include <iostream>

#include "arguments.hpp"
#include "commands.hpp"
#include "headway/io/csv_table.hpp"
#include "headway/io/file_output.hpp"
#include "headway/heading/robust_heading.hpp"
#include "headway/io/text_scan.hpp"
#include "method_options.hpp"

namespace headway::cli {
namespace {

constexpr const char* kHeadingsUsage =
    "usage: headway-cli headings STEPS.csv --directions LIST --out OUT.csv [options]\n"
    "  STEPS.csv needs the columns heading_deg (or heading_raw_deg) and gyro_z_sum_deg; length_m\n"
    "  is optional and adds the positions of each method from (0, 0).\n";

}  // namespace

int command_headings(const std::vector<std::string>& args) {
  std::set<std::string> value_options = {"out"};
  value_options.insert(kMethodOptionNames.begin(), kMethodOptionNames.end());
  const Arguments a(args, value_options, {"help"});
  if (a.has("help")) {
    std::cout << kHeadingsUsage << kMethodOptionsHelp;
    return 0;
  }
  if (a.positional().size() != 1) throw UsageError(std::string("headings needs one STEPS.csv\n") + kHeadingsUsage);
  const auto out = a.get("out");
  if (!out) throw UsageError(std::string("headings needs --out OUT.csv\n") + kHeadingsUsage);
  const auto directions = directions_option(a);
  if (!directions) throw UsageError(std::string("headings needs --directions LIST\n") + kHeadingsUsage);
  const HeadingMethodOptions options = method_options(a);

  const std::string& path = a.positional()[0];
  const std::string text = read_text_file(path);
  const CsvLayout layout = read_csv_layout(text, path);
  const auto heading_col = find_column(layout, {"heading_deg", "heading_raw_deg"});
  const auto gyro_col = find_column(layout, {"gyro_z_sum_deg"});
  const auto length_col = find_column(layout, {"length_m"});
  if (!heading_col) throw InputError(path, layout.header_line, "no 'heading_deg' column in the header");
  if (!gyro_col) throw InputError(path, layout.header_line, "no 'gyro_z_sum_deg' column in the header");
  std::vector<CsvColumn> cols{{*heading_col, true}, {*gyro_col, true}};
  if (length_col) cols.push_back({*length_col, true});
  std::vector<double> xi, sgyr;
  std::vector<Step> steps;
  DiagnosticSink sink;
  for_each_csv_row(text, path, layout, cols, sink, [&](std::span<const double> v, std::size_t) {
    xi.push_back(v[0]);
    sgyr.push_back(v[1]);
    if (length_col) {
      Step s;
      s.length_m = v[2];
      s.integrated = true;
      steps.push_back(s);
    }
  });
  for (const auto& w : sink.take()) std::cerr << w.to_string() << '\n';
  if (xi.empty()) throw InputError(path, 0, "no steps in the file");

  const HeadingMethodsResult r = run_heading_methods(xi, sgyr, *directions, options);
  const RobustHeadingResult robust = run_robust_heading(xi, sgyr, *directions);
  Track robust_positions;
  std::string csv = "step," + method_heading_header();
  std::array<Track, 4> positions;
  const MethodTracks tracks{&positions[0], &positions[1], &positions[2], &positions[3]};
  if (length_col) {
    positions = {dead_reckon(steps, r.ohd_deg, 0, 0), dead_reckon(steps, r.ghd_deg, 0, 0),
                 dead_reckon(steps, r.lhd_deg, 0, 0), dead_reckon(steps, r.khd_deg, 0, 0)};
    robust_positions = dead_reckon(steps, robust.heading_deg, 0, 0);
    csv += ',' + method_position_header();
  }
  csv += ',' + rkhd_header(length_col.has_value());
  csv += '\n';
  for (std::size_t i = 0; i < xi.size(); ++i) {
    csv += std::to_string(i) + ',' + method_heading_cells(r, i);
    if (length_col) csv += ',' + method_position_cells(tracks, i);
    csv += ',' + rkhd_cells(robust, length_col ? &robust_positions : nullptr, i);
    csv += '\n';
  }
  const auto parent = std::filesystem::path(*out).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  write_file_atomically(*out, csv);
  std::size_t fitted = 0;
  for (const auto& s : r.segments) fitted += s.fitted;
  std::cerr << xi.size() << " steps, " << r.segments.size() << " straight segments, " << fitted << " fitted -> "
            << *out << '\n';
  return 0;
}

}  // namespace headway::cli
