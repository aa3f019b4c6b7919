// SPDX-License-Identifier: GPL-3.0-or-later
// RKHD's filter: simulated walks of the kinds that make a heading method fail. The compass model's
// row is evaluated at the state's expected compass heading, not at the noisy reading (at the
// reading, the filter fits the reading's jitter as a slope of δ: the corridor-less walk ends 5.0°
// off where the raw compass is 1.2°). A leg 20° off its corridor keeps its own heading because each
// leg is tested against a leg at any angle, and the first assignment fits the compass's offset to
// all the legs at once (legs taken one at a time on the first, vague heading, every leg within the
// gate took its corridor and the model bent to fit the wrong one).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "headway/base/angles.hpp"
#include "headway/heading/heading_methods.hpp"
#include "headway/heading/robust_heading.hpp"

using namespace headway;

namespace {

struct Walk {
  std::vector<double> xi, sgyr, yaw, t, truth;
};

// Legs (true direction, steps), turns of 10° a step between them, a compass that reads
// ξ = truth − δ(ξ) + jitter with the model `c`, a gyro that measures every turn, 0.55 s a step.
Walk walk(const std::vector<std::pair<double, int>>& legs, const HeadingErrorCoefficients& c, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> jitter(0.0, 1.5);
  Walk w;
  double heading = legs.front().first, yaw = 0.0;
  auto step = [&](double rotation) {
    heading = wrap360(heading + rotation);
    yaw += rotation;
    double x = heading;
    for (int it = 0; it < 20; ++it) x = wrap360(heading - heading_correction_deg(c, x));
    w.xi.push_back(wrap360(x + jitter(rng)));
    w.sgyr.push_back(rotation);
    w.yaw.push_back(yaw);
    w.truth.push_back(heading);
    w.t.push_back(w.t.empty() ? 0.0 : w.t.back() + 0.55);
  };
  for (std::size_t l = 0; l < legs.size(); ++l) {
    if (l > 0) {
      const double delta = angle_diff(legs[l].first, heading);
      const int n = static_cast<int>(std::ceil(std::abs(delta) / 10.0));
      for (int k = 0; k < n; ++k) step(delta / n);
    }
    for (int k = 0; k < legs[l].second; ++k) step(0.0);
  }
  return w;
}

HeadingErrorCoefficients offset(double a_deg) {
  HeadingErrorCoefficients c;
  c.x << a_deg, 1.0, -1.0, 0.5, 0.5;
  return c;
}

double mean_abs_error(const std::vector<double>& h, const std::vector<double>& truth, std::size_t a, std::size_t b) {
  double e = 0.0;
  for (std::size_t i = a; i < b; ++i) e += std::abs(angle_diff(h[i], truth[i]));
  return e / static_cast<double>(b - a);
}

RobustHeadingOptions filter() { return {}; }

RobustHeadingResult run(const Walk& w, const std::vector<double>& d, const RobustHeadingOptions& o = filter()) {
  return run_robust_heading(w.xi, w.sgyr, d, o, w.yaw, w.t);
}

const std::vector<double> kAxes{0.0, 90.0, 180.0, 270.0};

}  // namespace

TEST(RkhdFilter, ALegTwentyDegreesOffTheCorridorsKeepsItsOwnHeading) {
  // On the corridors, then 30 steps at 110° (20° off 90°, inside the gate), then back on a corridor.
  const Walk w = walk({{0.0, 40}, {90.0, 40}, {110.0, 30}, {90.0, 30}, {180.0, 30}}, offset(6.0), 1);
  const auto r = run(w, kAxes);
  const auto paper = run_heading_methods(w.xi, w.sgyr, kAxes);
  const std::size_t a = 40 + 9 + 40 + 2 + 3, b = a + 25;  // the off-corridor leg, its turn excluded
  for (std::size_t i = a; i < b; ++i) EXPECT_FALSE(r.measured[i]) << i;
  EXPECT_GT(mean_abs_error(paper.ghd_deg, w.truth, a, b), 15.0);  // GHD snaps it onto 90°
  EXPECT_LT(mean_abs_error(r.heading_deg, w.truth, a, b), 3.0);
  EXPECT_LT(mean_abs_error(r.heading_deg, w.truth, 0, w.xi.size()), 2.0);
}

TEST(RkhdFilter, AWingRotatedAgainstTheListedDirectionsIsNotForcedOntoThem) {
  // The first half walks the listed corridors; then a wing whose corridors run 25° off them.
  const Walk w = walk({{0.0, 40}, {90.0, 40}, {180.0, 40}, {205.0, 40}, {295.0, 40}, {25.0, 40}}, offset(-5.0), 2);
  const auto r = run(w, kAxes);
  const std::size_t wing = 40 + 9 + 40 + 9 + 40 + 3 + 5;
  int matched = 0;
  for (std::size_t i = wing; i < w.xi.size(); ++i) matched += r.measured[i];
  EXPECT_EQ(matched, 0);
  // No worse there than the gyro-carried compass with the model the first half taught.
  EXPECT_LT(mean_abs_error(r.heading_deg, w.truth, wing, w.xi.size()), 3.0);
  EXPECT_LT(mean_abs_error(r.heading_deg, w.truth, 0, wing - 20), 2.0);
}

TEST(RkhdFilter, AfterAPauseWithThePhoneHandledTheHeadingRecovers) {
  // 30 s standing still with the phone in hand: the z-gyro's yaw moves 50° the walker never turned.
  Walk w = walk({{90.0, 80}}, offset(3.0), 3);
  for (std::size_t i = 40; i < w.xi.size(); ++i) {
    w.yaw[i] += 50.0;
    w.t[i] += 30.0;
  }
  const auto r = run(w, kAxes);
  for (std::size_t i = 45; i < w.xi.size(); ++i) EXPECT_LT(std::abs(angle_diff(r.heading_deg[i], 90.0)), 3.0) << i;
  for (std::size_t i = 0; i < 40; ++i) EXPECT_LT(std::abs(angle_diff(r.heading_deg[i], 90.0)), 3.0) << i;
  EXPECT_EQ(r.pauses, 1u);
}

TEST(RkhdFilter, TheSmootherUsesTheCorridorSeenAfterATurn) {
  // The walk starts on a diagonal (never matched) with a compass 12° off; a corridor comes later.
  const Walk w = walk({{45.0, 40}, {90.0, 60}, {180.0, 40}}, offset(12.0), 4);
  RobustHeadingOptions realtime = filter();
  realtime.smoother = false;
  const auto live = run(w, kAxes, realtime);
  const auto smoothed = run(w, kAxes);
  for (std::size_t i = 0; i < 40; ++i) EXPECT_FALSE(smoothed.measured[i]) << i;
  EXPECT_GT(mean_abs_error(live.heading_deg, w.truth, 0, 40), 8.0);    // real time: the compass's offset
  EXPECT_LT(mean_abs_error(smoothed.heading_deg, w.truth, 0, 40), 2.5);  // the later corridor, through the gyro
  EXPECT_LT(mean_abs_error(smoothed.heading_deg, w.truth, 0, w.xi.size()), 2.0);
}

TEST(RkhdFilter, WithoutCorridorsThatFitItIsTheGyroCarriedCompass) {
  // Every leg 45° off the listed directions: nothing is matched, the heading is the compass's
  // (offset included, which nothing can observe) carried by the gyro, with its jitter averaged.
  const Walk w = walk({{45.0, 40}, {135.0, 40}, {225.0, 40}}, offset(0.0), 5);
  const auto r = run(w, kAxes);
  int matched = 0;
  for (bool m : r.measured) matched += m;
  EXPECT_EQ(matched, 0);
  double raw = 0.0;
  for (std::size_t i = 0; i < w.xi.size(); ++i) raw += std::abs(angle_diff(w.xi[i], w.truth[i]));
  EXPECT_LT(mean_abs_error(r.heading_deg, w.truth, 0, w.xi.size()), raw / static_cast<double>(w.xi.size()));
}

TEST(RkhdFilter, AnAtriumWalkTheCorridorsDoNotDescribeKeepsTheFusedHeading) {
  // A walk across a hall at angles the listed directions do not explain (12°, 77°, 151°, 36°: the
  // first two within the gate of a corridor, but no one offset puts two legs on corridors): no leg
  // takes a corridor, and the heading is the gyro-carried compass, where the gate alone snaps legs
  // and bends the model.
  const Walk w = walk({{12.0, 30}, {77.0, 30}, {151.0, 30}, {36.0, 30}}, offset(0.0), 6);
  RobustHeadingOptions gate_only = filter();
  gate_only.corridor_share = 1.0;
  const auto r = run(w, kAxes);
  const auto g = run(w, kAxes, gate_only);
  int matched = 0, matched_gate = 0;
  for (std::size_t i = 0; i < w.xi.size(); ++i) {
    matched += r.measured[i];
    matched_gate += g.measured[i];
  }
  EXPECT_EQ(matched, 0);
  EXPECT_GT(matched_gate, 0);
  const std::size_t n = w.xi.size();
  EXPECT_LT(mean_abs_error(r.heading_deg, w.truth, 0, n), 2.0);
  EXPECT_LT(mean_abs_error(r.heading_deg, w.truth, 0, n), mean_abs_error(g.heading_deg, w.truth, 0, n));
}

TEST(RkhdFilter, AWalkOnTheCorridorsStillTakesThemAll) {
  // Every leg on a listed direction with a compass 15° off: the offset fitted to all the legs at
  // once puts each on its corridor, and the heading is the corridors'.
  const Walk w = walk({{0.0, 30}, {90.0, 30}, {180.0, 30}, {90.0, 30}}, offset(15.0), 7);
  const auto r = run(w, kAxes);
  int straight = 0, matched = 0;
  for (std::size_t i = 0; i < w.xi.size(); ++i) {
    straight += !r.turning[i];
    matched += r.measured[i];
  }
  EXPECT_GT(matched, 0.9 * straight);
  EXPECT_LT(mean_abs_error(r.heading_deg, w.truth, 0, w.xi.size()), 2.0);
}

TEST(RkhdFilter, BadInputIsRefused) {
  const std::vector<double> xi{10.0, 20.0}, s{0.0, 0.0}, t{0.0};
  EXPECT_THROW(run_robust_heading(xi, s, kAxes, filter(), {}, t), std::invalid_argument);
  RobustHeadingOptions o = filter();
  o.pause_sd_deg = -1.0;
  EXPECT_THROW(run_robust_heading(xi, s, kAxes, o), std::invalid_argument);
  o = filter();
  o.corridor_share = 1.5;
  EXPECT_THROW(run_robust_heading(xi, s, kAxes, o), std::invalid_argument);
  o = filter();
  o.leg_sd_deg = 0.0;
  EXPECT_THROW(run_robust_heading(xi, s, kAxes, o), std::invalid_argument);
}

TEST(RkhdFilter, ItEstimatesTheGyrosBiasAndTheHeadingStaysOnTheWalk) {
  // A walk along one corridor's direction but with no corridor given (the compass and the gyro
  // alone), its z-gyro reading 1°/s too far clockwise (a phone's uncalibrated bias): carried by the
  // gyro, the heading drifts 0.55° a step unless the filter learns the bias from the compass. The
  // compass errs by a constant alone: with no corridor the model's B…E are held at 0.
  Walk w = walk({{40.0, 80}, {130.0, 80}, {220.0, 80}}, HeadingErrorCoefficients{}, 11);
  const double bias_dps = 1.0;
  for (std::size_t i = 0; i < w.yaw.size(); ++i) {
    w.yaw[i] += bias_dps * w.t[i];
    w.sgyr[i] += bias_dps * 0.55;
  }
  const std::vector<double> none{85.0};  // one direction no leg is within the gate of (45° off)
  RobustHeadingOptions with = filter();
  RobustHeadingOptions without = filter();
  without.gyro_bias_prior_sd_dps = 0.0;
  const RobustHeadingResult a = run(w, none, with);
  const RobustHeadingResult b = run(w, none, without);
  ASSERT_EQ(a.gyro_bias_dps.size(), w.xi.size());
  EXPECT_NEAR(a.gyro_bias_dps[w.xi.size() / 2], bias_dps, 0.2);
  for (double v : b.gyro_bias_dps) EXPECT_EQ(v, 0.0);
  const std::size_t n = w.xi.size();
  const double err_with = mean_abs_error(a.heading_deg, w.truth, 0, n);
  const double err_without = mean_abs_error(b.heading_deg, w.truth, 0, n);
  const double err_raw = mean_abs_error(w.xi, w.truth, 0, n);
  EXPECT_LT(err_with, err_without);
  EXPECT_LT(err_with, err_raw);
}
