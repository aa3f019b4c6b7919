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

std::array<double, 4> quaternion_from_orientation(const OrientationSample& o) {
  // Half-angle quaternions of the three rotations, multiplied in the order of the matrix product.
  const double a = deg_to_rad(-o.yaw_deg) / 2.0, p = deg_to_rad(-o.pitch_deg) / 2.0, r = deg_to_rad(o.roll_deg) / 2.0;
  const double zw = std::cos(a), zz = std::sin(a);  // about z
  const double xw = std::cos(p), xx = std::sin(p);  // about x
  const double yw = std::cos(r), yy = std::sin(r);  // about y
  // (zw + zz k)(xw + xx i) = zw xw + zw xx i + zz xw k + zz xx j
  const double w1 = zw * xw, x1 = zw * xx, y1 = zz * xx, z1 = zz * xw;
  // (w1 + x1 i + y1 j + z1 k)(yw + yy j)
  return {w1 * yw - y1 * yy, x1 * yw - z1 * yy, w1 * yy + y1 * yw, z1 * yw + x1 * yy};
}

}  // namespace headway
