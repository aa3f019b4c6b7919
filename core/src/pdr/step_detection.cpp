// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/pdr/step_detection.hpp"

#include <algorithm>
#include <cmath>

#include "headway/pdr/signal.hpp"

namespace headway {
namespace {

struct Extreme {
  std::size_t i;
  bool is_peak;
};

// Alternating valleys and peaks: an extreme is confirmed once the signal has moved away from it
// by `hysteresis` (a zig-zag detector), so ripples smaller than that are ignored.
std::vector<Extreme> find_extremes(std::span<const double> s, double hysteresis) {
  std::vector<Extreme> out;
  if (s.empty()) return out;
  std::size_t i_max = 0, i_min = 0;
  int trend = 0;  // +1 rising (seeking a peak), -1 falling (seeking a valley), 0 not yet known
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (trend >= 0 && s[i] > s[i_max]) i_max = i;
    if (trend <= 0 && s[i] < s[i_min]) i_min = i;
    if (trend >= 0 && s[i] < s[i_max] - hysteresis) {
      out.push_back({i_max, true});
      trend = -1;
      i_min = i;
    } else if (trend <= 0 && s[i] > s[i_min] + hysteresis) {
      out.push_back({i_min, false});
      trend = 1;
      i_max = i;
    }
  }
  return out;
}

}  // namespace

StepDetection detect_steps(std::span<const double> signal, double rate_hz, const StepDetectionOptions& o) {
  StepDetection d;
  const auto taps = design_lowpass_fir(o.lowpass_cutoff_hz, rate_hz,
                                       static_cast<std::size_t>(std::max(3.0, std::round(o.lowpass_length_s * rate_hz))));
  d.filtered_mps2 = filter_centred(signal, taps);
  const auto& s = d.filtered_mps2;
  const auto extremes = find_extremes(s, 0.5 * o.min_amplitude_mps2);
  // Valleys in order; a step runs from one valley to the first later valley at least
  // min_period_s away, its peak the highest peak between (ripples inside a step merge into it).
  std::vector<std::size_t> valleys;
  for (const Extreme& e : extremes) {
    if (!e.is_peak) valleys.push_back(e.i);
  }
  const auto min_gap = static_cast<std::size_t>(std::ceil(o.min_period_s * rate_hz));
  const auto max_gap = static_cast<std::size_t>(std::floor(o.max_period_s * rate_hz));
  std::size_t k = 0;
  while (k + 1 < valleys.size()) {
    const std::size_t v0 = valleys[k];
    std::size_t m = k + 1;
    while (m < valleys.size() && valleys[m] - v0 < min_gap) ++m;
    if (m >= valleys.size()) break;
    const std::size_t v1 = valleys[m];
    if (v1 - v0 > max_gap) {  // too slow to be a step: the walker paused; restart at the next valley
      k = k + 1;
      continue;
    }
    std::size_t peak = v0;
    for (std::size_t i = v0; i <= v1; ++i) {
      if (s[i] > s[peak]) peak = i;
    }
    const double a_min = std::min(s[v0], s[v1]);
    const double a_max = s[peak];
    if (a_max - a_min >= o.min_amplitude_mps2) d.steps.push_back({v0, peak, v1, a_max, a_min});
    k = m;
  }
  return d;
}

}  // namespace headway
