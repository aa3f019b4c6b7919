// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "headway/base/angles.hpp"
#include "headway/pdr/heading_sources.hpp"
#include "headway/io/orientation_math.hpp"

using namespace headway;

namespace {
// Device -> world (ENU) rotation for an azimuth (clockwise from north) of the device y axis,
// then pitch about the device x axis and roll about the device y axis.
Eigen::Matrix3d device_to_world(double azimuth_deg, double pitch_deg, double roll_deg) {
  const Eigen::AngleAxisd yaw(-deg_to_rad(azimuth_deg), Eigen::Vector3d::UnitZ());
  const Eigen::AngleAxisd pitch(deg_to_rad(pitch_deg), Eigen::Vector3d::UnitX());
  const Eigen::AngleAxisd roll(deg_to_rad(roll_deg), Eigen::Vector3d::UnitY());
  return (yaw * pitch * roll).toRotationMatrix();
}
}  // namespace

TEST(Compass, TiltCompensatedAzimuth) {
  const Eigen::Vector3d field_world(0.0, 20.0, -40.0);  // north and down, µT
  const Eigen::Vector3d up_world(0.0, 0.0, 1.0);
  for (double az : {0.0, 45.0, 125.0, 270.0, 359.0}) {
    for (double tilt : {0.0, 15.0, -25.0}) {
      const Eigen::Matrix3d r = device_to_world(az, tilt, 0.5 * tilt);
      const Eigen::Vector3d m = r.transpose() * field_world;
      const Eigen::Vector3d u = r.transpose() * up_world;
      ImuGrid g;
      g.t_s = {0.0};
      g.mag = {{m.x()}, {m.y()}, {m.z()}};
      Attitude a;
      a.up = {{u.x()}, {u.y()}, {u.z()}};
      const auto h = compass_heading_deg(g, a);
      EXPECT_NEAR(angle_diff(h[0], az), 0.0, 1e-9) << "azimuth " << az << " tilt " << tilt;
    }
  }
}

TEST(Orientation, QuaternionAzimuthMatchesRotation) {
  for (double az : {0.0, 30.0, 200.0}) {
    const Eigen::Quaterniond q(device_to_world(az, 10.0, -5.0));
    const auto o = orientation_from_quaternion(0.0, q.w(), q.x(), q.y(), q.z());
    EXPECT_NEAR(angle_diff(o.yaw_deg, az), 0.0, 1e-9);
  }
}

TEST(Fusion, Eq6BlendsAcrossNorthWithoutJumping) {
  // Compass says 2°, the fused heading starts at 358° and has no rotation: it must converge to
  // 2° through north, never swinging through 180°.
  std::vector<double> compass(500, 2.0);
  compass[0] = 358.0;
  const std::vector<double> rate(500, 0.0);
  const auto h = fused_heading_deg(compass, rate, 100.0, 0.05);
  for (double v : h) EXPECT_LT(std::abs(wrap180(v)), 2.0 + 1e-9);
  EXPECT_NEAR(h.back(), 2.0, 1e-6);
}

TEST(Fusion, FollowsGyroBetweenCompassFixes) {
  std::vector<double> compass(101, 0.0);
  const std::vector<double> rate(101, 90.0);  // 90°/s clockwise for 1 s
  const auto h = fused_heading_deg(compass, rate, 100.0, 0.0);
  EXPECT_NEAR(h.back(), 90.0, 1e-9);
}
