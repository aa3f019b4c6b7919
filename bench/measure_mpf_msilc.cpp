// SPDX-License-Identifier: GPL-3.0-or-later
// Measures MPF against the other methods on the benchmark's MS ILC traces (bench/walks.csv rows of
// dataset msilc2020), building each floor's plan from the GeoJSON and floor_info.json beside the
// trace. Not a Google Benchmark: a measuring program, run by scripts/measure-mpf.
//   headway_measure_mpf_msilc WALKS_CSV [--FLAG VALUE]…
// with FLAG any parameter's flag, as headway-cli takes it (`--mpf-length-scale-sd 0.01`,
// `--pdr-step-k 0.4`; `headway-cli parameters` lists them); the cross-validations of
// docs/map_matching.md run it over small grids of MPF's.
// Prints one line per trace (mean position error per method, m) and the summary.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "headway/pipeline/parameter_table.hpp"

#include "headway/io/read_recording.hpp"
#include "headway/io/text_scan.hpp"
#include "headway/mapmatching/particle_filter.hpp"
#include "headway/metrics/metrics.hpp"
#include "headway/pipeline/analysis.hpp"
#include "headway/plan/plan_import.hpp"

using namespace headway;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) out.emplace_back();
    else if (c != '\r') out.back() += c;
  }
  return out;
}

std::vector<double> numbers(const std::string& s) {
  std::vector<double> out;
  std::istringstream in(s);
  double v = 0;
  while (in >> v) out.push_back(v);
  return out;
}

// The floor's shapes in the floor image's metric frame (x east from the west edge, y north from the
// south edge): the image covers the shapes' bounding box, width × height metres (floor_info.json).
Plan msilc_floor_plan(const fs::path& folder) {
  GeoJsonPlan g = import_geojson_plan(read_text_file((folder / "geojson_map.json").string()),
                                      (folder / "geojson_map.json").string());
  const auto info = nlohmann::json::parse(read_text_file((folder / "floor_info.json").string()));
  const double w = info.at("map_info").at("width").get<double>(), h = info.at("map_info").at("height").get<double>();
  double lo_x = INFINITY, hi_x = -INFINITY, lo_y = INFINITY, hi_y = -INFINITY;
  for (const auto& o : g.plan.outlines)
    for (const auto& [x, y] : o.points_m) {
      lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x), lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
    }
  for (auto& o : g.plan.outlines)
    for (auto& [x, y] : o.points_m) {
      x = (x - lo_x) / (hi_x - lo_x) * w;
      y = (y - lo_y) / (hi_y - lo_y) * h;
    }
  return g.plan;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: headway_measure_mpf_msilc WALKS_CSV [--FLAG VALUE]... (any parameter's flag)\n";
    return 2;
  }
  const fs::path walks = argv[1];
  AnalysisOptions base;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    const ParameterRow* row = a.starts_with("--") ? find_parameter_by_flag(a.substr(2)) : nullptr;
    if (!row) {
      std::cerr << a << ": not a parameter's flag (headway-cli parameters lists them)\n";
      return 2;
    }
    try {
      set_parameter(*row, base, parse_parameter(*row, argv[i + 1]));
    } catch (const ParameterError& e) {
      std::cerr << a << ": " << e.what() << "\n";
      return 2;
    }
  }
  const MapMatchingOptions mpf = base.mpf.filter;
  std::istringstream lines(read_text_file(walks.string()));
  std::string line;
  std::getline(lines, line);  // header
  const char* names[] = {"OHD", "GHD", "LHD", "KHD", "RKHD", "MPF"};
  std::printf("%-44s", "trace");
  for (const char* n : names) std::printf(" %6s", n);
  std::printf("  jitter  died%%  resampled  recovered  ignored  crossings\n");
  std::vector<double> sums(6, 0.0);
  int traces = 0, mpf_best = 0;
  while (std::getline(lines, line)) {
    const auto f = split_csv_line(line);
    if (f.size() < 4 || f[1] != "msilc2020") continue;
    const fs::path trace = walks.parent_path() / f[0];
    AnalysisOptions o = base;
    o.plan = msilc_floor_plan(trace.parent_path());
    o.directions_deg = numbers(f[3]);
    o.mpf.enabled = false;  // run here, with this program's own filter options
    o.mpf.filter = mpf;
    Recording rec = read_recording(trace.string());
    // The reader moves the truth's origin to its first point: the plan moves with it.
    const auto origin = numbers(std::string(rec.metadata.at("truth_origin_in_map_m")).replace(
        rec.metadata.at("truth_origin_in_map_m").find(','), 1, " "));
    for (auto& out : o.plan->outlines)
      for (auto& [x, y] : out.points_m) x -= origin[0], y -= origin[1];
    const Analysis a = analyse(std::move(rec), o);
    // The inputs and options the pipeline gives MPF (RKHD's heading, the raw compass for the
    // alternative share, RKHD's jitter estimate), the filter's options this program's.
    const Analysis::MpfInputs in = a.mpf_inputs();
    const MapMatchingOptions m = a.mpf_filter_options();
    const WallIndex walls(o.plan->outlines);
    const MapMatchingResult r = run_map_matching(walls, in.length_m, in.heading_deg, in.integrated, a.pdr().start_x_m,
                                                 a.pdr().start_y_m, m, in.alternative_heading_deg);
    Track t{r.x_m, r.y_m};
    const double mpf_mean = error_stats(position_errors_m(timed_track(a.pdr(), t), a.recording().truth)).mean;
    std::vector<double> e;
    for (Method meth : kMethods) {
      if (meth != Method::mpf) e.push_back(a.result(meth).position_error_m->mean);
    }
    e.push_back(mpf_mean);
    std::size_t died = 0, before = 0, resampled = 0;
    for (const auto& s : r.steps) died += s.died, before += s.alive_before, resampled += s.resampled;
    std::size_t crossings = 0;  // steps of the reported track that cross a wall
    for (std::size_t i = 1; i < r.x_m.size(); ++i) crossings += walls.crosses(r.x_m[i - 1], r.y_m[i - 1], r.x_m[i], r.y_m[i]);
    const std::string label = trace.parent_path().filename().string() + "/" + trace.filename().string();
    std::printf("%-44s", label.c_str());
    for (double v : e) std::printf(" %6.2f", v);
    std::printf("  %5.2f°  %5.1f  %9zu  %9zu  %7zu  %9zu\n", a.robust->jitter_sd_deg, 100.0 * static_cast<double>(died) / static_cast<double>(std::max<std::size_t>(1, before)),
                resampled, r.recovered_steps, r.walls_ignored_steps, crossings);
    if (const char* dump = std::getenv("MPF_DUMP_DIR")) {  // for looking at a trace: walls, tracks, truth
      const std::string stem = std::string(dump) + "/" + trace.stem().string();
      std::FILE* out = std::fopen((stem + ".csv").c_str(), "w");
      for (const auto& ol : o.plan->outlines) {
        std::fprintf(out, "W");
        for (const auto& [x, y] : ol.points_m) std::fprintf(out, ",%.2f,%.2f", x, y);
        std::fprintf(out, "\n");
      }
      for (const auto& tp : a.recording().truth) std::fprintf(out, "T,%.2f,%.2f,%.2f\n", tp.t_s, tp.x_m, tp.y_m);
      for (std::size_t i = 0; i < r.x_m.size(); ++i) {
        std::fprintf(out, "S,%zu,%.2f,%.2f,%.2f,%.2f,%.2f,%u,%d,%.1f,%.1f,%.2f,%.2f\n", i, a.pdr().steps[i].t_s, a.rkhd.track.x_m[i],
                     a.rkhd.track.y_m[i], r.x_m[i], r.y_m[i], r.steps[i].alive_after, r.steps[i].recovery, a.rkhd.heading_deg[i],
                     r.heading_deg[i], r.filtered_x_m[i], r.filtered_y_m[i]);
      }
      std::fclose(out);
    }
    for (std::size_t k = 0; k < e.size(); ++k) sums[k] += e[k];
    ++traces;
    if (mpf_mean < *std::min_element(e.begin(), e.end() - 1)) ++mpf_best;
  }
  std::printf("%-44s", ("mean of " + std::to_string(traces) + " traces").c_str());
  for (double s : sums) std::printf(" %6.2f", s / std::max(1, traces));
  std::printf("\nMPF below every other method on %d of %d traces\n", mpf_best, traces);
  return 0;
}
