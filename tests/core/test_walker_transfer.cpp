// SPDX-License-Identifier: GPL-3.0-or-later
// Step length calibrated on another walk: the straight-leg fit and the
// transfer from the other groups' walks of the same walker.
#include <gtest/gtest.h>

#include <cmath>

#include "headway/evaluation/walker_transfer.hpp"

using namespace headway;

namespace {

// Truth points every 10 s along `legs` (bearing, metres); per leg, `n` steps of `step_m` at the
// leg's bearing (the gyro's yaw), or, for an out-and-back leg (bearing < 0), half out and half back.
struct Walk {
  Recording rec;
  PdrResult pdr;
};
Walk walk(const std::vector<std::pair<double, double>>& legs, double step_m, int n) {
  Walk w;
  double x = 0.0, y = 0.0, t = 0.0;
  w.rec.truth.push_back({t, x, y, {}, {}, {}});
  for (const auto& [bearing, length_m] : legs) {
    for (int k = 0; k < n; ++k) {
      Step s;
      s.t_s = t + 10.0 * (k + 1) / (n + 1);
      s.length_m = step_m;
      s.integrated = true;
      s.gyro_yaw_deg = bearing >= 0.0 ? bearing : (k < n / 2 ? 0.0 : 180.0);
      w.pdr.steps.push_back(s);
    }
    t += 10.0;
    if (bearing >= 0.0) {
      x += length_m * std::sin(bearing * M_PI / 180.0);
      y += length_m * std::cos(bearing * M_PI / 180.0);
    }
    w.rec.truth.push_back({t, x, y, {}, {}, {}});
  }
  return w;
}

}  // namespace

TEST(WalkerTransfer, TheFitScalesKByTheStraightLegsTruthOverPdr) {
  // 12 steps of 0.5 m a leg where the truth walked 7.2 m: K 0.39 should have been 0.39 · 1.2.
  const Walk w = walk({{0.0, 7.2}, {90.0, 7.2}, {180.0, 7.2}}, 0.5, 12);
  const auto fit = fit_step_k_on_straight_legs(w.rec, w.pdr, 0.39);
  ASSERT_TRUE(fit);
  EXPECT_EQ(fit->legs, 3u);
  EXPECT_NEAR(fit->step_k, 0.39 * 1.2, 1e-9);
  EXPECT_NEAR(fit->truth_m, 21.6, 1e-9);
}

TEST(WalkerTransfer, AnOutAndBackLegIsNotFitted) {
  // The second leg goes 3 m out and back between two marks 0 m apart: its 6 m are not the truth's.
  const Walk w = walk({{0.0, 7.2}, {-1.0, 0.0}, {90.0, 7.2}}, 0.5, 12);
  const auto fit = fit_step_k_on_straight_legs(w.rec, w.pdr, 0.39);
  ASSERT_TRUE(fit);
  EXPECT_EQ(fit->legs, 2u);
  EXPECT_NEAR(fit->step_k, 0.39 * 1.2, 1e-9);
}

TEST(WalkerTransfer, TooLittleStraightTruthGivesNoFit) {
  const Walk w = walk({{0.0, 4.0}, {90.0, 4.0}}, 0.5, 8);  // 8 m < 10 m
  EXPECT_FALSE(fit_step_k_on_straight_legs(w.rec, w.pdr, 0.39));
}

TEST(WalkerTransfer, KComesFromTheSameWalkersOtherGroupsOnly) {
  std::vector<WalkEntry> walks(5);
  const char* dataset[] = {"a", "a", "a", "a", "b"};
  const char* group[] = {"g1", "g1", "g2", "g3", "g4"};
  std::vector<std::optional<StraightLegFit>> fits(5);
  const double k[] = {0.40, 0.41, 0.44, 0.46, 0.30};
  for (std::size_t i = 0; i < 5; ++i) {
    walks[i].dataset = dataset[i];
    walks[i].group = group[i];
    fits[i] = StraightLegFit{k[i], 3, 20.0, 20.0};
  }
  fits[3].reset();  // g3's walk could not be fitted
  const auto t = step_k_from_other_walks(walks, fits, "dataset", "group");
  // g1's walks: only g2's (g3 has no fit); g2's: g1's two (median 0.405); b's: none of its own walker.
  ASSERT_TRUE(t[0].step_k);
  EXPECT_DOUBLE_EQ(*t[0].step_k, 0.44);
  EXPECT_EQ(t[0].from_walks, 1u);
  ASSERT_TRUE(t[2].step_k);
  EXPECT_DOUBLE_EQ(*t[2].step_k, 0.405);
  ASSERT_TRUE(t[3].step_k);
  EXPECT_NEAR(*t[3].step_k, 0.41, 1e-12);  // median of 0.40, 0.41, 0.44
  EXPECT_FALSE(t[4].step_k);
  EXPECT_EQ(t[4].from_walks, 0u);
}
