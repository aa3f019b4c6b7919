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

std::vector<double> compass_heading_deg(const ImuGrid& grid, const Attitude& att) {
  const std::size_t n = grid.t_s.size();
  std::vector<double> h(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double mx = grid.mag.x[i], my = grid.mag.y[i], mz = grid.mag.z[i];
    const double ux = att.up.x[i], uy = att.up.y[i], uz = att.up.z[i];
    // east = m × up
    const double ex = my * uz - mz * uy, ey = mz * ux - mx * uz, ez = mx * uy - my * ux;
    // north = up × east
    const double ny = uz * ex - ux * ez;
    h[i] = wrap360(rad_to_deg(std::atan2(ey, ny)));
  }
  return h;
}

std::vector<double> fused_heading_deg(const std::vector<double>& compass_deg, const std::vector<double>& yaw_rate_cw_dps,
                                      double rate_hz, double weight) {
  std::vector<double> h(compass_deg.size());
  if (h.empty()) return h;
  const double dt = 1.0 / rate_hz;
  h[0] = compass_deg[0];
  for (std::size_t k = 1; k < h.size(); ++k) {
    const double predicted = h[k - 1] + yaw_rate_cw_dps[k] * dt;
    h[k] = wrap360(predicted + weight * angle_diff(compass_deg[k], predicted));
  }
  return h;
}

}  // namespace headway
