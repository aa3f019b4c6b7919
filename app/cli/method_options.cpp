// SPDX-License-Identifier: GPL-3.0-or-later
#include "method_options.hpp"

#include <cmath>
#include <iostream>
#include <map>
#include <stdexcept>

#include "headway/base/angles.hpp"
#include "headway/io/file_output.hpp"
#include "headway/pipeline/method_registry.hpp"
#include "parameter_flags.hpp"

namespace headway::cli {

std::set<std::string> method_option_names() {
  std::set<std::string> s = parameter_flags({"methods"});
  s.insert("directions");
  return s;
}

std::string method_options_help() {
  return "  --directions LIST     corridor directions, degrees in [0, 360), e.g. 125,90,0,270\n" +
         parameter_help(true, {"methods"});
}

HeadingMethodOptions method_options(const Arguments& a) {
  Parameters p;
  apply_parameter_flags(a, p, std::cerr, {"methods"});
  try {
    validate(p.methods);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  return p.methods;
}

std::optional<std::vector<double>> directions_option(const Arguments& a) {
  if (a.get("directions") == std::optional<std::string>("walk")) return std::nullopt;  // run_request takes it
  auto d = a.list("directions");
  if (!d) return std::nullopt;
  try {
    validate_directions(*d);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--directions: ") + e.what());
  }
  return d;
}

std::string method_heading_header() {
  std::string out = "turning";
  for (Method m : paper_methods()) out += "," + std::string(method_info(m).name) + "_deg";
  return out + ",lhd_delta_deg,khd_delta_deg";
}

std::string method_heading_cells(const HeadingMethodsResult& r, std::size_t i) {
  auto opt = [](const std::optional<double>& v) { return v ? format_fixed(*v, 4) : std::string(); };
  return std::string(r.turning[i] ? "1" : "0") + ',' + format_azimuth(r.ohd_deg[i], 4) + ',' +
         format_azimuth(r.ghd_deg[i], 4) + ',' + format_azimuth(r.lhd_deg[i], 4) + ',' + format_azimuth(r.khd_deg[i], 4) +
         ',' + opt(r.lhd_delta_deg[i]) + ',' + opt(r.khd_delta_deg[i]);
}

std::string method_position_header() {
  std::string out;
  for (Method m : paper_methods()) {
    const std::string name(method_info(m).name);
    out += (out.empty() ? "x_" : ",x_") + name + "_m,y_" + name + "_m";
  }
  return out;
}

std::string method_position_cells(const MethodTracks& t, std::size_t i) {
  std::string out;
  for (const Track* tr : t) {
    if (!out.empty()) out += ',';
    out += format_fixed(tr->x_m[i], 4) + ',' + format_fixed(tr->y_m[i], 4);
  }
  return out;
}

std::string rkhd_header(bool with_positions) {
  return with_positions ? "rkhd_deg,rkhd_delta_deg,x_rkhd_m,y_rkhd_m" : "rkhd_deg,rkhd_delta_deg";
}

std::string rkhd_cells(const RobustHeadingResult& r, const Track* positions, std::size_t i) {
  std::string out = format_azimuth(r.heading_deg[i], 4) + ',' + (r.delta_deg[i] ? format_fixed(*r.delta_deg[i], 4) : std::string());
  if (positions) out += ',' + format_fixed(positions->x_m[i], 4) + ',' + format_fixed(positions->y_m[i], 4);
  return out;
}

nlohmann::json describe_rkhd(const RobustHeadingResult& r) {
  std::size_t corrected = 0, turning = 0;
  for (const auto& d : r.delta_deg) corrected += d.has_value();
  for (bool t : r.turning) turning += t;
  return {{"nis_mean", r.nis_mean},
          {"jitter_sd_deg", r.jitter_sd_deg},
          {"updates", r.updates},
          {"rejected", r.rejected},
          {"pauses", r.pauses},
          {"corrected_steps", corrected},
          {"turning_steps", turning},
          {"coefficients_deg", {r.final_state.a(), r.final_state.b(), r.final_state.c(), r.final_state.d(), r.final_state.e()}}};
}

std::string mpf_header() { return "mpf_deg,x_mpf_m,y_mpf_m,mpf_alive,mpf_ess,mpf_resampled,mpf_recovery"; }

std::string mpf_cells(const Analysis& a, std::size_t i) {
  const MapMatchingStepInfo& s = a.map_matching->steps[i];
  return format_azimuth(a.mpf.heading_deg[i], 4) + ',' + format_fixed(a.mpf.track.x_m[i], 4) + ',' +
         format_fixed(a.mpf.track.y_m[i], 4) + ',' + std::to_string(s.alive_after) + ',' + format_fixed(s.ess, 1) + ',' +
         (s.resampled ? "1" : "0") + ',' + std::to_string(s.recovery);
}

nlohmann::json describe_mpf(const Analysis& a) {
  const MpfOptions& o = a.mpf_options;
  nlohmann::json j;
  j["ran"] = a.has(Method::mpf);
  if (!a.has(Method::mpf)) {
    j["why_not"] = !o.enabled              ? "turned off (--mpf-enabled off)"
                   : !a.mpf_why_not.empty() ? a.mpf_why_not
                                            : "no plan with walls (outlines, e.g. a GeoJSON floor): MPF needs them";
  }
  if (!a.map_matching) return j;
  j["walls_source"] = a.walls_source;
  if (!a.walls_file.empty()) j["walls_file"] = a.walls_file;
  if (a.wall_grid) {
    const WallGrid& g = *a.wall_grid;
    j["walls_grid"] = {{"width_cells", g.width},
                       {"height_cells", g.height},
                       {"metres_per_cell", g.metres_per_cell()},
                       {"pixels_per_cell", g.pixels_per_cell},
                       {"walkable_share", static_cast<double>(g.walkable_cells()) / static_cast<double>(g.blocked.size())}};
  }
  const MapMatchingResult& r = *a.map_matching;
  std::size_t died = 0, entering = 0, resampled = 0, split = 0;
  for (const MapMatchingStepInfo& s : r.steps) {
    died += s.died;
    entering += s.alive_before;
    resampled += s.resampled;
    split += s.clusters > 1;
  }
  j["walls"] = a.walls ? a.walls->size() : 0;
  if (o.jitter_from_data && a.robust) j["heading_jitter_sd_deg_used"] = a.robust->jitter_sd_deg;
  j["killed_share"] = entering ? static_cast<double>(died) / static_cast<double>(entering) : 0.0;
  j["resampled_steps"] = resampled;
  j["split_steps"] = split;
  j["recovered_steps"] = r.recovered_steps;
  j["walls_ignored_steps"] = r.walls_ignored_steps;
  // The weight of the particles walking the alternative heading at the end: near 1 where the walls
  // chose it over the heading source's.
  if (!r.steps.empty() && mpf_alternative(o)) j["alternative_weight_final"] = r.steps.back().alternative_weight;
  return j;
}

namespace {
// The Kalman traces' numbers: ten significant digits, as the covariances span many decades.
std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}
}  // namespace

std::string kf_trace_csv(const HeadingMethodsResult& r) {
  std::string out =
      "segment,step,update,p_a,p_b,p_c,p_d,p_e,innovation_deg,innovation_variance,a_deg,b_deg,c_deg,d_deg,e_deg\n";
  for (const KalmanTraceRow& k : r.kf_trace) {
    out += std::to_string(k.segment) + ',' + std::to_string(k.step) + ',' + std::to_string(k.update);
    for (int j = 0; j < 5; ++j) out += ',' + num(k.p_diagonal(j));
    out += ',' + num(k.innovation_deg) + ',' + num(k.innovation_variance);
    for (int j = 0; j < 5; ++j) out += ',' + num(k.x.x(j));
    out += '\n';
  }
  return out;
}

std::string rkhd_trace_csv(const RobustHeadingResult& r) {
  std::string out = "step,h_deg,a_deg,b_deg,c_deg,d_deg,e_deg,p_h,p_a,p_b,p_c,p_d,p_e\n";
  for (std::size_t i = 0; i < r.state_deg.size(); ++i) {
    out += std::to_string(i) + ',' + format_azimuth(r.state_deg[i][0], 4);
    for (std::size_t j = 1; j < 6; ++j) out += ',' + num(r.state_deg[i][j]);
    for (std::size_t j = 0; j < 6; ++j) out += ',' + num(r.variance_deg2[i][j]);
    out += '\n';
  }
  return out;
}

namespace {
nlohmann::json stats_json(const ErrorStats& s) {
  if (s.count == 0) {  // nothing to average: no number at all rather than a 0 that reads like a result
    return {{"count", 0},      {"min", nullptr},  {"mean", nullptr}, {"max", nullptr}, {"std", nullptr},
            {"rmse", nullptr}, {"p75", nullptr},  {"note", kNothingToAverage}};
  }
  return {{"count", s.count}, {"min", s.min}, {"mean", s.mean}, {"max", s.max},
          {"std", s.std},     {"rmse", s.rmse}, {"p75", s.p75}};
}
}  // namespace

nlohmann::json describe_methods(const Analysis& a) {
  nlohmann::json out;
  for (Method method : kMethods) {
    if (!a.has(method)) {  // MPF without walls: no figures rather than empty ones
      out[to_string(method)] = nullptr;
      continue;
    }
    const MethodResult& r = a.result(method);
    nlohmann::json m;
    // Truth but none of it after the start: a count of 0 and a note; no truth at all: null.
    m["position_error_m"] = r.position_error_m       ? stats_json(*r.position_error_m)
                            : a.recording().truth.empty() ? nlohmann::json()
                                                          : stats_json(ErrorStats{});
    m["heading_error_vs_truth_deg"] = r.heading_error_vs_truth_deg ? stats_json(*r.heading_error_vs_truth_deg) : nlohmann::json();
    m["end_to_start_m"] = r.end_to_start_m;
    nlohmann::json segs = nlohmann::json::array();
    for (const SegmentHeadingError& e : r.segment_heading_errors) {
      segs.push_back({{"segment", e.segment}, {"direction_deg", e.direction_deg}, {"steps", e.steps},
                      {"mean_abs_deg", e.mean_abs_deg}, {"max_abs_deg", e.max_abs_deg},
                      {"min_abs_deg", e.min_abs_deg}});
    }
    m["heading_error_per_segment"] = segs;
    nlohmann::json dirs = nlohmann::json::array();
    for (const auto& [d, errs] : heading_errors_by_direction(a, method)) {
      const ErrorStats s = error_stats(errs);
      dirs.push_back({{"direction_deg", d}, {"steps", s.count}, {"mean_abs_deg", s.mean}, {"max_abs_deg", s.max},
                      {"min_abs_deg", s.min}});
    }
    m["heading_error_per_direction"] = dirs;
    out[to_string(method)] = m;
  }
  return out;
}

nlohmann::json describe_segments(const HeadingMethodsResult& r) {
  nlohmann::json segs = nlohmann::json::array();
  for (std::size_t k = 0; k < r.segments.size(); ++k) {
    const StraightSegment& s = r.segments[k];
    nlohmann::json j = {{"segment", k}, {"first_step", s.first_step}, {"last_step", s.last_step},
                        {"training_steps", s.training_steps.size()}, {"fitted", s.fitted}};
    j["mean_heading_deg"] = s.mean_heading_deg ? nlohmann::json(*s.mean_heading_deg) : nlohmann::json();
    j["direction_deg"] = s.direction_deg ? nlohmann::json(*s.direction_deg) : nlohmann::json();
    if (s.fitted) {
      j["lhd_coefficients_deg"] = {s.lhd.a(), s.lhd.b(), s.lhd.c(), s.lhd.d(), s.lhd.e()};
      j["khd_coefficients_deg"] = {s.khd.a(), s.khd.b(), s.khd.c(), s.khd.d(), s.khd.e()};
    }
    segs.push_back(j);
  }
  return segs;
}

nlohmann::json describe_options(std::span<const double> directions) {
  return {{"directions_deg", std::vector<double>(directions.begin(), directions.end())}};
}

}  // namespace headway::cli
