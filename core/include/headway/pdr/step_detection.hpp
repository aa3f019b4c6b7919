// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Step detection as in the paper (section 3): the dynamic acceleration magnitude is low-passed
// with an FIR filter, then each step is one peak between two valleys (a step's end valley is the
// next step's start valley). A minimum amplitude and a period window keep standing still and
// handling the phone from making steps.
#include <span>
#include <vector>

namespace headway {

struct StepDetectionOptions {
  double lowpass_cutoff_hz = 3.5;       ///< FIR low-pass cut-off, Hz
  double lowpass_length_s = 1.5;        ///< FIR length, s (taps = length · rate, odd)
  double min_amplitude_mps2 = 1.0;      ///< least peak − valley of a step, m/s²
  double min_period_s = 0.35;           ///< least time from a step's first valley to its last, s
  double max_period_s = 2.0;            ///< most time from a step's first valley to its last, s
  bool operator==(const StepDetectionOptions&) const = default;
};

struct DetectedStep {
  std::size_t i_start = 0;  ///< grid index of the first valley
  std::size_t i_peak = 0;   ///< grid index of the peak
  std::size_t i_end = 0;    ///< grid index of the closing valley
  double a_max_mps2 = 0.0;  ///< filtered acceleration at the peak
  double a_min_mps2 = 0.0;  ///< the lower of the two valleys
};

struct StepDetection {
  std::vector<double> filtered_mps2;  ///< the low-passed signal the extremes were found on
  std::vector<DetectedStep> steps;
};

/// The FIR low-pass's taps for a signal at `rate_hz` (odd in number: a delay of half of them).
std::vector<double> step_filter_taps(double rate_hz, const StepDetectionOptions& options);

/// The detector on the filtered signal as it grows (a live walk; detect_steps runs it once on the
/// whole): an extreme is confirmed once the signal has moved away from it by the hysteresis, a step
/// once its closing valley is, so every step it gives is final.
class StepFinder {
 public:
  StepFinder(double rate_hz, const StepDetectionOptions& options);
  /// `filtered`: the low-passed signal so far, the samples given before unchanged. Appends the
  /// steps its new samples confirm to `out`.
  void update(std::span<const double> filtered, std::vector<DetectedStep>& out);

 private:
  double hysteresis_, min_amplitude_;
  std::size_t min_gap_, max_gap_;
  std::size_t next_ = 1, i_max_ = 0, i_min_ = 0;
  int trend_ = 0;  ///< +1 rising (seeking a peak), -1 falling (seeking a valley), 0 not yet known
  std::vector<std::size_t> valleys_;
  std::size_t k_ = 0;  ///< the valley the next step may start from
};

/// `signal` is sampled uniformly at `rate_hz`.
StepDetection detect_steps(std::span<const double> signal, double rate_hz, const StepDetectionOptions& options = {});

}  // namespace headway
