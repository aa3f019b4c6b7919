// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "headway/base/angles.hpp"

using namespace headway;

TEST(Angles, Wrap360FoldsIntoHalfOpenRange) {
  EXPECT_DOUBLE_EQ(wrap360(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrap360(360.0), 0.0);
  EXPECT_DOUBLE_EQ(wrap360(-90.0), 270.0);
  EXPECT_DOUBLE_EQ(wrap360(725.0), 5.0);
  EXPECT_LT(wrap360(-1e-17), 360.0);  // rounding must not produce 360
  EXPECT_GE(wrap360(-1e-17), 0.0);
}

TEST(Angles, Wrap180FoldsIntoHalfOpenRangeKeepingPlus180) {
  EXPECT_DOUBLE_EQ(wrap180(180.0), 180.0);
  EXPECT_DOUBLE_EQ(wrap180(-180.0), 180.0);
  EXPECT_DOUBLE_EQ(wrap180(190.0), -170.0);
  EXPECT_DOUBLE_EQ(wrap180(-190.0), 170.0);
  EXPECT_DOUBLE_EQ(wrap180(359.0), -1.0);
}

TEST(Angles, DifferenceAcrossNorth) {
  EXPECT_DOUBLE_EQ(angle_diff(1.0, 359.0), 2.0);
  EXPECT_DOUBLE_EQ(angle_diff(359.0, 1.0), -2.0);
}

TEST(Angles, CircularMeanAcrossNorthIsNorth) {
  const std::vector<double> a{359.0, 1.0};
  EXPECT_NEAR(wrap180(circular_mean(a)), 0.0, 1e-12);
  const std::vector<double> b{350.0, 10.0, 0.0};
  EXPECT_NEAR(wrap180(circular_mean(b)), 0.0, 1e-12);
  const std::vector<double> c{80.0, 100.0};
  EXPECT_NEAR(circular_mean(c), 90.0, 1e-12);
}

TEST(Angles, CircularMeanUndefinedIsNan) {
  EXPECT_TRUE(std::isnan(circular_mean(std::vector<double>{})));
  EXPECT_TRUE(std::isnan(circular_mean(std::vector<double>{0.0, 180.0})));
}

TEST(Angles, WeightedCircularMean) {
  const std::vector<double> a{0.0, 90.0}, w{3.0, 1.0};
  EXPECT_NEAR(circular_mean(a, w), std::atan2(1.0, 3.0) * kDegPerRad, 1e-12);
}

TEST(Angles, InterpolateAzimuthTakesShorterArc) {
  EXPECT_NEAR(interpolate_azimuth(350.0, 10.0, 0.5), 0.0, 1e-12);
  EXPECT_NEAR(interpolate_azimuth(10.0, 350.0, 0.25), 5.0, 1e-12);
}
