// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/teaching/step_explanation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "headway/base/angles.hpp"

namespace headway {
namespace {

StepDetectionExplained explain_detection(const Analysis& a, std::size_t step) {
  const Step& s = a.pdr().steps[step];
  StepDetectionExplained d;
  d.t_start_s = s.t_start_s;
  d.t_peak_s = s.t_peak_s;
  d.t_end_s = s.t_s;
  d.a_max_mps2 = s.a_max_mps2;
  d.a_min_mps2 = s.a_min_mps2;
  d.length_m = s.length_m;
  d.stride_weight = s.stride_weight;
  d.model_length_m = s.stride_weight > 0.0 ? s.length_m / s.stride_weight : 0.0;
  d.least_stride_amplitude_mps2 = a.pdr().least_stride_amplitude_mps2;
  d.stride_ramp_mps2 = a.pdr().stride_ramp_mps2;
  d.step_k = a.pdr_options.step_k;
  d.step_length_model = a.pdr_options.step_length_model;
  d.period_s = s.period_s();
  d.hurried = s.hurried;
  d.least_stride_period_s = s.least_stride_period_s;
  if (s.hurried) {
    d.hurried_by_next = !s.hurried_period();
    const Step& decided = d.hurried_by_next ? a.pdr().steps[step + 1] : s;
    d.hurried_period_s = decided.period_s();
    d.hurried_least_s = decided.least_stride_period_s;
  }
  const std::vector<double>& t = a.pdr().series.t_s;
  if (!t.empty()) {
    const double span = std::max(0.2, s.t_s - s.t_start_s);  // a step's worth of context on each side
    const auto first = std::lower_bound(t.begin(), t.end(), s.t_start_s - 0.5 * span);
    const auto last = std::upper_bound(t.begin(), t.end(), s.t_s + 0.5 * span);
    d.window_first = static_cast<std::size_t>(first - t.begin());
    d.window_last = static_cast<std::size_t>(std::max(first, last - 1) - t.begin());
    d.window_last = std::min(d.window_last, t.size() - 1);
  }
  return d;
}

// Eq. 7's turn test at the step: the gyro sum against the threshold, and its sign against the last step's.
TurnTestExplained explain_turn(const Analysis& a, const HeadingMethodsResult& r, std::size_t step) {
  const std::vector<Step>& steps = a.pdr().steps;
  const Step& s = steps[step];
  TurnTestExplained turn;
  turn.gyro_sum_deg = s.gyro_z_sum_deg;
  turn.threshold_deg = a.method_options.turn_threshold_deg;
  turn.above_threshold = std::abs(s.gyro_z_sum_deg) > turn.threshold_deg;
  if (step > 0) {
    turn.previous_gyro_sum_deg = steps[step - 1].gyro_z_sum_deg;
    turn.same_sign = s.gyro_z_sum_deg * *turn.previous_gyro_sum_deg > 0.0;
  }
  turn.turning = r.turning[step];
  return turn;
}

// The straight segment the step is in: its training steps, its corridor and its fits.
SegmentExplained explain_segment(const Analysis& a, const StraightSegment& seg, std::size_t index, std::size_t step) {
  SegmentExplained se;
  se.index = index;
  se.first_step = seg.first_step;
  se.last_step = seg.last_step;
  se.training_steps = seg.training_steps;
  se.train_steps_wanted = a.method_options.train_steps;
  const auto it = std::find(seg.training_steps.begin(), seg.training_steps.end(), step);
  if (it != seg.training_steps.end()) se.training_position = static_cast<std::size_t>(it - seg.training_steps.begin()) + 1;
  se.trained = seg.mean_heading_deg.has_value();
  se.mean_heading_deg = seg.mean_heading_deg;
  se.direction_deg = seg.direction_deg;
  if (seg.mean_heading_deg && seg.direction_deg) se.mismatch_deg = std::abs(angle_diff(*seg.direction_deg, *seg.mean_heading_deg));
  se.gate_deg = a.method_options.gate_deg;
  se.fitted = seg.fitted;
  se.lhd = seg.lhd;
  se.khd = seg.khd;
  return se;
}

// Each method's heading and position at the step, and the correction the corrected ones applied.
void explain_methods(const Analysis& a, const HeadingMethodsResult& r, std::size_t step, StepExplanation& e) {
  for (Method m : kMethods) {
    const MethodResult& mr = a.result(m);
    if (mr.heading_deg.size() != a.pdr().steps.size()) continue;
    MethodAtStep at;
    at.heading_deg = mr.heading_deg[step];
    at.x_m = mr.track.x_m[step];
    at.y_m = mr.track.y_m[step];
    if (m == Method::lhd) at.delta_deg = r.lhd_delta_deg[step];
    if (m == Method::khd) at.delta_deg = r.khd_delta_deg[step];
    if (m == Method::rkhd && a.robust) at.delta_deg = a.robust->delta_deg[step];
    e.methods[static_cast<std::size_t>(m)] = at;
  }
}

RobustAtStep explain_robust(const Analysis& a, std::size_t step) {
  RobustAtStep rb;
  rb.turning = a.robust->turning[step];
  rb.measured = a.robust->measured[step];
  rb.predicted_sd_deg = a.robust->predicted_sd_deg[step];
  rb.smoothed = a.robust_options.smoother;
  return rb;
}

}  // namespace

StepExplanation explain_step(const Analysis& a, std::size_t step) {
  const std::vector<Step>& steps = a.pdr().steps;
  if (step >= steps.size()) {
    throw std::out_of_range("step " + std::to_string(step) + " is not a step of the analysis (" +
                            std::to_string(steps.size()) + " steps)");
  }
  const Step& s = steps[step];
  StepExplanation e;
  e.step = step;
  e.step_count = steps.size();
  e.raw_heading_deg = s.heading_raw_deg;
  e.detection = explain_detection(a, step);

  if (!a.methods) {
    MethodAtStep raw;
    raw.heading_deg = wrap360(s.heading_raw_deg);
    raw.x_m = a.raw_track.x_m[step];
    raw.y_m = a.raw_track.y_m[step];
    e.methods[0] = raw;  // OHD: the raw heading is all there is without directions
    return e;
  }
  const HeadingMethodsResult& r = *a.methods;
  e.turn = explain_turn(a, r, step);
  if (r.segment[step] >= 0) {
    const auto index = static_cast<std::size_t>(r.segment[step]);
    e.segment = explain_segment(a, r.segments[index], index, step);
    e.ghd_direction_deg = r.ghd_deg[step];
    for (const KalmanTraceRow& row : r.kf_trace) {
      if (row.step == step) e.kalman_update = row;
    }
  }
  explain_methods(a, r, step, e);
  if (a.robust) e.robust = explain_robust(a, step);
  if (a.map_matching && step < a.map_matching->steps.size()) {
    e.mpf = MpfAtStep{a.map_matching->steps[step], a.mpf_options.filter.particle_count};
  }
  return e;
}

int step_at_time(const PdrResult& pdr, double t_s) {
  if (pdr.steps.empty()) return -1;
  const auto it = std::lower_bound(pdr.steps.begin(), pdr.steps.end(), t_s,
                                   [](const Step& s, double t) { return s.t_s < t; });
  if (it == pdr.steps.end()) return static_cast<int>(pdr.steps.size()) - 1;
  return static_cast<int>(it - pdr.steps.begin());
}

}  // namespace headway
