// SPDX-License-Identifier: GPL-3.0-or-later
// explain_step reads the analysis back, step by step, as the teaching panel shows it: each figure
// it reports must be the one the chain computed, and the Kalman update it shows must be the
// paper's update (P shrinks, the gain is P hᵀ / S, the coefficients chain from update to update).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "headway/base/angles.hpp"
#include "headway/heading/heading_error_model.hpp"
#include "headway/io/read_recording.hpp"
#include "headway/simulation/simulator.hpp"
#include "headway/teaching/step_explanation.hpp"

namespace headway {
namespace {

Analysis simulated_analysis(const std::string& scenario) {
  const SimResult sim = simulate_walk(scenario_by_name(scenario));
  AnalysisOptions o;
  o.plan = sim.plan;
  return analyse(read_ipin_log(sim.ipin_log, scenario + ".txt"), o);
}

TEST(StepExplanation, ReportsTheStepsDetectionAndLength) {
  const Analysis a = simulated_analysis("rectangle-3rd-floor");
  ASSERT_GT(a.pdr().steps.size(), 50u);
  for (std::size_t i = 0; i < a.pdr().steps.size(); i += 7) {
    const StepExplanation e = explain_step(a, i);
    const Step& s = a.pdr().steps[i];
    EXPECT_EQ(e.step, i);
    EXPECT_DOUBLE_EQ(e.detection.length_m, s.length_m);
    ASSERT_EQ(e.detection.step_length_model, StepLengthModel::excursion);
    EXPECT_DOUBLE_EQ(e.detection.period_s, s.t_s - s.t_start_s);
    if (s.stride()) {  // K · ((amax − amin) · (T/T₀)²)^¼
      const double t = std::clamp(s.t_s - s.t_start_s, kShortestStepPeriodS, kLongestStepPeriodS) / kReferenceStepPeriodS;
      EXPECT_NEAR(e.detection.model_length_m, e.detection.step_k * std::pow((s.a_max_mps2 - s.a_min_mps2) * t * t, 0.25), 1e-12);
      EXPECT_NEAR(e.detection.length_m, e.detection.model_length_m * s.stride_weight, 1e-12);  // near the threshold, part of it
    }
    EXPECT_EQ(e.detection.stride_weight, s.stride_weight);
    const auto& t = a.pdr().series.t_s;
    EXPECT_LE(t[e.detection.window_first], s.t_start_s);  // the window shows the whole step
    EXPECT_GE(t[e.detection.window_last], s.t_s);
    EXPECT_LT(e.detection.t_start_s, e.detection.t_peak_s);
    EXPECT_LT(e.detection.t_peak_s, e.detection.t_end_s);
  }
}

TEST(StepExplanation, TurnTestIsEquationSeven) {
  const Analysis a = simulated_analysis("rectangle-3rd-floor");
  int turning = 0;
  for (std::size_t i = 0; i < a.pdr().steps.size(); ++i) {
    const StepExplanation e = explain_step(a, i);
    ASSERT_TRUE(e.turn);
    EXPECT_EQ(e.turn->turning, e.turn->above_threshold && e.turn->same_sign) << "step " << i;
    EXPECT_EQ(e.turn->turning, static_cast<bool>(a.methods->turning[i]));
    EXPECT_EQ(e.segment.has_value(), !e.turn->turning);
    turning += e.turn->turning ? 1 : 0;
  }
  EXPECT_GT(turning, 3);  // the rectangle has corners
}

TEST(StepExplanation, KalmanUpdatesShrinkPAndChainTheCoefficients) {
  const Analysis a = simulated_analysis("rectangle-3rd-floor");
  const KalmanTraceRow* previous = nullptr;
  int updates = 0;
  for (const KalmanTraceRow& row : a.methods->kf_trace) {
    const StepExplanation e = explain_step(a, row.step);
    ASSERT_TRUE(e.kalman_update);
    ASSERT_TRUE(e.segment);
    EXPECT_TRUE(e.segment->fitted);
    EXPECT_EQ(e.segment->training_position, row.update);
    const KalmanTraceRow& u = *e.kalman_update;
    for (int j = 0; j < 5; ++j) EXPECT_LE(u.p_diagonal(j), u.p_diagonal_before(j) + 1e-9);
    EXPECT_NEAR(u.measurement_deg, angle_diff(*e.segment->direction_deg, u.xi_deg), 1e-9);  // eq. 14
    // x_after = x_before + K · innovation
    for (int j = 0; j < 5; ++j) EXPECT_NEAR(u.x.x(j), u.x_before.x(j) + u.gain(j) * u.innovation_deg, 1e-9);
    if (previous && previous->segment == row.segment) {
      for (int j = 0; j < 5; ++j) EXPECT_DOUBLE_EQ(u.x_before.x(j), previous->x.x(j));
    } else {
      EXPECT_EQ(u.x_before.x.norm(), 0.0);  // each segment's filter starts at x = 0 (the paper's)
      EXPECT_NEAR(u.p_diagonal_before(0), a.method_options.kf_p0 + a.method_options.kf_q, 1e-9);
    }
    previous = &row;
    ++updates;
  }
  EXPECT_GE(updates, 10);
}

TEST(StepExplanation, CorrectionAndPositionsAreTheMethodsOwn) {
  const Analysis a = simulated_analysis("rectangle-3rd-floor");
  int corrected = 0;
  for (std::size_t i = 0; i < a.pdr().steps.size(); ++i) {
    const StepExplanation e = explain_step(a, i);
    for (Method m : kMethods) {
      const auto& at = e.methods[static_cast<std::size_t>(m)];
      if (!a.has(m)) {  // MPF: the simulated plan has no walls
        EXPECT_FALSE(at) << to_string(m);
        continue;
      }
      ASSERT_TRUE(at);
      EXPECT_DOUBLE_EQ(at->x_m, a.result(m).track.x_m[i]);
      EXPECT_DOUBLE_EQ(at->heading_deg, a.result(m).heading_deg[i]);
    }
    const auto& khd = e.methods[static_cast<std::size_t>(Method::khd)];
    if (khd->delta_deg) {
      ++corrected;
      EXPECT_NEAR(std::abs(angle_diff(khd->heading_deg, e.raw_heading_deg + *khd->delta_deg)), 0.0, 1e-9);
      ASSERT_TRUE(e.segment);
      EXPECT_TRUE(e.segment->fitted);
      // corrections apply from the N-th training step on (the fit is made there)
      if (e.segment->training_position) {
        EXPECT_EQ(*e.segment->training_position, a.method_options.train_steps);
      }
    }
  }
  EXPECT_GT(corrected, 20);
}

TEST(StepExplanation, StepAtTimeFindsTheStepBeingWalked) {
  const Analysis a = simulated_analysis("b-to-c-5th-floor");
  const auto& steps = a.pdr().steps;
  EXPECT_EQ(step_at_time(a.pdr(), -1e9), 0);
  EXPECT_EQ(step_at_time(a.pdr(), 1e9), static_cast<int>(steps.size()) - 1);
  for (std::size_t i = 1; i < steps.size(); ++i) {
    const double mid = 0.5 * (steps[i - 1].t_s + steps[i].t_s);
    EXPECT_EQ(step_at_time(a.pdr(), mid), static_cast<int>(i));
    EXPECT_EQ(step_at_time(a.pdr(), steps[i].t_s), static_cast<int>(i));
  }
  EXPECT_EQ(step_at_time(PdrResult{}, 3.0), -1);
  EXPECT_THROW(explain_step(a, steps.size()), std::out_of_range);
}

TEST(StepExplanation, WithoutDirectionsOnlyTheRawHeadingIsExplained) {
  const SimResult sim = simulate_walk(scenario_by_name("b-to-c-5th-floor"));
  const Analysis a = analyse(read_ipin_log(sim.ipin_log, "walk.txt"), AnalysisOptions{});
  const StepExplanation e = explain_step(a, 5);
  EXPECT_FALSE(e.turn);
  EXPECT_FALSE(e.segment);
  ASSERT_TRUE(e.methods[0]);
  EXPECT_DOUBLE_EQ(e.methods[0]->x_m, a.raw_track.x_m[5]);
  EXPECT_FALSE(e.methods[static_cast<std::size_t>(Method::khd)]);
}

}  // namespace
}  // namespace headway
