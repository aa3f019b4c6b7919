// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the PDR chain and the heading methods did at one step, gathered for teaching: the step's
// detection and length, the turning test of eq. 7, the straight segment and its corridor
// match, the Kalman update when the step trains the filter, the correction δ when one is applied,
// and every method's heading and position. It computes nothing new: it reads the analysis.
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "headway/pipeline/analysis.hpp"

namespace headway {

struct StepDetectionExplained {
  double t_start_s = 0.0, t_peak_s = 0.0, t_end_s = 0.0;  ///< first valley, peak, closing valley
  double a_max_mps2 = 0.0, a_min_mps2 = 0.0;
  double step_k = 0.0;                     ///< K of the step length model
  StepLengthModel step_length_model = StepLengthModel::excursion;
  double period_s = 0.0;                   ///< T, valley to closing valley, s
  double length_m = 0.0;                   ///< the length walked: the model's (step_length.hpp) × stride_weight
  double model_length_m = 0.0;             ///< the model's length before the stride weight
  double stride_weight = 1.0;              ///< the fraction of the model's length walked (kDefaultStrideRamp)
  bool stride() const { return stride_weight > 0.0; }
  double least_stride_amplitude_mps2 = 0.0;  ///< the walk's stride threshold (0: every step is a stride)
  double stride_ramp_mps2 = 0.0;           ///< the ramp's half-width around it (0: a hard threshold)
  bool hurried = false;                    ///< no stride by the period rule (kDefaultMinStridePeriodRatio)
  double least_stride_period_s = 0.0;      ///< the least period of a stride around the step (0: the rule is off)
  bool hurried_by_next = false;            ///< hurried through the step that follows it directly, not its own period
  double hurried_period_s = 0.0;           ///< the period that decided (its own or the next step's), s
  double hurried_least_s = 0.0;            ///< and the least period of a stride it was held against, s
  std::size_t window_first = 0, window_last = 0;  ///< samples of PdrSignals to show around the step (inclusive)
};

struct TurnTestExplained {        ///< eq. 7: turning when |SGyr_k| > T and SGyr_k · SGyr_{k−1} > 0
  double gyro_sum_deg = 0.0;      ///< SGyr_k
  std::optional<double> previous_gyro_sum_deg;  ///< SGyr_{k−1}; empty at the first step
  double threshold_deg = 0.0;     ///< T
  bool above_threshold = false;
  bool same_sign = true;          ///< as the previous step (true at the first step)
  bool turning = false;
};

struct SegmentExplained {
  std::size_t index = 0;
  std::size_t first_step = 0, last_step = 0;
  std::vector<std::size_t> training_steps;
  std::size_t train_steps_wanted = 0;          ///< N
  std::optional<std::size_t> training_position;  ///< 1-based place of this step among the training steps
  bool trained = false;                        ///< N training steps were reached
  std::optional<double> mean_heading_deg;      ///< m, the training steps' circular mean
  std::optional<double> direction_deg;         ///< d, the corridor direction nearest to m
  std::optional<double> mismatch_deg;          ///< |wrap(d − m)|
  double gate_deg = 0.0;                       ///< G
  bool fitted = false;                         ///< |wrap(d − m)| < G
  HeadingErrorCoefficients lhd, khd;           ///< the segment's fits (zero until fitted)
};

struct MethodAtStep {
  double heading_deg = 0.0;
  std::optional<double> delta_deg;  ///< the correction applied (LHD, KHD, RKHD), empty where none
  double x_m = 0.0, y_m = 0.0;
};

struct MpfAtStep {                ///< MPF (Headway's map-matched particle filter) at the step
  MapMatchingStepInfo info;       ///< deaths, effective sample size, resampling, recovery
  std::size_t particles = 0;      ///< the filter's particle count
};

struct RobustAtStep {             ///< RKHD (Headway's own method) at the step
  bool turning = false;           ///< its windowed turn test
  bool measured = false;          ///< the step took a corridor as a measurement
  double predicted_sd_deg = 0.0;  ///< √(h P hᵀ): the sd of the model's correction at the step's raw heading
  bool smoothed = true;           ///< the estimate given the whole walk (the smoother), or the steps so far
};

struct StepExplanation {
  std::size_t step = 0, step_count = 0;
  double raw_heading_deg = 0.0;   ///< ξ
  StepDetectionExplained detection;
  std::optional<TurnTestExplained> turn;       ///< when the methods ran (directions given)
  std::optional<SegmentExplained> segment;     ///< when the step is straight
  std::optional<double> ghd_direction_deg;     ///< the corridor direction GHD snapped to
  std::optional<KalmanTraceRow> kalman_update; ///< when the step trained KHD's filter
  std::array<std::optional<MethodAtStep>, kMethodCount> methods;  ///< in kMethods order, when computed
  std::optional<RobustAtStep> robust;
  std::optional<MpfAtStep> mpf;       ///< when MPF ran
};

/// Throws std::out_of_range when `step` is not a step of the analysis.
StepExplanation explain_step(const Analysis& a, std::size_t step);

/// The step being walked at time t_s (seconds on the recording's clock): the first step whose end
/// is at or after t_s; the last step after the walk; −1 when there are no steps.
int step_at_time(const PdrResult& pdr, double t_s);

}  // namespace headway
