// SPDX-License-Identifier: GPL-3.0-or-later
// A live walk's analysis step by step (live_analysis.hpp).
#include "headway/live/live_analysis.hpp"

#include <cmath>
#include <cstdio>

#include "headway/base/angles.hpp"
#include "headway/io/orientation_math.hpp"
#include "headway/pipeline/method_registry.hpp"
#include "headway/pipeline/mpf_walls.hpp"
#include "headway/plan/wall_grid.hpp"

namespace headway {

Parameters real_time_parameters(Parameters p) {
  p.pdr.real_time = true;
  p.robust.smoother = false;
  set_track(p.mpf.filter, "filtered");
  p.mpf.jitter_from_data = false;
  return p;
}

bool is_real_time(const Parameters& p) { return real_time_parameters(p) == p; }

OrientationSample orientation_sample(const LiveSample& s) {
  return orientation_from_quaternion(s.t_s, s.v[0], s.v[1], s.v[2], s.v[3]);
}

namespace {
AnalysisOptions made_real_time(AnalysisOptions o) {
  static_cast<Parameters&>(o) = real_time_parameters(o);
  return o;
}
double up_of(const AnalysisOptions& o) { return o.plan ? o.plan->up_azimuth_deg : 0.0; }
}  // namespace

LiveAnalysis::LiveAnalysis(AnalysisOptions options, std::string source)
    : o_(made_real_time(std::move(options))), source_(std::move(source)), pdr_(o_.pdr, up_of(o_), source_) {
  validate(o_.methods);
  validate(o_.mpf);
  if (o_.directions_deg) directions_ = *o_.directions_deg;
  else if (o_.plan) directions_ = plan_directions_deg(*o_.plan);
  if (!directions_.empty()) validate_directions(directions_);
  if (directions_.empty() && o_.directions_from_walk) {
    warnings_.push_back({Severity::warning, source_, 0,
                         "the corridors from the walk's own axes need the whole walk: live, only the raw heading is "
                         "drawn (the recorded analysis after the walk finds them)"});
  }
}

LiveAnalysis::~LiveAnalysis() = default;

void LiveAnalysis::add(const SampleChunk& chunk) {
  for (const LiveSample& s : chunk.samples) {
    switch (chunk.sensor) {
      case LiveSensor::accelerometer: pdr_.add_accel({s.t_s, s.v[0], s.v[1], s.v[2]}); break;
      case LiveSensor::gyroscope: pdr_.add_gyro({s.t_s, s.v[0], s.v[1], s.v[2]}); break;
      case LiveSensor::magnetometer: pdr_.add_mag({s.t_s, s.v[0], s.v[1], s.v[2]}); break;
      case LiveSensor::orientation: pdr_.add_orientation(orientation_sample(s)); break;
    }
  }
}

bool LiveAnalysis::has(Method m) const {
  if (directions_.empty() || is_brought(m)) return false;
  return m != Method::mpf || mpf_ != nullptr;
}

const std::vector<double>& LiveAnalysis::heading_deg(Method m) const {
  static const std::vector<double> none;
  if (!has(m)) return none;
  switch (m) {
    case Method::ohd: return paper_->result().ohd_deg;
    case Method::ghd: return paper_->result().ghd_deg;
    case Method::lhd: return paper_->result().lhd_deg;
    case Method::khd: return paper_->result().khd_deg;
    case Method::rkhd: return rkhd_heading_;
    case Method::mpf: return mpf_heading_;
  }
  return none;
}

const Track& LiveAnalysis::track(Method m) const {
  static const Track none;
  return has(m) ? tracks_[static_cast<std::size_t>(m)] : none;
}

std::vector<Diagnostic> LiveAnalysis::warnings() const {
  std::vector<Diagnostic> out = warnings_;
  const std::vector<Diagnostic> chain = pdr_.warnings();
  out.insert(out.end(), chain.begin(), chain.end());
  return out;
}

void LiveAnalysis::start_methods() {
  methods_started_ = true;
  raw_ = {};
  if (directions_.empty()) return;
  paper_ = std::make_unique<HeadingMethodsRun>(directions_, o_.methods);
  rkhd_ = std::make_unique<RobustHeadingFilter>(directions_, o_.robust);
  start_mpf();
}

// As the recorded analysis's run_mpf: the plan's walls, the start (moved off a blocked cell of walls
// from an image), the filter.
void LiveAnalysis::start_mpf() {
  if (!o_.mpf.enabled || !o_.plan) return;
  auto walls = std::make_shared<const MpfWalls>(headway::mpf_walls(*o_.plan, o_.mpf, o_.plan_file));
  warnings_.insert(warnings_.end(), walls->warnings.begin(), walls->warnings.end());
  if (!walls->index) {
    mpf_why_not_ = (walls->why_not_file.empty() ? "" : walls->why_not_file + ": ") + walls->why_not;
    warnings_.push_back({Severity::warning, walls->why_not_file, 0, walls->why_not});
    return;
  }
  if (walls->index->empty()) {
    mpf_why_not_ = "MPF: the plan has no outlines (walls), so there is no map matching";
    warnings_.push_back({Severity::warning, {}, 0, mpf_why_not_});
    return;
  }
  double x = pdr().start_x_m, y = pdr().start_y_m;
  if (walls->grid && walls->grid->blocked_at_plan(x, y)) {
    char where[96];
    std::snprintf(where, sizeof where, "the walk's start (%.2f, %.2f) m lies in a blocked cell of the walls", x, y);
    const auto near = nearest_walkable(*walls->grid, x, y, 2.0);
    if (!near) {
      const std::string why = std::string(where) + " and no walkable cell is within 2 m: MPF did not run";
      mpf_why_not_ = walls->file + ": " + why;
      warnings_.push_back({Severity::warning, walls->file, 0, why});
      return;
    }
    char moved[96];
    std::snprintf(moved, sizeof moved, ": MPF starts from the nearest walkable cell, %.2f m away",
                  std::hypot(near->first - x, near->second - y));
    warnings_.push_back({Severity::warning, walls->file, 0, std::string(where) + moved});
    x = near->first;
    y = near->second;
  }
  mpf_x0_ = mpf_last_x_ = x;
  mpf_y0_ = mpf_last_y_ = y;
  mpf_ = std::make_unique<MapMatchingFilter>(*walls->index, x, y, o_.mpf.filter, mpf_alternative(o_.mpf).has_value());
  walls_ = std::move(walls);
}

namespace {
// Eq. 5 for one step, as dead_reckon.
void reckon(Track& t, const Step& s, double heading_deg, double x0, double y0) {
  double x = t.x_m.empty() ? x0 : t.x_m.back(), y = t.y_m.empty() ? y0 : t.y_m.back();
  if (s.integrated) {
    x += s.length_m * std::sin(deg_to_rad(heading_deg));
    y += s.length_m * std::cos(deg_to_rad(heading_deg));
  }
  t.x_m.push_back(x);
  t.y_m.push_back(y);
}
}  // namespace

void LiveAnalysis::method_step(std::size_t i) {
  const Step& s = pdr().steps[i];
  const double x0 = pdr().start_x_m, y0 = pdr().start_y_m;
  reckon(raw_, s, s.heading_raw_deg, x0, y0);
  if (directions_.empty()) return;
  paper_->add_step(s.heading_raw_deg, s.gyro_z_sum_deg);
  const HeadingMethodsResult& p = paper_->result();
  reckon(tracks_[static_cast<std::size_t>(Method::ohd)], s, p.ohd_deg[i], x0, y0);
  reckon(tracks_[static_cast<std::size_t>(Method::ghd)], s, p.ghd_deg[i], x0, y0);
  reckon(tracks_[static_cast<std::size_t>(Method::lhd)], s, p.lhd_deg[i], x0, y0);
  reckon(tracks_[static_cast<std::size_t>(Method::khd)], s, p.khd_deg[i], x0, y0);
  rkhd_steps_.push_back(rkhd_->add_step(s.heading_raw_deg, s.gyro_z_sum_deg, s.gyro_yaw_deg, s.t_s));
  rkhd_heading_.push_back(rkhd_steps_.back().heading_deg);
  reckon(tracks_[static_cast<std::size_t>(Method::rkhd)], s, rkhd_heading_.back(), x0, y0);
  if (!mpf_) return;
  const double source = heading_deg(o_.mpf.heading_source)[i];
  const auto alternative = mpf_alternative(o_.mpf);
  mpf_->add_step(s.length_m, source, s.integrated, alternative ? heading_deg(*alternative)[i] : 0.0);
  const MapMatchingStepInfo info = mpf_->advance();
  mpf_info_.push_back(info);
  const double x = mpf_->estimate_x_m(), y = mpf_->estimate_y_m();
  const double raw = s.integrated ? mpf_->estimate_heading_deg() : wrap360(source);
  mpf_raw_heading_deg_.push_back(raw);
  // As the recorded analysis's track_heading_deg: the bearing of the estimate's move, or the cloud's
  // heading where it did not move or was re-seeded.
  const double dx = x - mpf_last_x_, dy = y - mpf_last_y_;
  const bool moved = std::hypot(dx, dy) > 1e-3 && info.recovery == 0;
  mpf_heading_.push_back(moved ? wrap360(rad_to_deg(std::atan2(dx, dy))) : raw);
  Track& t = tracks_[static_cast<std::size_t>(Method::mpf)];
  t.x_m.push_back(x);
  t.y_m.push_back(y);
  mpf_last_x_ = x;
  mpf_last_y_ = y;
}

std::size_t LiveAnalysis::advance(bool final) {
  const std::size_t before = steps();
  const std::size_t added = pdr_.advance(final);
  if (added > 0 && !methods_started_) start_methods();
  for (std::size_t i = before; i < steps(); ++i) method_step(i);
  return added;
}

}  // namespace headway
