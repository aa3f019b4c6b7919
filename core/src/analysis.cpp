#include "headway/analysis.hpp"

#include "headway/plan_frame.hpp"

namespace headway {

const char* to_string(Method m) {
  switch (m) {
    case Method::ohd: return "ohd";
    case Method::ghd: return "ghd";
    case Method::lhd: return "lhd";
    case Method::khd: return "khd";
  }
  return "unknown";
}

const MethodResult& Analysis::result(Method m) const {
  switch (m) {
    case Method::ohd: return ohd;
    case Method::ghd: return ghd;
    case Method::lhd: return lhd;
    case Method::khd: return khd;
  }
  return ohd;
}

namespace {
void fill(MethodResult& out, const std::vector<double>& heading, const Analysis& a) {
  out.heading_deg = heading;
  out.track = dead_reckon(a.pdr.steps, heading, a.pdr.start_x_m, a.pdr.start_y_m);
  if (!a.recording.truth.empty()) {
    out.position_errors_m = position_errors_m(timed_track(a.pdr, out.track), a.recording.truth);
    out.position_error_m = error_stats(out.position_errors_m);
  }
  out.segment_heading_errors = segment_heading_errors(*a.methods, heading);
}
}  // namespace

Analysis analyse(Recording recording, const AnalysisOptions& o) {
  Analysis a;
  a.recording = std::move(recording);
  a.pdr = run_pdr(a.recording, o.pdr);
  if (o.plan) {
    move_to_plan_frame(o.plan->up_azimuth_deg, a.recording, a.pdr);
    a.up_azimuth_deg = o.plan->up_azimuth_deg;
  }
  std::vector<double> raw(a.pdr.steps.size()), sgyr(a.pdr.steps.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    raw[i] = a.pdr.steps[i].heading_raw_deg;
    sgyr[i] = a.pdr.steps[i].gyro_z_sum_deg;
  }
  a.raw_track = dead_reckon(a.pdr.steps, raw, a.pdr.start_x_m, a.pdr.start_y_m);
  if (o.directions_deg) a.directions_deg = *o.directions_deg;
  else if (o.plan) a.directions_deg = plan_directions_deg(*o.plan);
  if (a.directions_deg.empty()) return a;
  a.methods = run_heading_methods(raw, sgyr, a.directions_deg, o.methods);
  fill(a.ohd, a.methods->ohd_deg, a);
  fill(a.ghd, a.methods->ghd_deg, a);
  fill(a.lhd, a.methods->lhd_deg, a);
  fill(a.khd, a.methods->khd_deg, a);
  return a;
}

}  // namespace headway
