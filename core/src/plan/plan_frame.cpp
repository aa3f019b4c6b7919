// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/plan/plan_frame.hpp"

#include <cmath>

#include "headway/base/angles.hpp"

namespace headway {

void move_to_plan_frame(double up_azimuth_deg, Recording& rec, PdrResult& pdr) {
  if (up_azimuth_deg == 0.0) return;
  for (Step& s : pdr.steps) s.heading_raw_deg = wrap360(s.heading_raw_deg - up_azimuth_deg);
  for (double& h : pdr.series.heading_deg) h = wrap360(h - up_azimuth_deg);
  if (rec.truth_frame != TruthFrame::geodetic) return;
  // A world vector of azimuth α has azimuth α − θ in the plan: rotate (e, n) by θ counter-clockwise.
  const double c = std::cos(deg_to_rad(up_azimuth_deg)), s = std::sin(deg_to_rad(up_azimuth_deg));
  for (TruthPoint& p : rec.truth) {
    const double e = p.x_m, n = p.y_m;
    p.x_m = e * c - n * s;
    p.y_m = e * s + n * c;
  }
}

}  // namespace headway
