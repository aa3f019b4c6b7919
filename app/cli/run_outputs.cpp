// SPDX-License-Identifier: GPL-3.0-or-later
#include "run_outputs.hpp"

#include <filesystem>

#include "headway/io/file_output.hpp"
#include "headway/pipeline/method_registry.hpp"
#include "headway/pipeline/parameter_table.hpp"
#include "headway/pipeline/trajectory_io.hpp"
#include "headway/version.hpp"
#include "method_options.hpp"
#include "output_files.hpp"

namespace headway::cli {
namespace {

std::string steps_csv(const Analysis& a) {
  const PdrResult& pdr = a.pdr();
  MethodTracks tracks{};
  const std::vector<Method> paper = paper_methods();
  for (std::size_t k = 0; k < tracks.size(); ++k) tracks[k] = &a.result(paper[k]).track;
  std::string out = "step,t_s,length_m,heading_raw_deg,gyro_z_sum_deg,x_m,y_m";
  if (a.methods) out += ',' + method_heading_header() + ',' + method_position_header() + ',' + rkhd_header(true);
  if (a.has(Method::mpf)) out += ',' + mpf_header();
  out += '\n';
  out.reserve(pdr.steps.size() * (a.methods ? 280 : 64));
  for (std::size_t i = 0; i < pdr.steps.size(); ++i) {
    const Step& s = pdr.steps[i];
    out += std::to_string(i) + ',' + format_fixed(s.t_s, 4) + ',' + format_fixed(s.length_m, 4) + ',' +
           format_azimuth(s.heading_raw_deg, 4) + ',' + format_fixed(s.gyro_z_sum_deg, 4) + ',' +
           format_fixed(a.raw_track.x_m[i], 4) + ',' + format_fixed(a.raw_track.y_m[i], 4);
    if (a.methods) {
      out += ',' + method_heading_cells(*a.methods, i) + ',' + method_position_cells(tracks, i) + ',' +
             rkhd_cells(*a.robust, &a.rkhd.track, i);
    }
    if (a.has(Method::mpf)) out += ',' + mpf_cells(a, i);
    out += '\n';
  }
  return out;
}

}  // namespace

nlohmann::json write_run_outputs(const Analysis& a, const AnalysisOptions& options, const std::string& dir,
                                 const RunOutputOptions& out) {
  nlohmann::json summary;
  summary["headway"] = {{"version", kVersion}, {"commit", kGitCommit}};  // the build that wrote these files
  summary["recording"] = describe_recording(a.recording());
  summary["pdr"] = describe_pdr(a.pdr());
  if (options.plan) {
    summary["plan"] = {{"path", out.plan_path}, {"name", options.plan->name},
                       {"up_azimuth_deg", options.plan->up_azimuth_deg}};
    if (!out.plan_source.empty()) summary["plan"]["found_beside_the_recording"] = out.plan_source;
  }
  summary["parameters"] = parameters_to_json(options);  // every parameter under its key
  nlohmann::json warnings = describe_warnings(a.recording(), a.pdr());
  for (const Diagnostic& d : a.warnings) warnings.push_back(d.to_string());
  if (a.methods) {
    summary["options"] = describe_options(a.directions_deg);
    summary["methods"] = describe_methods(a);
    summary["segments"] = describe_segments(*a.methods);
    summary["rkhd"] = describe_rkhd(*a.robust);
    summary["mpf"] = describe_mpf(a);
  } else {
    warnings.push_back("no corridor directions (--directions or --plan): the heading methods did not run");
  }
  summary["warnings"] = warnings;

  std::filesystem::create_directories(dir);
  write_file_atomically(dir + "/steps.csv", steps_csv(a));
  if (a.methods) write_file_atomically(dir + "/kf_trace.csv", kf_trace_csv(*a.methods));
  if (a.robust && !a.robust->state_deg.empty()) write_file_atomically(dir + "/rkhd_trace.csv", rkhd_trace_csv(*a.robust));
  write_file_atomically(dir + "/summary.json", summary.dump(2) + "\n");
  write_file_atomically(dir + "/trajectories.geojson", trajectories_geojson(a));
  if (out.tum) {
    if (a.methods) {
      for (Method m : kMethods) {
        if (!a.has(m)) continue;
        write_file_atomically(dir + "/trajectory_" + to_string(m) + ".tum", tum_trajectory(a, a.result(m)));
      }
    } else {
      MethodResult raw;
      raw.track = a.raw_track;
      for (const Step& s : a.pdr().steps) raw.heading_deg.push_back(s.heading_raw_deg);
      write_file_atomically(dir + "/trajectory_raw.tum", tum_trajectory(a, raw));
    }
    if (!a.recording().truth.empty()) write_file_atomically(dir + "/truth.tum", tum_truth(a));
  }
  return summary;
}

std::string run_outcome_line(const Analysis& a, const nlohmann::json& summary) {
  std::string line = std::to_string(a.pdr().steps.size()) + " steps, " +
                     format_fixed(summary["pdr"]["distance_m"].get<double>(), 1) + " m";
  if (a.methods && !a.recording().truth.empty()) {
    const auto& first = a.result(kMethods[0]).position_error_m;
    if (!first || first->count == 0) return line + "; no truth point after the start: no position error";
    line += "; mean position error";
    for (Method m : kMethods) {
      if (a.has(m) && a.result(m).position_error_m) line += std::string(" ") + to_string(m) + ' ' + format_fixed(a.result(m).position_error_m->mean, 2);
    }
    line += " m";
  }
  return line;
}

}  // namespace headway::cli
