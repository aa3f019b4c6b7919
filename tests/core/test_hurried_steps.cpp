// SPDX-License-Identifier: GPL-3.0-or-later
// The period rule of the PDR chain (mark_hurried_steps, kDefaultMinStridePeriodRatio): feet hurried
// while turning on the spot are no strides; a walker who changes pace keeps every stride.
#include <gtest/gtest.h>

#include <vector>

#include "headway/pdr/pdr.hpp"

using namespace headway;

namespace {
// Consecutive steps (each starts at the previous one's closing valley) of the given periods.
std::vector<Step> steps_of(const std::vector<double>& period_s) {
  std::vector<Step> steps;
  double t = 10.0;
  for (double p : period_s) {
    Step s;
    s.t_start_s = t;
    s.t_s = t + p;
    s.t_peak_s = t + 0.5 * p;
    s.a_max_mps2 = 2.0;
    s.a_min_mps2 = -2.0;
    s.length_m = 0.6;
    s.integrated = true;
    steps.push_back(s);
    t += p;
  }
  return steps;
}

double walked_m(const std::vector<Step>& steps) {
  double total = 0.0;
  for (const Step& s : steps) total += s.length_m;
  return total;
}
}  // namespace

TEST(HurriedSteps, AShuffleAtAMarkWalksNoDistance) {
  // 20 strides of 0.63 s, then what IPIN trial 27 rep. 4's walker did turning round at a mark
  // (0.38, 0.36, 0.70, 0.36, 0.66 s), then 20 strides again.
  std::vector<double> periods(20, 0.63);
  const std::vector<double> shuffle{0.38, 0.36, 0.70, 0.36, 0.66};
  periods.insert(periods.end(), shuffle.begin(), shuffle.end());
  periods.insert(periods.end(), 20, 0.63);
  std::vector<Step> steps = steps_of(periods);
  const double least = mark_hurried_steps(steps, 0.7);
  EXPECT_NEAR(least, 0.7 * 0.63, 1e-12);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const bool in_shuffle = i >= 19 && i < 24;  // the stride before the first hurried step, and the shuffle but its last
    EXPECT_EQ(steps[i].hurried, in_shuffle) << i;
    EXPECT_EQ(steps[i].stride(), !in_shuffle) << i;
    EXPECT_EQ(steps[i].length_m, in_shuffle ? 0.0 : 0.6) << i;
    EXPECT_NEAR(steps[i].least_stride_period_s, 0.7 * 0.63, 1e-12) << i;
  }
  // The 0.70 s step is no stride though its own period is a stride's: the next one is hurried.
  EXPECT_FALSE(steps[22].stride());
  EXPECT_TRUE(steps[24].stride());  // 0.66 s, followed by a stride: a stride
}

TEST(HurriedSteps, AWalkerWhoChangesPaceKeepsEveryStride) {
  // 80 strides at 0.65 s, then 80 at 0.42 s (a brisk walk: 0.65 of the slow period, under the
  // threshold of a median over the whole walk).
  std::vector<double> periods(80, 0.65);
  periods.insert(periods.end(), 80, 0.42);
  std::vector<Step> steps = steps_of(periods);
  std::vector<Step> whole = steps;
  mark_hurried_steps(steps, 0.7);
  EXPECT_NEAR(walked_m(steps), 160 * 0.6, 1e-9);
  for (const Step& s : steps) EXPECT_FALSE(s.hurried);
  // Held against the whole walk's median (0.65 s), the brisk half would walk nothing: what the
  // window of strides around each step is for.
  mark_hurried_steps(whole, 0.7, 1000);
  EXPECT_LT(walked_m(whole), 90 * 0.6);
}

TEST(HurriedSteps, OffAtZeroAndBlindToStepsThatAreNoStrides) {
  std::vector<Step> steps = steps_of(std::vector<double>(30, 0.6));
  steps[10].t_s = steps[11].t_start_s = steps[10].t_start_s + 0.3;  // one hurried step
  std::vector<Step> off = steps;
  EXPECT_EQ(mark_hurried_steps(off, 0.0), 0.0);
  for (const Step& s : off) {
    EXPECT_TRUE(s.stride());
    EXPECT_EQ(s.least_stride_period_s, 0.0);
  }
  // Steps the amplitude rule already took out (short, weak sways) do not lower the median period.
  std::vector<Step> with_sways = steps;
  for (int k = 0; k < 40; ++k) {
    Step sway = with_sways.back();
    sway.t_start_s = sway.t_s;
    sway.t_s += 0.36;
    sway.stride_weight = 0.0;
    sway.length_m = 0.0;
    with_sways.push_back(sway);
  }
  mark_hurried_steps(with_sways, 0.7);
  EXPECT_NEAR(with_sways[0].least_stride_period_s, 0.7 * 0.6, 1e-12);
  EXPECT_TRUE(with_sways[10].hurried);
  EXPECT_TRUE(with_sways[9].hurried);  // followed directly by the hurried one
  EXPECT_FALSE(with_sways[11].hurried);
  EXPECT_FALSE(with_sways.back().hurried);  // too weak for a stride already: explained by its amplitude
}
