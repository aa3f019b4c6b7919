// SPDX-License-Identifier: GPL-3.0-or-later
// The stride rules in real time (CausalStrideRules): each step judged by the steps up to it.
#include <algorithm>
#include <functional>

#include "headway/pdr/pdr.hpp"

namespace headway {

void CausalStrideRules::RunningMedian::add(double v) {
  if (!high.empty() && v < high.front()) {
    low.push_back(v);
    std::push_heap(low.begin(), low.end());
  } else {
    high.push_back(v);
    std::push_heap(high.begin(), high.end(), std::greater<>());
  }
  // Keep high one larger than low or as large: its least element is then the sorted index n/2.
  if (high.size() > low.size() + 1) {
    std::pop_heap(high.begin(), high.end(), std::greater<>());
    low.push_back(high.back());
    high.pop_back();
    std::push_heap(low.begin(), low.end());
  } else if (low.size() > high.size()) {
    std::pop_heap(low.begin(), low.end());
    high.push_back(low.back());
    low.pop_back();
    std::push_heap(high.begin(), high.end(), std::greater<>());
  }
}

CausalStrideRules::CausalStrideRules(const PdrOptions& o)
    : amplitude_ratio_(o.min_stride_amplitude_ratio), ramp_(o.stride_ramp), period_ratio_(o.min_stride_period_ratio) {}

void CausalStrideRules::mark(std::vector<Step>& steps, std::size_t i) {
  Step& s = steps[i];
  const double amplitude = s.a_max_mps2 - s.a_min_mps2;
  if (amplitude_ratio_ > 0.0) {
    all_amplitudes_.add(amplitude);
    if (s.integrated) integrated_amplitudes_.add(amplitude);
    const double median = integrated_amplitudes_.empty() ? all_amplitudes_.median() : integrated_amplitudes_.median();
    least_amplitude_mps2_ = amplitude_ratio_ * median;
    ramp_mps2_ = ramp_ > 0.0 ? ramp_ * median : 0.0;
    if (ramp_ > 0.0 && median > 0.0) {
      s.stride_weight = std::clamp((amplitude / median - (amplitude_ratio_ - ramp_)) / (2.0 * ramp_), 0.0, 1.0);
    } else {
      s.stride_weight = amplitude >= least_amplitude_mps2_ ? 1.0 : 0.0;
    }
    s.length_m *= s.stride_weight;
  }
  s.least_stride_period_s = 0.0;
  s.hurried = false;
  if (!(period_ratio_ > 0.0)) return;
  if (s.stride()) {
    const std::size_t span = 2 * kHurriedStepWindowStrides + 1;
    if (stride_periods_s_.size() < span) stride_periods_s_.push_back(s.period_s());
    else stride_periods_s_[next_period_++ % span] = s.period_s();
  }
  if (stride_periods_s_.empty()) return;
  scratch_ = stride_periods_s_;
  const auto mid = scratch_.begin() + static_cast<std::ptrdiff_t>(scratch_.size() / 2);
  std::nth_element(scratch_.begin(), mid, scratch_.end());
  least_period_s_ = period_ratio_ * *mid;
  s.least_stride_period_s = least_period_s_;
  const bool before = i > 0 && steps[i - 1].t_s == s.t_start_s && steps[i - 1].hurried_period();
  if (!s.stride() || !(s.hurried_period() || before)) return;
  s.stride_weight = 0.0;
  s.length_m = 0.0;
  s.hurried = true;
}

}  // namespace headway
