// SPDX-License-Identifier: GPL-3.0-or-later
// A live walk so far as an Analysis (LiveAnalysis::snapshot), for the windows that draw one.
#include <cmath>

#include "headway/live/live_analysis.hpp"
#include "headway/metrics/metrics.hpp"
#include "headway/pipeline/method_registry.hpp"
#include "headway/pipeline/mpf_walls.hpp"

namespace headway {

namespace {
void fill(MethodResult& out, const std::vector<double>& heading, const Track& track, const Analysis& a) {
  out.heading_deg = heading;
  out.track = track;
  if (!track.x_m.empty()) {
    out.end_to_start_m = std::hypot(track.x_m.back() - a.pdr().start_x_m, track.y_m.back() - a.pdr().start_y_m);
  }
  if (a.methods) out.segment_heading_errors = segment_heading_errors(*a.methods, heading);
}
}  // namespace

Analysis LiveAnalysis::snapshot() const {
  Analysis a;
  auto rec = std::make_shared<Recording>();
  rec->source_path = source_;
  a.recording_data = std::move(rec);
  a.pdr_data = std::make_shared<const PdrResult>(pdr());
  a.raw_track = raw_;
  a.directions_deg = directions_;
  a.up_azimuth_deg = o_.plan ? o_.plan->up_azimuth_deg : 0.0;
  a.pdr_options = o_.pdr;
  a.method_options = o_.methods;
  a.robust_options = o_.robust;
  a.mpf_options = o_.mpf;
  a.warnings = warnings();
  a.mpf_why_not = mpf_why_not_;
  if (!paper_) return a;
  a.methods = paper_->result();
  a.robust = rkhd_->result();
  for (Method m : {Method::ohd, Method::ghd, Method::lhd, Method::khd, Method::rkhd}) {
    fill(a.*method_info(m).result, heading_deg(m), track(m), a);
  }
  if (!mpf_) return a;
  MapMatchingResult r;
  r.x_m = r.filtered_x_m = track(Method::mpf).x_m;
  r.y_m = r.filtered_y_m = track(Method::mpf).y_m;
  r.heading_deg = mpf_raw_heading_deg_;
  r.steps = mpf_info_;
  for (const MapMatchingStepInfo& k : mpf_info_) {
    if (k.recovery > 0 && k.recovery <= 3) ++r.recovered_steps;
    else if (k.recovery > 3) ++r.walls_ignored_steps;
  }
  a.map_matching = std::move(r);
  a.walls = walls_->index;
  a.wall_grid = walls_->grid;
  a.walls_source = walls_->source;
  a.walls_file = walls_->file;
  a.built_walls = walls_;
  fill(a.mpf, mpf_heading_, track(Method::mpf), a);
  return a;
}

}  // namespace headway
