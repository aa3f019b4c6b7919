// SPDX-License-Identifier: GPL-3.0-or-later
// RKHD: its turn test and the behaviours it was designed for, on simulated walks; the
// walks that challenge its filter's corridor assignment are in test_rkhd_filter.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "headway/base/angles.hpp"
#include "headway/heading/heading_methods.hpp"
#include "headway/heading/robust_heading.hpp"

using namespace headway;

namespace {
HeadingErrorCoefficients compass_error() {
  HeadingErrorCoefficients c;
  c.x << 4.0, 3.0, -2.0, 1.5, 1.0;
  return c;
}
// A walk along `legs` (direction, steps), turning `turn_per_step` degrees a step between legs,
// with the compass error model and gait jitter; returns raw headings and gyro sums.
void walk(const std::vector<std::pair<double, int>>& legs, double turn_per_step, double jitter_sd, unsigned seed,
          std::vector<double>& xi, std::vector<double>& sgyr, std::vector<double>& truth) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> jitter(0.0, jitter_sd);
  const auto c = compass_error();
  double heading = legs.front().first;
  for (std::size_t l = 0; l < legs.size(); ++l) {
    if (l > 0) {
      const double delta = angle_diff(legs[l].first, heading);
      const int n = static_cast<int>(std::ceil(std::abs(delta) / turn_per_step));
      for (int k = 0; k < n; ++k) {
        const double step = delta / n;
        heading = wrap360(heading + step);
        truth.push_back(heading);
        sgyr.push_back(step);
        // the compass reads ξ with true = ξ + δ(ξ): solve by fixed-point iteration
        double x = heading;
        for (int it = 0; it < 20; ++it) x = wrap360(heading - heading_correction_deg(c, x));
        xi.push_back(wrap360(x + jitter(rng)));
      }
    }
    heading = legs[l].first;
    for (int k = 0; k < legs[l].second; ++k) {
      truth.push_back(heading);
      sgyr.push_back(jitter(rng) * 0.3);
      double x = heading;
      for (int it = 0; it < 20; ++it) x = wrap360(heading - heading_correction_deg(c, x));
      xi.push_back(wrap360(x + jitter(rng)));
    }
  }
}
}  // namespace

TEST(Rkhd, GradualTurnsOfFiveDegreesAStepAreFound) {
  std::vector<double> xi, s, truth;
  walk({{0.0, 30}, {90.0, 30}, {180.0, 30}}, 5.0, 0.5, 1, xi, s, truth);
  const auto eq7 = turning_steps(s, 10.0);
  const auto rk = robust_turning_steps(s);
  int eq7_turning = 0, rk_in_turn1 = 0, rk_straight = 0;
  for (std::size_t i = 0; i < s.size(); ++i) eq7_turning += eq7[i];
  EXPECT_EQ(eq7_turning, 0);  // the paper's eq. 7 sees no turn at all
  for (std::size_t i = 32; i < 46; ++i) rk_in_turn1 += rk[i];  // the 18 steps of the first turn
  EXPECT_GE(rk_in_turn1, 12);
  for (std::size_t i = 5; i < 26; ++i) rk_straight += !rk[i];  // the first leg stays straight
  EXPECT_EQ(rk_straight, 21);
}

TEST(Rkhd, LearnsAcrossCorridorsAndCorrectsTheCompass) {
  std::vector<double> xi, s, truth;
  walk({{0.0, 40}, {90.0, 40}, {180.0, 40}, {270.0, 40}, {0.0, 40}}, 10.0, 2.0, 2, xi, s, truth);
  const std::vector<double> d{0.0, 90.0, 180.0, 270.0};
  const auto r = run_robust_heading(xi, s, d);
  // The bias (mean signed error) of the last leg, after learning: jitter stays, bias goes.
  double raw_bias = 0, rk_bias = 0;
  for (std::size_t i = xi.size() - 40; i < xi.size(); ++i) {
    raw_bias += angle_diff(xi[i], truth[i]) / 40.0;
    rk_bias += angle_diff(r.heading_deg[i], truth[i]) / 40.0;
  }
  EXPECT_LT(raw_bias, -2.0);  // the compass reads 3° short at 0°
  EXPECT_LT(std::abs(rk_bias), 0.75);
  EXPECT_GT(r.updates, 100u);
  // With corridors at 0, 90, 180 and 270° only the model's values there are observable (sin 2ξ
  // vanishes at all four): those agree with the compass's true error.
  for (double h : d) {
    EXPECT_NEAR(heading_correction_deg(r.final_state, h), heading_correction_deg(compass_error(), h), 1.5) << h;
  }
}

TEST(Rkhd, ADiagonalCrossingIsNotConstrained) {
  std::vector<double> xi, s, truth;
  walk({{0.0, 40}, {90.0, 40}, {45.0, 30}, {90.0, 20}}, 10.0, 1.0, 3, xi, s, truth);
  const std::vector<double> d{0.0, 90.0, 180.0, 270.0};
  const auto r = run_robust_heading(xi, s, d);
  const auto paper = run_heading_methods(xi, s, d);
  // Steps 0-39 along 0°, a turn, 49-88 along 90°, a turn of 45°, then the diagonal from 94 on.
  int measured_on_diagonal = 0;
  for (std::size_t i = 96; i < 124; ++i) measured_on_diagonal += r.measured[i];
  EXPECT_EQ(measured_on_diagonal, 0);
  // GHD forces the diagonal onto a corridor; RKHD keeps its direction (about 45°).
  double ghd = 0, rk = 0;
  for (std::size_t i = 100; i < 120; ++i) {
    ghd += std::abs(angle_diff(paper.ghd_deg[i], 45.0));
    rk += std::abs(angle_diff(r.heading_deg[i], 45.0));
  }
  EXPECT_GT(ghd / 20, 30.0);
  EXPECT_LT(rk / 20, 8.0);
}

TEST(Rkhd, AtAHeadingTheModelNeverSawItsCorrectionIsUncertainAndTheGyroCarriesTheHeading) {
  std::vector<double> xi, s, truth;
  walk({{0.0, 60}, {200.0, 6}}, 50.0, 2.0, 4, xi, s, truth);  // then a turn to 200°, never walked before
  const std::vector<double> d{0.0, 90.0, 180.0, 270.0};
  RobustHeadingOptions white;  // the simulated compass errs by its model and white jitter alone
  white.compass_place_sd_deg = 0.0;
  const auto r = run_robust_heading(xi, s, d, white);
  EXPECT_LT(r.predicted_sd_deg[50], 1.0);  // learned along 0°
  EXPECT_GT(r.predicted_sd_deg.back(), 4.0 * r.predicted_sd_deg[50]);  // at 200° the model is the prior's
  // The heading there is the gyro's turn from the learned heading: near the truth, where the raw
  // compass is 10° off.
  EXPECT_GT(std::abs(angle_diff(xi.back(), truth.back())), 8.0);
  EXPECT_LT(std::abs(angle_diff(r.heading_deg.back(), truth.back())), 4.0);
}

TEST(Rkhd, TheGyroCarriesTheHeadingThroughATurnWhileTheLaggingCompassIsNoMeasurement) {
  // A right-angle turn in two steps; the phone's fused compass catches up over five steps after it
  // (as the real recordings' do), the gyro does not lag.
  std::vector<double> xi, s, truth;
  walk({{90.0, 40}, {180.0, 30}}, 45.0, 1.0, 6, xi, s, truth);
  const std::size_t turn_end = 41;
  for (std::size_t k = 0; k < 5; ++k) {
    xi[turn_end + 1 + k] = wrap360(xi[turn_end + 1 + k] - 30.0 * static_cast<double>(5 - k) / 5.0);
  }
  const std::vector<double> d{0.0, 90.0, 180.0, 270.0};
  RobustHeadingOptions white;  // the simulated compass: its lag and white jitter, no error that stays
  white.compass_place_sd_deg = 0.0;
  const auto r = run_robust_heading(xi, s, d, white);
  RobustHeadingOptions compass_only = white;
  compass_only.gyro_propagation = false;
  const auto c = run_robust_heading(xi, s, d, compass_only);
  RobustHeadingOptions unchecked = white;  // the compass a measurement even where it disagrees with the gyro
  unchecked.consistency_deg = 1e9;
  const auto u = run_robust_heading(xi, s, d, unchecked);
  const auto error_after_turn = [&](const RobustHeadingResult& x) {
    double e = 0.0;
    for (std::size_t i = turn_end + 1; i <= turn_end + 5; ++i) e += std::abs(angle_diff(x.heading_deg[i], truth[i])) / 5.0;
    return e;
  };
  EXPECT_LT(error_after_turn(r), 1.0);
  // The compass alone follows its lag (30° at the turn's end, 6° four steps on) where the legs'
  // corridors do not hold it.
  EXPECT_GT(error_after_turn(c), 4.0);
  EXPECT_GE(r.disturbed, 4u);  // the lagging steps fail the compass-against-gyro check
  EXPECT_GT(error_after_turn(u), 2.0);  // taken as measurements, they pull the heading after them
}

TEST(Rkhd, AGyroThatWentAstrayDuringAPauseIsCaughtByTheCompass) {
  // The walker stops, the phone is handled, the gyro's yaw jumps 60° that the walk never turned
  // (as the carried heading and the compass disagreed by about 60° after a 28 s pause on IPIN
  // trial 22). Without step times there is no pause rule: the compass's down-weighted updates pull
  // the heading back, within sixteen steps.
  std::vector<double> xi, s, truth;
  walk({{90.0, 80}}, 10.0, 1.0, 8, xi, s, truth);
  std::vector<double> yaw(xi.size());
  double cum = 0.0;
  for (std::size_t i = 0; i < yaw.size(); ++i) yaw[i] = (cum += s[i]) + (i >= 40 ? 60.0 : 0.0);
  const std::vector<double> d{0.0, 90.0, 180.0, 270.0};
  RobustHeadingOptions white;  // a compass with white jitter alone, as simulated
  white.compass_place_sd_deg = 0.0;
  white.corridor_sd_deg = 2.0;  // and a walk exactly on the corridor's axis
  const auto r = run_robust_heading(xi, s, d, white, yaw);
  EXPECT_LT(std::abs(angle_diff(r.heading_deg[36], 90.0)), 4.0);
  for (std::size_t i = 56; i < xi.size(); ++i) EXPECT_LT(std::abs(angle_diff(r.heading_deg[i], 90.0)), 4.0) << i;
  // With the defaults the compass also carries an error that stays for a few steps (10°), so a run of
  // its readings weighs less: the heading still comes back, more slowly (within 5° by the walk's end,
  // forty steps after the jump). Real walks have step times, and the pause rule takes such a jump.
  const auto defaults = run_robust_heading(xi, s, d, {}, yaw);
  EXPECT_LT(std::abs(angle_diff(defaults.heading_deg.back(), 90.0)), 5.0);
  EXPECT_LT(std::abs(angle_diff(defaults.heading_deg.back(), 90.0)), 0.5 * std::abs(angle_diff(defaults.heading_deg[45], 90.0)));
}

TEST(Rkhd, NisIsAboutOneWithTheFiltersOwnNoise) {
  // Legs along eight corridors drawn at random; the compass with the filter's jitter and a constant
  // model; the gyro measures each turn with the filter's noise per step; the walk exactly on the corridors.
  std::mt19937 rng(7);
  std::normal_distribution<double> jitter(0.0, 3.0), gyro_noise(0.0, 0.5);
  std::uniform_int_distribution<int> corridor(0, 7);
  const auto c = compass_error();
  std::vector<double> xi, s, yaw;
  const std::vector<double> d{0.0, 45.0, 90.0, 135.0, 180.0, 225.0, 270.0, 315.0};
  double previous = 0.0, integrated = 0.0;
  for (int leg = 0; leg < 80; ++leg) {
    const double truth = d[static_cast<std::size_t>(corridor(rng))];
    for (int k = 0; k < 25; ++k) {
      double x = truth;
      for (int it = 0; it < 20; ++it) x = wrap360(truth - heading_correction_deg(c, x));
      xi.push_back(wrap360(x - jitter(rng)));
      const double turn = leg > 0 && k == 0 ? angle_diff(truth, previous) : 0.0;
      s.push_back(turn);
      yaw.push_back(integrated += turn + gyro_noise(rng));
      previous = truth;
    }
  }
  RobustHeadingOptions o;
  o.process_sd_deg = 0.0;     // the model is constant
  o.nis_gate = 1e9;           // no down-weighting: the innovations' whole distribution
  o.consistency_deg = 1e9;    // and no disturbance detection: this tests the filter's calibration
  o.estimate_jitter = false;  // the compass's jitter is the option's 3°
  o.compass_place_sd_deg = 0.0;  // and its only noise
  o.gyro_scale_sd = 0.0;      // the gyro's noise is gyro_sd_per_step_deg alone
  o.gyro_bias_prior_sd_dps = 0.0;
  o.corridor_sd_deg = 0.0;    // the walk is exactly on the corridors
  const auto r = run_robust_heading(xi, s, d, o, yaw);
  EXPECT_GT(r.updates, 1500u);
  EXPECT_NEAR(r.nis_mean, 1.0, 0.1);
}
