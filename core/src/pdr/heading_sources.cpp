// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/pdr/heading_sources.hpp"

#include <cmath>

#include "headway/base/angles.hpp"

namespace headway {

const char* to_string(HeadingSource s) {
  switch (s) {
    case HeadingSource::device: return "device";
    case HeadingSource::compass: return "compass";
    case HeadingSource::fused: return "fused";
  }
  return "unknown";
}

std::optional<HeadingSource> parse_heading_source(const std::string& name) {
  for (auto s : {HeadingSource::device, HeadingSource::compass, HeadingSource::fused}) {
    if (name == to_string(s)) return s;
  }
  return std::nullopt;
}

double compass_heading_at(double mx, double my, double mz, double ux, double uy, double uz) {
  // east = m × up
  const double ex = my * uz - mz * uy, ey = mz * ux - mx * uz, ez = mx * uy - my * ux;
  // north = up × east
  const double ny = uz * ex - ux * ez;
  return wrap360(rad_to_deg(std::atan2(ey, ny)));
}

std::vector<double> compass_heading_deg(const ImuGrid& grid, const Attitude& att) {
  const std::size_t n = grid.t_s.size();
  std::vector<double> h(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    h[i] = compass_heading_at(grid.mag.x[i], grid.mag.y[i], grid.mag.z[i], att.up.x[i], att.up.y[i], att.up.z[i]);
  }
  return h;
}

double fused_heading_step(double previous_deg, double compass_deg, double yaw_rate_cw_dps, double dt_s, double weight) {
  const double predicted = previous_deg + yaw_rate_cw_dps * dt_s;
  return wrap360(predicted + weight * angle_diff(compass_deg, predicted));
}

std::vector<double> fused_heading_deg(const std::vector<double>& compass_deg, const std::vector<double>& yaw_rate_cw_dps,
                                      double rate_hz, double weight) {
  std::vector<double> h(compass_deg.size());
  if (h.empty()) return h;
  const double dt = 1.0 / rate_hz;
  h[0] = compass_deg[0];
  for (std::size_t k = 1; k < h.size(); ++k) h[k] = fused_heading_step(h[k - 1], compass_deg[k], yaw_rate_cw_dps[k], dt, weight);
  return h;
}

}  // namespace headway
