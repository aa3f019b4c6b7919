// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The PDR chain of the paper (sections 2 and 3): attitude, step detection, step length (Headway's
// excursion model by default, or the paper's Weinberg), the steps that are no strides,
// heading per step, accumulated z-gyro per step, and positions by eq. 5.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "headway/pdr/heading_sources.hpp"
#include "headway/io/recording.hpp"
#include "headway/pdr/step_detection.hpp"
#include "headway/pdr/step_length.hpp"

namespace headway {

/// K of the default step length model (excursion, step_length.hpp), m per (m/s²)^(1/4) at the
/// reference step period, chosen together with kDefaultMinStrideAmplitudeRatio by
/// leave-one-group-out cross-validation on the 30 real walks of the benchmark set (`evaluate
/// --sweep pdr.step_k=0.33,0.34,...,0.43 --sweep pdr.min_stride_amplitude_ratio=0,0.5,0.6,0.7 --folds group`:
/// RKHD's folds chose 0.38 and 0.6 in 14 of 15; with the period rule swept as well, in all 15;
/// docs/results.md). With Weinberg's model and the amplitude rule alone the grid chose 0.39
/// (docs/decisions.md).
inline constexpr double kDefaultStepK = 0.38;

/// A detected step whose amplitude (amax − amin) is below this fraction of the walk's median step
/// amplitude is not a stride (a shuffle while turning on the spot, a sway while standing, the phone
/// handled): it keeps its time and heading but walks no distance (length 0). On the
/// benchmark's IPIN walks the walker stands 20–50 s at some marks, and the detector finds 2 to 22
/// such "steps" there at a median 0.4 of the walking steps' amplitude (81 % of them below 0.6, 4 %
/// of the IPIN walking steps). The median is the walk's own, so the rule needs no calibration per
/// walker or phone (the MS phone's strides are 2.5 times the IPIN one's in amplitude). 0.6 is the
/// value cross-validation chooses with K (see kDefaultStepK).
inline constexpr double kDefaultMinStrideAmplitudeRatio = 0.6;

/// The threshold as a ramp instead of a sharp line (an option, off by default): the walk's stride
/// amplitudes spread down to the threshold (amplitude grows as the stride's length to the fourth
/// power, so a stride 12 % short of the median is at 0.6; a quarter of the benchmark's steps lie
/// below 0.8 of their walk's median, 8 % between 0.5 and 0.7), and a step whose amplitude ratio lies
/// within this half-width of the threshold walks that fraction of its length, rising linearly from
/// 0 at (threshold − w) to all of it at (threshold + w): the expected length where stride and
/// shuffle overlap, and no jump in the result as the threshold moves (IPIN trial 26 rep. 3: 0.65,
/// 1.01, 2.69 m at 0.5, 0.6, 0.7 with the hard cut). On the benchmark set (docs/decisions.md): with the
/// ramp fixed at 0.1 every cross-validation fold chose the same threshold and K (RKHD IPIN 2.07 →
/// 1.90 m cross-validated), but with the ramp itself among the swept options (0, 0.1, 0.2) the
/// folds chose 0 and the cross-validated figure is the hard cut's again (in-sample the hard cut is
/// 0.01–0.03 m better, GHD 0.07 m): not confirmed, so the default stays the hard threshold.
inline constexpr double kDefaultStrideRamp = 0.0;

/// A step whose period (first valley to closing valley), or the period of the step that follows
/// it directly, is below this fraction of the walk's median stride period is not a stride either:
/// in walking, consecutive steps take nearly the same time (the cadence varies by some 10 % from
/// step to step), while a walker turning on the spot or shuffling at a mark puts the feet down at
/// irregular, often hurried intervals (IPIN trial 27 rep. 4 at a mark: periods 0.38, 0.36, 0.70,
/// 0.36, 0.66 s against its walking 0.63 s; each passes the detector's 0.35 s and the amplitude
/// rule), and the step beside a hurried one belongs to the same shuffle. The median is taken over
/// the kHurriedStepWindowStrides strides on either side of the step (the whole walk where it is
/// shorter): a walker who changes pace keeps every stride, since the cadence follows the pace over
/// tens of seconds, while a mark's shuffle (2 to 22 steps on the benchmark's IPIN walks) stays a
/// minority of 61 strides. 0: the rule is off. 0.7 is chosen by cross-validation with K and the
/// amplitude ratio (`--sweep pdr.min_stride_period_ratio=0,0.6,0.65,0.7,0.75` with the grid of kDefaultStepK;
/// RKHD's folds chose 0.7 in 13 of 15 and 0.65 in 2, K and the amplitude ratio unchanged; RKHD IPIN
/// 1.64 m in-sample and 1.68 cross-validated, against 1.83 and 2.01 without the rule;
/// docs/decisions.md). Of the IPIN
/// strides' step intervals 2.6 % lie below 0.7 of their walk's median, of MS 0.1 %.
inline constexpr double kDefaultMinStridePeriodRatio = 0.7;
inline constexpr std::size_t kHurriedStepWindowStrides = 30;

struct PdrOptions {
  StepLengthModel step_length_model = StepLengthModel::excursion;  ///< see step_length.hpp
  double step_k = kDefaultStepK;                ///< the model's K (step_length.hpp), m per (m/s²)^(1/4)
  double min_stride_amplitude_ratio = kDefaultMinStrideAmplitudeRatio;  ///< see above; 0: every step is a stride
  double stride_ramp = kDefaultStrideRamp;  ///< see above; half-width, a fraction of the median amplitude
  double min_stride_period_ratio = kDefaultMinStridePeriodRatio;  ///< see above; 0: off
  std::optional<HeadingSource> heading_source;  ///< default: device if the log has it, else fused
  double declination_deg = 0.0;                 ///< added to magnetic headings, degrees east positive
  double fusion_weight = 0.02;                  ///< W of eq. 6, per sample of the IMU grid
  double gravity_window_s = 1.0;                ///< averaging window of the gravity estimate, s
  double longest_gap_s = 300.0;                 ///< a longer gap in a sensor's clock splits the recording (imu_grid.hpp)
  StepDetectionOptions detection;
  std::optional<double> start_x_m, start_y_m;   ///< default: the first truth point (0, 0)
  std::optional<double> start_time_s;           ///< default: the first truth point's time
  /// Real time, as a live walk must be analysed: each step is judged as a stride by the steps up to
  /// it (CausalStrideRules) instead of the whole walk's, and the IMU grid's rate comes from the
  /// accelerometer's first kRealTimeRateSamples samples instead of all of them.
  bool real_time = false;
  bool operator==(const PdrOptions&) const = default;
};

struct Step {
  double t_start_s = 0.0, t_peak_s = 0.0, t_s = 0.0;  ///< first valley, peak, end (closing valley)
  double a_max_mps2 = 0.0, a_min_mps2 = 0.0;
  double length_m = 0.0;         ///< the step length model's × stride_weight
  double stride_weight = 1.0;    ///< the fraction of the model's length it walks (kDefaultStrideRamp): 0 below
                                 ///< the ramp under min_stride_amplitude_ratio of the walk's median amplitude
  double heading_raw_deg = 0.0;  ///< ξ: circular mean of the heading at the step's three extremes
  double gyro_z_sum_deg = 0.0;   ///< SGyr: accumulated clockwise z-gyro over the step, degrees
  double gyro_yaw_deg = 0.0;     ///< the clockwise z-gyro integrated from the recording's start to the step
                                 ///< (mean over its three extremes, as ξ): differences are the rotation
                                 ///< between steps, gaps between steps included
  bool integrated = false;       ///< false for steps ending before the start time
  bool hurried = false;          ///< no stride because its period, or the next step's, is below the least
  double least_stride_period_s = 0.0;  ///< the least period of a stride around this step (0: the rule is off)
  double period_s() const { return t_s - t_start_s; }  ///< T: first valley to closing valley, s
  bool hurried_period() const { return period_s() < least_stride_period_s; }  ///< faster than a stride here
  bool stride() const { return stride_weight > 0.0; }  ///< false: it walks no distance
};

struct PdrSignals {
  double rate_hz = 0.0;
  std::vector<double> t_s;
  std::vector<double> acc_dynamic_mps2;   ///< |a| − |g|
  std::vector<double> acc_filtered_mps2;  ///< after the FIR low-pass
  std::vector<double> heading_deg;        ///< the chosen heading source, per grid sample
  std::vector<double> yaw_rate_cw_dps;
};

struct PdrResult {
  HeadingSource heading_source = HeadingSource::device;
  double start_x_m = 0.0, start_y_m = 0.0, start_time_s = 0.0;
  std::vector<Step> steps;
  double least_stride_amplitude_mps2 = 0.0;  ///< the threshold: min_stride_amplitude_ratio × the median amplitude
  double stride_ramp_mps2 = 0.0;             ///< the ramp's half-width around it, m/s² (0: a hard threshold)
  double least_stride_period_s = 0.0;        ///< min_stride_period_ratio × the walk's median stride period (0: off)
  PdrSignals series;  ///< the per-sample signals behind the steps (named series: Qt reserves "signals")
  std::vector<Diagnostic> warnings;
};

/// A detected step's fields from the grid's times, the raw heading and the cumulative clockwise yaw
/// (degrees) at its extremes, its length by the model: what run_pdr makes of each step before the
/// stride rules. `integrated` when it ends after `start_time_s`.
Step make_step(const DetectedStep& d, std::span<const double> t_s, std::span<const double> heading_deg,
               std::span<const double> yaw_cum_deg, const PdrOptions& options, double start_time_s);

/// Throws InputError when the recording lacks a sensor the options need.
PdrResult run_pdr(const Recording& rec, const PdrOptions& options = {});

struct StrideThreshold {
  double least_mps2 = 0.0;  ///< `ratio` × the median amplitude (0 where `ratio` is 0: every step is a stride)
  double ramp_mps2 = 0.0;   ///< `ramp` × the median amplitude
};
/// Weighs each step as a stride by its amplitude against `ratio` of the median amplitude of the
/// steps after the start (all steps where none is): with `ramp` 0, 1 at or above it and 0 below;
/// else rising linearly from 0 at (ratio − ramp) to 1 at (ratio + ramp) of the median
/// (kDefaultStrideRamp). Each step's length is multiplied by its weight (0: no stride).
StrideThreshold mark_non_strides(std::vector<Step>& steps, double ratio, double ramp = 0.0);

/// Makes every stride no stride (weight and length 0, `hurried`) whose period, or the period of the
/// step that follows it directly (sharing its closing valley), is below its `least_stride_period_s`:
/// `ratio` × the median period of the `window` strides on either side of it (of all strides where
/// the walk has no more than 2 × window + 1; kDefaultMinStridePeriodRatio). Steps already no
/// stride by their amplitude do not count in the median. Returns `ratio` × the walk's median
/// stride period, s (0 where `ratio` is 0 or there is no stride).
double mark_hurried_steps(std::vector<Step>& steps, double ratio, std::size_t window = kHurriedStepWindowStrides);

/// The stride rules in real time (PdrOptions::real_time), one step at a time in the walk's order:
/// step i's amplitude against min_stride_amplitude_ratio × the median amplitude of the steps up to
/// it (the integrated ones, all where none is), its period against min_stride_period_ratio × the
/// median period of the last 2 × kHurriedStepWindowStrides + 1 strides up to it; a stride is hurried
/// when its period, or the period of the step before it that it follows directly, is too short (the
/// whole walk's rule looks at the step after, which a live walk does not have yet). The medians are
/// kept incrementally: a step costs O(log n + the window).
class CausalStrideRules {
 public:
  explicit CausalStrideRules(const PdrOptions& options);
  /// Marks steps[i] (its stride weight, length, least period and hurried flag), given steps[0..i)
  /// marked already. Steps must come in order, each once.
  void mark(std::vector<Step>& steps, std::size_t i);
  /// The thresholds at the last step marked (what PdrResult reports in real time).
  double least_amplitude_mps2() const { return least_amplitude_mps2_; }
  double ramp_mps2() const { return ramp_mps2_; }
  double least_period_s() const { return least_period_s_; }

 private:
  struct RunningMedian {  ///< the element at index n/2 of the sorted values, as the whole walk's rule takes
    std::vector<double> low, high;  ///< a max-heap and a min-heap; high holds as many as low or one more
    void add(double v);
    bool empty() const { return high.empty(); }
    double median() const { return high.front(); }
  };
  double amplitude_ratio_, ramp_, period_ratio_;
  RunningMedian integrated_amplitudes_, all_amplitudes_;
  std::vector<double> stride_periods_s_, scratch_;  ///< the last window's strides, oldest first
  std::size_t next_period_ = 0;
  double least_amplitude_mps2_ = 0.0, ramp_mps2_ = 0.0, least_period_s_ = 0.0;
};

/// The grid's rate in real time comes from this many first accelerometer samples.
inline constexpr std::size_t kRealTimeRateSamples = 65;

/// Positions by eq. 5 (X += L sin α, Y += L cos α) for steps with the given headings, starting at
/// (x0, y0); steps not `integrated` keep the start point. Returns x and y after each step.
struct Track {
  std::vector<double> x_m, y_m;
};
Track dead_reckon(const std::vector<Step>& steps, const std::vector<double>& heading_deg, double x0_m, double y0_m);

}  // namespace headway
