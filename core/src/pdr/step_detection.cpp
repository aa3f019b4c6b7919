// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/pdr/step_detection.hpp"

#include <algorithm>
#include <cmath>

#include "headway/pdr/signal.hpp"

namespace headway {
std::vector<double> step_filter_taps(double rate_hz, const StepDetectionOptions& o) {
  return design_lowpass_fir(o.lowpass_cutoff_hz, rate_hz,
                            static_cast<std::size_t>(std::max(3.0, std::round(o.lowpass_length_s * rate_hz))));
}

StepFinder::StepFinder(double rate_hz, const StepDetectionOptions& o)
    : hysteresis_(0.5 * o.min_amplitude_mps2), min_amplitude_(o.min_amplitude_mps2),
      min_gap_(static_cast<std::size_t>(std::ceil(o.min_period_s * rate_hz))),
      max_gap_(static_cast<std::size_t>(std::floor(o.max_period_s * rate_hz))) {}

void StepFinder::update(std::span<const double> s, std::vector<DetectedStep>& out) {
  // Alternating valleys and peaks: an extreme is confirmed once the signal has moved away from it
  // by the hysteresis (a zig-zag detector), so ripples smaller than that are ignored.
  bool new_valley = false;
  for (; next_ < s.size(); ++next_) {
    const std::size_t i = next_;
    if (trend_ >= 0 && s[i] > s[i_max_]) i_max_ = i;
    if (trend_ <= 0 && s[i] < s[i_min_]) i_min_ = i;
    if (trend_ >= 0 && s[i] < s[i_max_] - hysteresis_) {
      trend_ = -1;
      i_min_ = i;
    } else if (trend_ <= 0 && s[i] > s[i_min_] + hysteresis_) {
      valleys_.push_back(i_min_);
      new_valley = true;
      trend_ = 1;
      i_max_ = i;
    }
  }
  if (!new_valley) return;
  // A step runs from one valley to the first later valley at least min_period_s away, its peak the
  // highest peak between (ripples inside a step merge into it).
  while (k_ + 1 < valleys_.size()) {
    const std::size_t v0 = valleys_[k_];
    std::size_t m = k_ + 1;
    while (m < valleys_.size() && valleys_[m] - v0 < min_gap_) ++m;
    if (m >= valleys_.size()) break;  // the closing valley is still to come
    const std::size_t v1 = valleys_[m];
    if (v1 - v0 > max_gap_) {  // too slow to be a step: the walker paused; restart at the next valley
      ++k_;
      continue;
    }
    std::size_t peak = v0;
    for (std::size_t i = v0; i <= v1; ++i) {
      if (s[i] > s[peak]) peak = i;
    }
    const double a_min = std::min(s[v0], s[v1]);
    const double a_max = s[peak];
    if (a_max - a_min >= min_amplitude_) out.push_back({v0, peak, v1, a_max, a_min});
    k_ = m;
  }
}

StepDetection detect_steps(std::span<const double> signal, double rate_hz, const StepDetectionOptions& o) {
  StepDetection d;
  d.filtered_mps2 = filter_centred(signal, step_filter_taps(rate_hz, o));
  StepFinder finder(rate_hz, o);
  finder.update(d.filtered_mps2, d.steps);
  return d;
}

}  // namespace headway
