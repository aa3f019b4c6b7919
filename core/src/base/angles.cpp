// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/base/angles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace headway {

double wrap360(double angle_deg) {
  double r = std::fmod(angle_deg, 360.0);
  if (r < 0.0) r += 360.0;
  // fmod of a tiny negative number plus 360 can round to exactly 360.
  if (r >= 360.0) r -= 360.0;
  return r;
}

double wrap180(double angle_deg) {
  double r = wrap360(angle_deg);  // [0, 360)
  if (r > 180.0) r -= 360.0;      // (-180, 180]
  return r;
}

namespace {
double mean_from_sums(double s, double c) {
  // Vectors cancelling out (to rounding) leave no meaningful direction.
  if (std::hypot(s, c) < 1e-12) return std::numeric_limits<double>::quiet_NaN();
  return wrap360(rad_to_deg(std::atan2(s, c)));
}
}  // namespace

double circular_mean(std::span<const double> angles_deg) {
  double s = 0.0, c = 0.0;
  for (double a : angles_deg) {
    s += std::sin(deg_to_rad(a));
    c += std::cos(deg_to_rad(a));
  }
  if (angles_deg.empty()) return std::numeric_limits<double>::quiet_NaN();
  return mean_from_sums(s / static_cast<double>(angles_deg.size()),
                        c / static_cast<double>(angles_deg.size()));
}

double circular_mean(std::span<const double> angles_deg, std::span<const double> weights) {
  double s = 0.0, c = 0.0, w_sum = 0.0;
  const std::size_t n = std::min(angles_deg.size(), weights.size());
  for (std::size_t i = 0; i < n; ++i) {
    s += weights[i] * std::sin(deg_to_rad(angles_deg[i]));
    c += weights[i] * std::cos(deg_to_rad(angles_deg[i]));
    w_sum += weights[i];
  }
  if (w_sum <= 0.0) return std::numeric_limits<double>::quiet_NaN();
  return mean_from_sums(s / w_sum, c / w_sum);
}

double interpolate_azimuth(double a_deg, double b_deg, double f) {
  return wrap360(a_deg + f * angle_diff(b_deg, a_deg));
}

}  // namespace headway
