// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/pdr/pdr.hpp"

#include <array>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "headway/base/angles.hpp"

namespace headway {

Track dead_reckon(const std::vector<Step>& steps, const std::vector<double>& heading_deg, double x0_m, double y0_m) {
  Track t;
  t.x_m.resize(steps.size());
  t.y_m.resize(steps.size());
  double x = x0_m, y = y0_m;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (steps[i].integrated) {
      x += steps[i].length_m * std::sin(deg_to_rad(heading_deg[i]));
      y += steps[i].length_m * std::cos(deg_to_rad(heading_deg[i]));
    }
    t.x_m[i] = x;
    t.y_m[i] = y;
  }
  return t;
}

StrideThreshold mark_non_strides(std::vector<Step>& steps, double ratio, double ramp) {
  if (!(ratio > 0.0) || steps.empty()) return {};
  std::vector<double> amp;
  for (const Step& s : steps) {
    if (s.integrated) amp.push_back(s.a_max_mps2 - s.a_min_mps2);
  }
  if (amp.empty()) {
    for (const Step& s : steps) amp.push_back(s.a_max_mps2 - s.a_min_mps2);
  }
  const auto mid = amp.begin() + static_cast<std::ptrdiff_t>(amp.size() / 2);
  std::nth_element(amp.begin(), mid, amp.end());
  const double median = *mid;
  const double least = ratio * median;
  for (Step& s : steps) {
    const double amplitude = s.a_max_mps2 - s.a_min_mps2;
    if (ramp > 0.0 && median > 0.0) {
      s.stride_weight = std::clamp((amplitude / median - (ratio - ramp)) / (2.0 * ramp), 0.0, 1.0);
    } else {
      s.stride_weight = amplitude >= least ? 1.0 : 0.0;
    }
    s.length_m *= s.stride_weight;
  }
  return {least, ramp > 0.0 ? ramp * median : 0.0};
}

double mark_hurried_steps(std::vector<Step>& steps, double ratio, std::size_t window) {
  for (Step& s : steps) {
    s.least_stride_period_s = 0.0;
    s.hurried = false;
  }
  if (!(ratio > 0.0) || steps.empty()) return 0.0;
  // The strides' periods in order; each step is held against the median of the strides around it.
  std::vector<double> period;
  std::vector<std::size_t> before(steps.size());  // how many strides come before step i
  for (std::size_t i = 0; i < steps.size(); ++i) {
    before[i] = period.size();
    if (steps[i].stride()) period.push_back(steps[i].period_s());
  }
  if (period.empty()) return 0.0;
  std::vector<double> scratch;
  auto median_of = [&](std::size_t lo, std::size_t hi) {
    scratch.assign(period.begin() + static_cast<std::ptrdiff_t>(lo), period.begin() + static_cast<std::ptrdiff_t>(hi));
    const auto mid = scratch.begin() + static_cast<std::ptrdiff_t>(scratch.size() / 2);
    std::nth_element(scratch.begin(), mid, scratch.end());
    return *mid;
  };
  const std::size_t span = 2 * window + 1;
  const double overall = median_of(0, period.size());
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (span >= period.size()) {
      steps[i].least_stride_period_s = ratio * overall;
      continue;
    }
    // `span` strides centred on the step, shifted inwards at the walk's ends.
    const std::size_t lo = std::min(before[i] > window ? before[i] - window : 0, period.size() - span);
    steps[i].least_stride_period_s = ratio * median_of(lo, lo + span);
  }
  for (std::size_t i = 0; i < steps.size(); ++i) {
    Step& s = steps[i];
    const bool next = i + 1 < steps.size() && steps[i + 1].t_start_s == s.t_s && steps[i + 1].hurried_period();
    // A step already too weak for a stride stays explained by that. Marking in place is safe: a
    // step's test reads only its own stride weight and the periods and thresholds of it and the next.
    if (!s.stride() || !(s.hurried_period() || next)) continue;
    s.stride_weight = 0.0;
    s.length_m = 0.0;
    s.hurried = true;
  }
  return ratio * overall;
}

Step make_step(const DetectedStep& d, std::span<const double> t_s, std::span<const double> heading,
               std::span<const double> yaw_cum, const PdrOptions& o, double start_time_s) {
  Step s;
  s.t_start_s = t_s[d.i_start];
  s.t_peak_s = t_s[d.i_peak];
  s.t_s = t_s[d.i_end];
  s.a_max_mps2 = d.a_max_mps2;
  s.a_min_mps2 = d.a_min_mps2;
  s.length_m = step_length_m(o.step_length_model, d.a_max_mps2, d.a_min_mps2, s.period_s(), o.step_k);
  const std::array<double, 3> h{heading[d.i_start], heading[d.i_peak], heading[d.i_end]};
  s.heading_raw_deg = circular_mean(h);
  if (std::isnan(s.heading_raw_deg)) s.heading_raw_deg = heading[d.i_peak];
  s.gyro_z_sum_deg = yaw_cum[d.i_end] - yaw_cum[d.i_start];
  s.gyro_yaw_deg = (yaw_cum[d.i_start] + yaw_cum[d.i_peak] + yaw_cum[d.i_end]) / 3.0;
  s.integrated = s.t_s > start_time_s;
  return s;
}

PdrResult run_pdr(const Recording& rec, const PdrOptions& o) {
  DiagnosticSink sink;
  PdrResult r;
  ImuGrid grid = make_imu_grid(rec, o, sink);
  Attitude att = estimate_attitude(grid, o.gravity_window_s);

  r.heading_source = o.heading_source.value_or(rec.orientation.empty() ? HeadingSource::fused : HeadingSource::device);
  std::vector<double> heading;
  if (r.heading_source == HeadingSource::device) {
    if (rec.orientation.empty()) {
      throw InputError(rec.source_path, 0, "heading source 'device' needs the phone's orientation, which this log lacks "
                                           "(use --pdr-heading-source compass or fused)");
    }
    heading = interpolate_yaw_deg(rec.orientation, grid.t_s);
  } else {
    if (!grid.has_mag) {
      throw InputError(rec.source_path, 0, std::string("missing sensor: heading source '") + to_string(r.heading_source) +
                                               "' needs the magnetometer, which this log lacks");
    }
    heading = compass_heading_deg(grid, att);
    if (r.heading_source == HeadingSource::fused) {
      heading = fused_heading_deg(heading, att.yaw_rate_cw_dps, grid.rate_hz, o.fusion_weight);
    }
  }
  if (o.declination_deg != 0.0) {
    for (double& h : heading) h = wrap360(h + o.declination_deg);
  }

  StepDetection det = detect_steps(att.acc_dynamic_mps2, grid.rate_hz, o.detection);

  // Cumulative clockwise yaw (degrees) by the trapezoidal rule, for SGyr over each step.
  std::vector<double> yaw_cum(grid.t_s.size(), 0.0);
  for (std::size_t i = 1; i < yaw_cum.size(); ++i) {
    yaw_cum[i] = yaw_cum[i - 1] + 0.5 * (att.yaw_rate_cw_dps[i] + att.yaw_rate_cw_dps[i - 1]) / grid.rate_hz;
  }

  r.start_time_s = o.start_time_s.value_or(rec.truth.empty() ? grid.t_s.front() : rec.truth.front().t_s);
  r.start_x_m = o.start_x_m.value_or(rec.truth.empty() ? 0.0 : rec.truth.front().x_m);
  r.start_y_m = o.start_y_m.value_or(rec.truth.empty() ? 0.0 : rec.truth.front().y_m);

  r.steps.reserve(det.steps.size());
  for (const DetectedStep& d : det.steps) r.steps.push_back(make_step(d, grid.t_s, heading, yaw_cum, o, r.start_time_s));
  if (o.real_time) {
    CausalStrideRules rules(o);
    for (std::size_t i = 0; i < r.steps.size(); ++i) rules.mark(r.steps, i);
    r.least_stride_amplitude_mps2 = rules.least_amplitude_mps2();
    r.stride_ramp_mps2 = rules.ramp_mps2();
    r.least_stride_period_s = rules.least_period_s();
  } else {
    const StrideThreshold stride = mark_non_strides(r.steps, o.min_stride_amplitude_ratio, o.stride_ramp);
    r.least_stride_amplitude_mps2 = stride.least_mps2;
    r.stride_ramp_mps2 = stride.ramp_mps2;
    r.least_stride_period_s = mark_hurried_steps(r.steps, o.min_stride_period_ratio);
  }
  if (r.steps.empty()) {
    char span[32];
    std::snprintf(span, sizeof span, "%.1f", grid.t_s.empty() ? 0.0 : grid.t_s.back() - grid.t_s.front());
    sink.warn(rec.source_path, 0, std::string("no steps detected in ") + span +
                                      " s: the accelerometer never showed a step (was the phone carried while walking?)");
  }

  r.series.rate_hz = grid.rate_hz;
  r.series.t_s = std::move(grid.t_s);  // moved, not copied: the grid and attitude end here
  r.series.acc_dynamic_mps2 = std::move(att.acc_dynamic_mps2);
  r.series.acc_filtered_mps2 = std::move(det.filtered_mps2);
  r.series.heading_deg = std::move(heading);
  r.series.yaw_rate_cw_dps = std::move(att.yaw_rate_cw_dps);
  r.warnings = sink.take();
  return r;
}

}  // namespace headway
