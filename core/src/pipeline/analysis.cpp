#include "headway/pipeline/analysis.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "headway/plan/plan_import.hpp"

#include "headway/base/angles.hpp"
#include "headway/plan/plan_frame.hpp"

namespace headway {

const char* to_string(Method m) {
  switch (m) {
    case Method::ohd: return "ohd";
    case Method::ghd: return "ghd";
    case Method::lhd: return "lhd";
    case Method::khd: return "khd";
    case Method::rkhd: return "rkhd";
  }
  return "unknown";
}

const MethodResult& Analysis::result(Method m) const {
  switch (m) {
    case Method::ohd: return ohd;
    case Method::ghd: return ghd;
    case Method::lhd: return lhd;
    case Method::khd: return khd;
    case Method::rkhd: return rkhd;
  }
  return ohd;
}

namespace {

void fill(MethodResult& out, const std::vector<double>& heading, const Analysis& a) {
  out.heading_deg = heading;
  out.track = dead_reckon(a.pdr().steps, heading, a.pdr().start_x_m, a.pdr().start_y_m);
  if (!out.track.x_m.empty()) {
    out.end_to_start_m = std::hypot(out.track.x_m.back() - a.pdr().start_x_m, out.track.y_m.back() - a.pdr().start_y_m);
  }
  if (!a.recording().truth.empty()) {
    out.position_errors_m = position_errors_m(timed_track(a.pdr(), out.track), a.recording().truth);
    if (!out.position_errors_m.empty()) out.position_error_m = error_stats(out.position_errors_m);
    const auto heading_errors = heading_errors_vs_truth_deg(a.pdr(), a.recording().truth, heading);
    if (!heading_errors.empty()) out.heading_error_vs_truth_deg = error_stats(heading_errors);
  }
  out.segment_heading_errors = segment_heading_errors(*a.methods, heading);
}

// The methods stage: everything after the PDR chain.
void run_methods(Analysis& a, const AnalysisOptions& o) {
  const PdrResult& pdr = a.pdr();
  a.method_options = o.methods;
  a.robust_options = o.robust;
  std::vector<double> raw(pdr.steps.size()), sgyr(pdr.steps.size()), yaw(pdr.steps.size()), t(pdr.steps.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    raw[i] = pdr.steps[i].heading_raw_deg;
    sgyr[i] = pdr.steps[i].gyro_z_sum_deg;
    yaw[i] = pdr.steps[i].gyro_yaw_deg;
    t[i] = pdr.steps[i].t_s;
  }
  a.raw_track = dead_reckon(pdr.steps, raw, pdr.start_x_m, pdr.start_y_m);
  a.directions_deg.clear();
  if (o.directions_deg) a.directions_deg = *o.directions_deg;
  else if (o.plan) a.directions_deg = plan_directions_deg(*o.plan);
  if (a.directions_deg.empty() && o.directions_from_walk) a.directions_deg = directions_from_walk(pdr, a.raw_track);
  if (a.directions_deg.empty()) return;
  a.methods = run_heading_methods(raw, sgyr, a.directions_deg, o.methods);
  a.robust.reset();
  fill(a.ohd, a.methods->ohd_deg, a);
  fill(a.ghd, a.methods->ghd_deg, a);
  fill(a.lhd, a.methods->lhd_deg, a);
  fill(a.khd, a.methods->khd_deg, a);
  a.robust = run_robust_heading(raw, sgyr, a.directions_deg, o.robust, yaw, t);
  fill(a.rkhd, a.robust->heading_deg, a);
}

double up_azimuth(const AnalysisOptions& o) { return o.plan ? o.plan->up_azimuth_deg : 0.0; }

}  // namespace

std::vector<double> directions_from_walk(const PdrResult& pdr, const Track& raw) {
  std::vector<std::array<double, 4>> segments;
  double x = pdr.start_x_m, y = pdr.start_y_m;
  for (std::size_t i = 0; i < pdr.steps.size() && i < raw.x_m.size(); ++i) {
    if (!pdr.steps[i].integrated) continue;
    segments.push_back({x, y, raw.x_m[i], raw.y_m[i]});
    x = raw.x_m[i];
    y = raw.y_m[i];
  }
  // A corridor walked both ways reads as two nearby peaks (the compass's error differs with the
  // direction, by up to twice its error): peaks within 20° merge into one axis, strength-weighted on the
  // doubled angle (axes are modulo 180°); then axes under 0.3 of the strongest are dropped.
  struct Axis {
    double sin2 = 0.0, cos2 = 0.0, strength = 0.0;
    double deg() const { return wrap360(0.5 * rad_to_deg(std::atan2(sin2, cos2))); }
  };
  std::vector<Axis> axes;
  for (const SuggestedDirection& d : suggest_directions(segments, 0.0)) {  // strongest first
    const double s2 = d.strength * std::sin(2.0 * deg_to_rad(d.direction_deg));
    const double c2 = d.strength * std::cos(2.0 * deg_to_rad(d.direction_deg));
    auto near = std::find_if(axes.begin(), axes.end(), [&](const Axis& a) {
      return std::abs(angle_diff(2.0 * a.deg(), 2.0 * d.direction_deg)) < 2.0 * 20.0;
    });
    if (near == axes.end()) {
      axes.push_back({s2, c2, d.strength});
    } else {
      near->sin2 += s2;
      near->cos2 += c2;
      near->strength += d.strength;
    }
  }
  double strongest = 0.0;
  for (const Axis& a : axes) strongest = std::max(strongest, a.strength);
  std::vector<double> out;
  for (const Axis& a : axes) {
    if (a.strength < 0.3 * strongest) continue;
    const double axis = std::fmod(a.deg(), 180.0);
    out.push_back(axis);
    out.push_back(axis + 180.0);
  }
  return out;
}

std::map<double, std::vector<double>> heading_errors_by_direction(const Analysis& a, Method m) {
  std::map<double, std::vector<double>> out;
  if (!a.methods) return out;
  const MethodResult& r = a.result(m);
  for (const SegmentHeadingError& e : r.segment_heading_errors) {
    const StraightSegment& seg = a.methods->segments[e.segment];
    for (std::size_t i = seg.first_step; i <= seg.last_step; ++i) {
      out[e.direction_deg].push_back(std::abs(angle_diff(r.heading_deg[i], e.direction_deg)));
    }
  }
  return out;
}

Analysis analyse(Recording recording, const AnalysisOptions& o) {
  Analysis a;
  PdrResult pdr = run_pdr(recording, o.pdr);
  a.up_azimuth_deg = up_azimuth(o);
  a.pdr_options = o.pdr;
  move_to_plan_frame(a.up_azimuth_deg, recording, pdr);
  a.recording_data = std::make_shared<const Recording>(std::move(recording));
  a.pdr_data = std::make_shared<const PdrResult>(std::move(pdr));
  run_methods(a, o);
  return a;
}

bool same_pdr_inputs(const AnalysisOptions& p, const AnalysisOptions& o) {
  const PdrOptions &x = p.pdr, &y = o.pdr;
  const auto& dx = x.detection;
  const auto& dy = y.detection;
  return x.step_k == y.step_k && x.heading_source == y.heading_source && x.declination_deg == y.declination_deg &&
         x.fusion_weight == y.fusion_weight && x.gravity_window_s == y.gravity_window_s &&
         x.start_x_m == y.start_x_m && x.start_y_m == y.start_y_m && x.start_time_s == y.start_time_s &&
         dx.lowpass_cutoff_hz == dy.lowpass_cutoff_hz && dx.lowpass_length_s == dy.lowpass_length_s &&
         dx.min_amplitude_mps2 == dy.min_amplitude_mps2 && dx.min_period_s == dy.min_period_s &&
         dx.max_period_s == dy.max_period_s && up_azimuth(p) == up_azimuth(o);
}

Analysis reanalyse(const Analysis& previous, const AnalysisOptions& o) {
  Analysis a;
  a.recording_data = previous.recording_data;
  a.pdr_data = previous.pdr_data;
  a.up_azimuth_deg = previous.up_azimuth_deg;
  a.pdr_options = previous.pdr_options;
  run_methods(a, o);
  return a;
}

}  // namespace headway
