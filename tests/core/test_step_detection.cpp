// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "headway/pdr/pdr.hpp"
#include "headway/pdr/step_detection.hpp"

using namespace headway;

namespace {
// Standing, then `steps` gait cycles at `cadence_hz`, then standing; with white noise.
std::vector<double> gait(int steps, double cadence_hz, double amplitude, double rate_hz, double noise, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, noise);
  std::vector<double> x;
  const auto stand = static_cast<std::size_t>(3 * rate_hz);
  for (std::size_t i = 0; i < stand; ++i) x.push_back(n(rng));
  const auto walk = static_cast<std::size_t>(steps / cadence_hz * rate_hz);
  for (std::size_t i = 0; i < walk; ++i) {
    const double t = static_cast<double>(i) / rate_hz;
    // a valley at the start of each step, a peak in its middle
    x.push_back(-amplitude * std::cos(2 * std::numbers::pi * cadence_hz * t) + n(rng));
  }
  for (std::size_t i = 0; i < stand; ++i) x.push_back(n(rng));
  return x;
}
}  // namespace

TEST(StepDetection, CountsEveryStepOfAWalk) {
  for (double cadence : {1.4, 1.8, 2.2}) {
    const auto x = gait(40, cadence, 2.0, 100.0, 0.2, 7);
    const auto d = detect_steps(x, 100.0);
    EXPECT_NEAR(static_cast<double>(d.steps.size()), 40.0, 1.0) << "cadence " << cadence;
    for (const auto& s : d.steps) {
      EXPECT_LT(s.i_start, s.i_peak);
      EXPECT_LT(s.i_peak, s.i_end);
      EXPECT_NEAR(s.a_max_mps2 - s.a_min_mps2, 4.0, 0.6);
    }
  }
}

TEST(StepDetection, StandingMakesNoSteps) {
  const auto x = gait(0, 2.0, 0.0, 100.0, 0.1, 3);
  EXPECT_TRUE(detect_steps(x, 100.0).steps.empty());
}

TEST(StepDetection, ConsecutiveStepsShareValleys) {
  const auto d = detect_steps(gait(10, 2.0, 2.0, 50.0, 0.05, 1), 50.0);
  ASSERT_GE(d.steps.size(), 2u);
  for (std::size_t k = 1; k < d.steps.size(); ++k) EXPECT_EQ(d.steps[k].i_start, d.steps[k - 1].i_end);
}

TEST(StepLength, Weinberg) {
  EXPECT_DOUBLE_EQ(weinberg_length_m(3.0, -13.0, 0.5), 1.0);  // 0.5 * 16^(1/4)
  EXPECT_DOUBLE_EQ(weinberg_length_m(1.0, 2.0, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(step_length_m(StepLengthModel::weinberg, 3.0, -13.0, 0.9, 0.5), 1.0);  // the period plays no part
}

TEST(StepLength, ExcursionIsWeinbergOfAmplitudeTimesPeriodSquared) {
  // At the reference period both models agree.
  EXPECT_DOUBLE_EQ(excursion_length_m(3.0, -13.0, kReferenceStepPeriodS, 0.5), 1.0);
  // L = K·(A·(T/T₀)²)^¼: a step 1.44 times as long in time is 1.2 times as long in space.
  EXPECT_NEAR(excursion_length_m(3.0, -13.0, 1.44 * kReferenceStepPeriodS, 0.5), 1.2, 1e-12);
  EXPECT_NEAR(excursion_length_m(3.0, -13.0, 0.64 * kReferenceStepPeriodS, 0.5), 0.8, 1e-12);
  // The same length for a quarter of the amplitude at twice the period.
  EXPECT_NEAR(excursion_length_m(4.0, 0.0, 0.3, 0.4), excursion_length_m(1.0, 0.0, 0.6, 0.4), 1e-12);
  EXPECT_DOUBLE_EQ(excursion_length_m(1.0, 2.0, 0.5, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(step_length_m(StepLengthModel::excursion, 3.0, -13.0, 0.72, 0.5),
                   excursion_length_m(3.0, -13.0, 0.72, 0.5));
}

TEST(StepLength, ExcursionHoldsThePeriodToAStride) {
  // A valley-to-valley "step" of 3 s (the first after a stand) counts as the longest stride period.
  EXPECT_DOUBLE_EQ(excursion_length_m(16.0, 0.0, 3.0, 0.5), excursion_length_m(16.0, 0.0, kLongestStepPeriodS, 0.5));
  EXPECT_DOUBLE_EQ(excursion_length_m(16.0, 0.0, 0.05, 0.5), excursion_length_m(16.0, 0.0, kShortestStepPeriodS, 0.5));
  EXPECT_DOUBLE_EQ(excursion_length_m(16.0, 0.0, std::nan(""), 0.5), 1.0);
}

TEST(StepLength, ModelNames) {
  for (StepLengthModel m : {StepLengthModel::weinberg, StepLengthModel::excursion}) {
    EXPECT_EQ(parse_step_length_model(to_string(m)), m);
  }
  EXPECT_FALSE(parse_step_length_model("Weinberg").has_value());
  EXPECT_FALSE(parse_step_length_model("").has_value());
}

TEST(StepLength, ThePdrTakesTheStepsPeriod) {
  // The steps of a walk at 0.72 s a step walk 1.2 times Weinberg's length for the same K.
  Recording r;
  const double rate = 100.0, period = 0.72;
  for (int i = 0; i < static_cast<int>(20.0 * rate); ++i) {
    const double t = i / rate;
    const double a = t > 2.0 && t < 18.0 ? -1.5 * std::cos(2.0 * std::numbers::pi * (t - 2.0) / period) : 0.0;
    r.accel.push_back({t, 0.0, 0.0, 9.81 + a});
    r.gyro.push_back({t, 0.0, 0.0, 0.0});
    r.mag.push_back({t, 20.0, 0.0, -40.0});
  }
  PdrOptions excursion, weinberg;
  weinberg.step_length_model = StepLengthModel::weinberg;
  excursion.min_stride_amplitude_ratio = weinberg.min_stride_amplitude_ratio = 0.0;
  const PdrResult e = run_pdr(r, excursion), w = run_pdr(r, weinberg);
  ASSERT_EQ(e.steps.size(), w.steps.size());
  ASSERT_GE(e.steps.size(), 15u);
  for (std::size_t k = 2; k + 2 < e.steps.size(); ++k) {
    EXPECT_NEAR(e.steps[k].period_s(), period, 0.03);
    EXPECT_NEAR(e.steps[k].length_m / w.steps[k].length_m, std::sqrt(e.steps[k].period_s() / kReferenceStepPeriodS), 1e-9);
  }
}

TEST(DeadReckoning, Eq5NorthAndEast) {
  std::vector<Step> steps(3);
  for (auto& s : steps) {
    s.length_m = 1.0;
    s.integrated = true;
  }
  steps[0].integrated = false;
  const auto t = dead_reckon(steps, {90.0, 0.0, 90.0}, 10.0, 20.0);
  EXPECT_DOUBLE_EQ(t.x_m[0], 10.0);
  EXPECT_NEAR(t.y_m[1], 21.0, 1e-12);
  EXPECT_NEAR(t.x_m[2], 11.0, 1e-12);
}

TEST(StepLength, AStepWellBelowTheWalksMedianAmplitudeIsNoStride) {
  // Walking strides of amplitude 4 m/s², and three shuffles on the spot (1.5, 2.0, 2.3) at a mark:
  // with the least stride at 0.6 of the median (2.4 m/s²) the shuffles walk no distance.
  std::vector<Step> steps;
  for (double amp : {4.0, 4.2, 3.8, 1.5, 2.0, 2.3, 4.1, 3.9, 4.0, 3.6}) {
    Step s;
    s.a_max_mps2 = 0.5 * amp;
    s.a_min_mps2 = -0.5 * amp;
    s.length_m = weinberg_length_m(s.a_max_mps2, s.a_min_mps2, 0.39);
    s.integrated = true;
    steps.push_back(s);
  }
  std::vector<Step> none = steps;
  EXPECT_EQ(mark_non_strides(none, 0.0).least_mps2, 0.0);
  for (const Step& s : none) EXPECT_TRUE(s.stride());
  const double least = mark_non_strides(steps, 0.6).least_mps2;
  EXPECT_NEAR(least, 0.6 * 3.9, 1e-12);  // the median of the ten amplitudes (upper middle)
  int not_strides = 0;
  for (const Step& s : steps) {
    if (!s.stride()) {
      ++not_strides;
      EXPECT_EQ(s.length_m, 0.0);
      EXPECT_LT(s.a_max_mps2 - s.a_min_mps2, least);
    } else {
      EXPECT_GT(s.length_m, 0.5);
    }
  }
  EXPECT_EQ(not_strides, 3);
}

TEST(StepLength, AStepNearTheThresholdWalksPartOfItsLength) {
  // Strides of amplitude 4 m/s² (the median) and steps at 0.45, 0.5, 0.55, 0.6, 0.65, 0.7 and 0.75 of
  // it: with the threshold 0.6 and the ramp 0.1, they walk 0, 0, ¼, ½, ¾, all and all of their length.
  std::vector<Step> steps;
  const std::vector<double> ratios{0.45, 0.5, 0.55, 0.6, 0.65, 0.7, 0.75};
  for (int i = 0; i < 9; ++i) steps.emplace_back().a_max_mps2 = 4.0;  // a_min 0: the amplitude is a_max
  for (double r : ratios) steps.emplace_back().a_max_mps2 = 4.0 * r;
  for (Step& s : steps) {
    s.length_m = 0.7;
    s.integrated = true;
  }
  const StrideThreshold t = mark_non_strides(steps, 0.6, 0.1);
  EXPECT_NEAR(t.least_mps2, 2.4, 1e-12);
  EXPECT_NEAR(t.ramp_mps2, 0.4, 1e-12);
  const std::vector<double> want{0.0, 0.0, 0.25, 0.5, 0.75, 1.0, 1.0};
  for (std::size_t k = 0; k < want.size(); ++k) {
    const Step& s = steps[9 + k];
    EXPECT_NEAR(s.stride_weight, want[k], 1e-9) << ratios[k];
    EXPECT_NEAR(s.length_m, 0.7 * want[k], 1e-9) << ratios[k];
    EXPECT_EQ(s.stride(), want[k] > 0.0);
  }
  for (std::size_t k = 0; k < 9; ++k) EXPECT_EQ(steps[k].length_m, 0.7);
  // The ramp moves the length continuously with the threshold: no jump at any step's ratio.
  double last = -1.0;
  for (double ratio = 0.40; ratio <= 0.80; ratio += 0.005) {
    std::vector<Step> copy = steps;
    mark_non_strides(copy, ratio, 0.1);
    double total = 0.0;
    for (const Step& s : copy) total += s.length_m;
    if (last >= 0.0) {
      EXPECT_LT(std::abs(total - last), 0.7 * 0.05 * 7 + 1e-9) << ratio;
    }
    last = total;
  }
}

TEST(StepLength, TheMedianIsTheWalksStepsAfterTheStart) {
  // Handling before the start (many weak "steps") must not lower the walk's median.
  std::vector<Step> steps;
  for (int i = 0; i < 30; ++i) {
    Step s;
    const bool walking = i >= 20;
    s.a_max_mps2 = walking ? 2.0 : 0.6;
    s.a_min_mps2 = walking ? -2.0 : -0.6;
    s.length_m = 0.5;
    s.integrated = walking;
    steps.push_back(s);
  }
  EXPECT_NEAR(mark_non_strides(steps, 0.6).least_mps2, 0.6 * 4.0, 1e-12);
  for (int i = 0; i < 30; ++i) EXPECT_EQ(steps[static_cast<std::size_t>(i)].stride(), i >= 20);
}
