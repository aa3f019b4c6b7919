// SPDX-License-Identifier: GPL-3.0-or-later
// Angles as they are written: rounded first, wrapped after (wrapped first, 359.99996 would be written 360.0000).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "headway/base/angles.hpp"
#include "headway/io/file_output.hpp"

using namespace headway;

TEST(OutputAngles, AnAzimuthJustUnder360IsWrittenZero) {
  EXPECT_EQ(format_azimuth(359.99996, 4), "0.0000");
  EXPECT_EQ(format_azimuth(359.99995, 4), "0.0000");
  EXPECT_EQ(format_azimuth(359.99994, 4), "359.9999");
  EXPECT_EQ(format_azimuth(359.96, 1), "0.0");
  EXPECT_EQ(format_azimuth(359.94, 1), "359.9");
  EXPECT_EQ(format_azimuth(359.5, 0), "0");
  // format_fixed alone is what wrote 360.0000:
  EXPECT_EQ(format_fixed(359.99996, 4), "360.0000");
}

TEST(OutputAngles, AzimuthsOutsideTheRangeAndTinyNegativesWrap) {
  EXPECT_EQ(format_azimuth(-0.00001, 4), "0.0000");  // not -0.0000, not 360.0000
  EXPECT_EQ(format_azimuth(-1e-17, 4), "0.0000");
  EXPECT_EQ(format_azimuth(-90.0, 2), "270.00");
  EXPECT_EQ(format_azimuth(720.00004, 4), "0.0000");
  EXPECT_EQ(format_azimuth(0.00004, 4), "0.0000");
  EXPECT_EQ(format_azimuth(123.45678, 2), "123.46");
  EXPECT_EQ(format_azimuth(std::numeric_limits<double>::quiet_NaN(), 4), "");
}

TEST(OutputAngles, EveryRoundedAzimuthIsInTheHalfOpenRange) {
  for (int decimals = 0; decimals <= 9; ++decimals) {
    for (double a = -720.0; a <= 720.0; a += 0.0137) {
      for (double v : {a, 360.0 - std::pow(10.0, -decimals) * 0.4, std::nextafter(360.0, 0.0), -std::pow(10.0, -decimals) * 0.4}) {
        const double r = azimuth_for_output(v, decimals);
        ASSERT_GE(r, 0.0) << v << " " << decimals;
        ASSERT_LT(r, 360.0) << v << " " << decimals;
        ASSERT_FALSE(std::signbit(r)) << v << " " << decimals;
        ASSERT_NE(format_azimuth(v, decimals).rfind("360", 0), 0u) << v << " " << decimals;
      }
    }
  }
}

TEST(OutputAngles, AnAngleDifferenceIsWrittenInTheHalfOpenRangeAbove180) {
  EXPECT_EQ(format_angle_diff(-179.99996, 4), "180.0000");
  EXPECT_EQ(format_angle_diff(180.00004, 4), "180.0000");
  EXPECT_EQ(format_angle_diff(-180.0, 1), "180.0");
  EXPECT_EQ(format_angle_diff(-0.00001, 4), "0.0000");
  EXPECT_EQ(format_angle_diff(-12.345, 1), "-12.3");
  EXPECT_EQ(format_angle_diff(190.0, 0), "-170");
  for (double a = -540.0; a <= 540.0; a += 0.0071) {
    const double r = angle_diff_for_output(a, 2);
    ASSERT_GT(r, -180.0) << a;
    ASSERT_LE(r, 180.0) << a;
  }
}
