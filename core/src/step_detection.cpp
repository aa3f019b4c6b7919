#include "headway/step_detection.hpp"

#include <algorithm>
#include <cmath>

#include "headway/signal.hpp"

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
  for (std::size_t k = 0; k + 2 < extremes.size(); ++k) {
    const Extreme& v0 = extremes[k];
    const Extreme& p = extremes[k + 1];
    const Extreme& v1 = extremes[k + 2];
    if (v0.is_peak || !p.is_peak || v1.is_peak) continue;
    const double period_s = static_cast<double>(v1.i - v0.i) / rate_hz;
    const double a_min = std::min(s[v0.i], s[v1.i]);
    const double a_max = s[p.i];
    if (period_s < o.min_period_s || period_s > o.max_period_s) continue;
    if (a_max - a_min < o.min_amplitude_mps2) continue;
    d.steps.push_back({v0.i, p.i, v1.i, a_max, a_min});
  }
  return d;
}

}  // namespace headway
