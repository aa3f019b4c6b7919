// SPDX-License-Identifier: GPL-3.0-or-later
// headway-cli headings STEPS.csv --directions LIST --out OUT.csv: the four heading methods on
// per-step data (raw heading and accumulated z-gyro), without a recording.
#include <filesystem>
#include <iostream>

#include "arguments.hpp"
#include "commands.hpp"
#include "headway/io/heading_steps_csv.hpp"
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
  std::set<std::string> value_options = method_option_names();
  value_options.insert("out");
  const Arguments a(args, value_options, {"help"});
  if (a.has("help")) {
    std::cout << kHeadingsUsage << method_options_help();
    return 0;
  }
  if (a.positional().size() != 1) throw UsageError(std::string("headings needs one STEPS.csv\n") + kHeadingsUsage);
  const auto out = a.get("out");
  if (!out) throw UsageError(std::string("headings needs --out OUT.csv\n") + kHeadingsUsage);
  const auto directions = directions_option(a);
  if (!directions) throw UsageError(std::string("headings needs --directions LIST\n") + kHeadingsUsage);
  const HeadingMethodOptions options = method_options(a);

  const std::string& path = a.positional()[0];
  const HeadingStepsTable table = read_heading_steps_csv(read_text_file(path), path);
  for (const auto& w : table.warnings) std::cerr << w.to_string() << '\n';
  const std::vector<double>& xi = table.heading_deg;
  const std::vector<double>& sgyr = table.gyro_z_sum_deg;
  const bool with_length = table.has_length;
  std::vector<Step> steps;
  for (double length_m : table.length_m) {
    Step s;
    s.length_m = length_m;
    s.integrated = true;
    steps.push_back(s);
  }

  const HeadingMethodsResult r = run_heading_methods(xi, sgyr, *directions, options);
  const RobustHeadingResult robust = run_robust_heading(xi, sgyr, *directions);
  Track robust_positions;
  std::string csv = "step," + method_heading_header();
  std::array<Track, 4> positions;
  const MethodTracks tracks{&positions[0], &positions[1], &positions[2], &positions[3]};
  if (with_length) {
    positions = {dead_reckon(steps, r.ohd_deg, 0, 0), dead_reckon(steps, r.ghd_deg, 0, 0),
                 dead_reckon(steps, r.lhd_deg, 0, 0), dead_reckon(steps, r.khd_deg, 0, 0)};
    robust_positions = dead_reckon(steps, robust.heading_deg, 0, 0);
    csv += ',' + method_position_header();
  }
  csv += ',' + rkhd_header(with_length);
  csv += '\n';
  for (std::size_t i = 0; i < xi.size(); ++i) {
    csv += std::to_string(i) + ',' + method_heading_cells(r, i);
    if (with_length) csv += ',' + method_position_cells(tracks, i);
    csv += ',' + rkhd_cells(robust, with_length ? &robust_positions : nullptr, i);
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
