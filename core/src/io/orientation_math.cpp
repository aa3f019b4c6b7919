// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/io/orientation_math.hpp"

#include <algorithm>
#include <cmath>

#include "headway/base/angles.hpp"

namespace headway {

OrientationSample orientation_from_quaternion(double t_s, double w, double x, double y, double z) {
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  if (n > 0.0) {
    w /= n; x /= n; y /= n; z /= n;
  }
  // Rotation matrix device -> world (ENU), row-major r[row][col].
  const double r01 = 2.0 * (x * y - z * w);
  const double r11 = 1.0 - 2.0 * (x * x + z * z);
  const double r20 = 2.0 * (x * z - y * w);
  const double r21 = 2.0 * (y * z + x * w);
  const double r22 = 1.0 - 2.0 * (x * x + y * y);
  OrientationSample o;
  o.t_s = t_s;
  o.yaw_deg = wrap360(rad_to_deg(std::atan2(r01, r11)));
  o.pitch_deg = rad_to_deg(std::asin(std::clamp(-r21, -1.0, 1.0)));
  o.roll_deg = rad_to_deg(std::atan2(-r20, r22));
  return o;
}

}  // namespace headway
