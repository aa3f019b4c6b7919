// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>

#include "headway/pdr/signal.hpp"

using namespace headway;

namespace {
std::vector<double> sine(double freq_hz, double rate_hz, std::size_t n) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = std::sin(2 * std::numbers::pi * freq_hz * static_cast<double>(i) / rate_hz);
  return x;
}
double rms(const std::vector<double>& x, std::size_t skip) {
  double s = 0;
  for (std::size_t i = skip; i + skip < x.size(); ++i) s += x[i] * x[i];
  return std::sqrt(s / static_cast<double>(x.size() - 2 * skip));
}
}  // namespace

TEST(Fir, UnitDcGainAndOddLength) {
  const auto h = design_lowpass_fir(3.0, 100.0, 100);
  EXPECT_EQ(h.size() % 2, 1u);
  EXPECT_NEAR(std::accumulate(h.begin(), h.end(), 0.0), 1.0, 1e-12);
}

TEST(Fir, PassesGaitBandAndStopsJitter) {
  const auto h = design_lowpass_fir(3.0, 100.0, 101);
  const auto pass = filter_centred(sine(1.0, 100.0, 2000), h);
  const auto stop = filter_centred(sine(10.0, 100.0, 2000), h);
  EXPECT_NEAR(rms(pass, 100), std::sqrt(0.5), 0.05 * std::sqrt(0.5));
  EXPECT_LT(rms(stop, 100), 0.01 * std::sqrt(0.5));  // at least 40 dB down
}

TEST(Fir, CentredFilterHasNoDelay) {
  const auto h = design_lowpass_fir(3.0, 100.0, 101);
  const auto x = sine(1.0, 100.0, 1000);
  const auto y = filter_centred(x, h);
  // The peak of the first full period stays at sample 25 (1 Hz at 100 Hz).
  const auto it = std::max_element(y.begin() + 110, y.begin() + 200);
  EXPECT_EQ(std::distance(y.begin(), it), 125);
}

TEST(MovingAverage, Centred) {
  const std::vector<double> x{0, 0, 3, 0, 0};
  const auto y = moving_average(x, 3);
  EXPECT_DOUBLE_EQ(y[1], 1.0);
  EXPECT_DOUBLE_EQ(y[2], 1.0);
  EXPECT_DOUBLE_EQ(y[0], 0.0);
}

TEST(Interpolation, Vec3AndYawAcrossNorth) {
  const std::vector<Vec3Sample> s{{0.0, 0, 0, 0}, {1.0, 2, 4, 6}};
  const std::vector<double> t{-1.0, 0.5, 2.0};
  const auto v = interpolate_vec3(s, t);
  EXPECT_DOUBLE_EQ(v.x[0], 0.0);
  EXPECT_DOUBLE_EQ(v.y[1], 2.0);
  EXPECT_DOUBLE_EQ(v.z[2], 6.0);
  const std::vector<OrientationSample> o{{0.0, 350.0, 0, 0}, {1.0, 10.0, 0, 0}};
  const auto yaw = interpolate_yaw_deg(o, t);
  EXPECT_NEAR(yaw[1], 0.0, 1e-9);
}
