// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/pipeline/analysis.hpp"

#include "headway/pipeline/method_registry.hpp"
#include "headway/pipeline/parameter_table.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "headway/pipeline/mpf_walls.hpp"
#include "headway/plan/plan_import.hpp"

#include "headway/base/angles.hpp"
#include "headway/plan/plan_frame.hpp"

namespace headway {

const char* to_string(Method m) { return method_info(m).name.data(); }

std::optional<Method> parse_method(std::string_view name) {
  for (const MethodInfo& i : method_registry()) {
    if (name == i.name) return i.id;
  }
  return std::nullopt;
}

std::optional<Method> parse_mpf_heading_source(std::string_view name) {
  const std::optional<Method> m = parse_method(name);
  return m && method_info(*m).heading_source ? m : std::nullopt;
}

std::optional<Method> mpf_alternative(const MpfOptions& o) {
  if (!o.alternative_source || *o.alternative_source == o.heading_source || *o.alternative_source == Method::mpf) return std::nullopt;
  return o.alternative_source;
}

const char* alternative_name(const MpfOptions& o) { return o.alternative_source ? to_string(*o.alternative_source) : "none"; }

bool set_alternative(MpfOptions& o, std::string_view name) {
  if (name == "none") {
    o.alternative_source.reset();
    return true;
  }
  const std::optional<Method> m = parse_mpf_heading_source(name);
  if (!m) return false;
  o.alternative_source = *m;
  return true;
}

const char* to_string(WallSource s) {
  return s == WallSource::outlines ? "outlines" : s == WallSource::image ? "image" : "auto";
}

bool parse_wall_source(std::string_view name, WallSource& s) {
  if (name == "outlines") s = WallSource::outlines;
  else if (name == "image") s = WallSource::image;
  else if (name == "auto") s = WallSource::automatic;
  else return false;
  return true;
}

void validate(const MpfOptions& o) {
  Parameters p;  // each option against its row of the parameter table
  p.mpf = o;
  check_section(p, "mpf");
}

const MethodResult& Analysis::result(Method m) const { return this->*method_info(m).result; }

Analysis::MpfInputs Analysis::mpf_inputs() const {
  MpfInputs in;
  const std::vector<double>& heading = result(mpf_options.heading_source).heading_deg;
  const auto& steps = pdr().steps;
  if (heading.size() != steps.size()) return in;  // the source did not run (validate keeps MPF from walking its own)
  in.heading_deg = heading;
  if (const auto alt = mpf_alternative(mpf_options)) {
    const std::vector<double>& h = result(*alt).heading_deg;
    if (h.size() == steps.size()) in.alternative_heading_deg = h;
  }
  in.length_m.reserve(steps.size());
  in.integrated.reserve(steps.size());
  for (const Step& s : steps) {
    in.length_m.push_back(s.length_m);
    in.integrated.push_back(s.integrated);
  }
  return in;
}

MapMatchingOptions Analysis::mpf_filter_options() const {
  MapMatchingOptions m = mpf_options.filter;
  if (mpf_options.jitter_from_data && robust) m.heading_jitter_sd_deg = robust->jitter_sd_deg;
  return m;
}

namespace {

// A method's result from its heading and its track (dead reckoned from the heading unless given).
void fill(MethodResult& out, const std::vector<double>& heading, const Analysis& a, const Track* track = nullptr) {
  out.heading_deg = heading;
  out.track = track ? *track : dead_reckon(a.pdr().steps, heading, a.pdr().start_x_m, a.pdr().start_y_m);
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

// MPF's heading at each step: the bearing of its track's move, or the forward cloud's heading
// where the step did not move (not integrated) or the cloud was re-seeded (a recovery: the move
// then holds the re-seed's jump too). With the lineage track the bearing is that particle's heading
// at the step; with the mean track (the default) it is the posterior mean position's move.
std::vector<double> track_heading_deg(const Track& t, double x0, double y0, const MapMatchingResult& r) {
  std::vector<double> out(t.x_m.size());
  for (std::size_t i = 0; i < t.x_m.size(); ++i) {
    const double dx = t.x_m[i] - x0, dy = t.y_m[i] - y0;
    const bool moved = std::hypot(dx, dy) > 1e-3 && r.steps[i].recovery == 0;
    out[i] = moved ? wrap360(rad_to_deg(std::atan2(dx, dy))) : r.heading_deg[i];
    x0 = t.x_m[i];
    y0 = t.y_m[i];
  }
  return out;
}

// Where the walk starts for MPF: the PDR's start, or on walls from an image where that lies in a
// blocked cell (a truth mark drawn on a shop's front, a mask painted over the start) the nearest
// walkable cell within 2 m. False, with the reason in a.mpf_why_not, when there is none.
bool mpf_start(Analysis& a, const WallGrid* grid, double& x_m, double& y_m) {
  x_m = a.pdr().start_x_m;
  y_m = a.pdr().start_y_m;
  if (!grid || !grid->blocked_at_plan(x_m, y_m)) return true;
  constexpr double kReach_m = 2.0;
  char where[96];
  std::snprintf(where, sizeof where, "the walk's start (%.2f, %.2f) m lies in a blocked cell of the walls", x_m, y_m);
  const auto near = nearest_walkable(*grid, x_m, y_m, kReach_m);
  if (!near) {
    const std::string why = std::string(where) + " and no walkable cell is within 2 m: MPF did not run";
    a.mpf_why_not = a.walls_file + ": " + why;
    a.warnings.push_back({Severity::warning, a.walls_file, 0, why});
    return false;
  }
  char moved[96];
  std::snprintf(moved, sizeof moved, ": MPF starts from the nearest walkable cell, %.2f m away",
                std::hypot(near->first - x_m, near->second - y_m));
  a.warnings.push_back({Severity::warning, a.walls_file, 0, std::string(where) + moved});
  x_m = near->first;
  y_m = near->second;
  return true;
}

// MPF: the steps walked by particles that may not cross the plan's walls, with the heading of the
// method the options name. Runs where the plan has walls of the kind mpf.walls asks for; a plan
// without them gives a warning. `walls`, when given, are the plan's walls already built (another
// run on the same plan).
void run_mpf(Analysis& a, const AnalysisOptions& o, std::shared_ptr<const MpfWalls> walls = nullptr) {
  validate(o.mpf);
  a.mpf_options = o.mpf;
  if (!o.mpf.enabled || !o.plan) return;
  if (!walls) {
    walls = std::make_shared<const MpfWalls>(mpf_walls(*o.plan, o.mpf, o.plan_file, o.painted_walls));
    a.warnings.insert(a.warnings.end(), walls->warnings.begin(), walls->warnings.end());
  }
  a.walls_source = walls->source;
  a.walls_file = walls->file;
  if (!walls->index) {
    a.mpf_why_not = (walls->why_not_file.empty() ? "" : walls->why_not_file + ": ") + walls->why_not;
    a.warnings.push_back({Severity::warning, walls->why_not_file, 0, walls->why_not});
    return;
  }
  const Analysis::MpfInputs in = a.mpf_inputs();
  if (in.heading_deg.empty()) return;
  double x0 = 0.0, y0 = 0.0;
  if (!mpf_start(a, walls->grid.get(), x0, y0)) return;
  MapMatchingResult r = run_map_matching(*walls->index, in.length_m, in.heading_deg, in.integrated, x0, y0,
                                         a.mpf_filter_options(), in.alternative_heading_deg);
  a.warnings.insert(a.warnings.end(), r.warnings.begin(), r.warnings.end());
  if (r.x_m.size() != in.length_m.size()) return;  // the filter gave nothing (its warning says why)
  const Track track{r.x_m, r.y_m};
  fill(a.mpf, track_heading_deg(track, x0, y0, r), a, &track);
  a.walls = walls->index;
  a.wall_grid = walls->grid;
  a.built_walls = std::move(walls);
  a.map_matching = std::move(r);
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
  run_mpf(a, o);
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
  return p.pdr == o.pdr && up_azimuth(p) == up_azimuth(o);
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

void rerun_mpf(Analysis& a, const AnalysisOptions& o) {
  std::shared_ptr<const MpfWalls> walls = std::move(a.built_walls);  // the same plan: its walls are kept
  a.mpf = MethodResult{};
  a.map_matching.reset();
  a.walls.reset();
  a.wall_grid.reset();
  a.mpf_why_not.clear();
  if (a.methods) run_mpf(a, o, std::move(walls));
}

}  // namespace headway
