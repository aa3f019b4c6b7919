// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// RKHD, Headway's own robust heading method (not in the paper). It keeps the paper's five-term
// compass error model and its Kalman filter, and changes what breaks on real walks:
//   1. turns: the z-gyro summed over a window of steps, with hysteresis (a turn begins above
//      turn_on, ends below turn_off), so gradual turns, U-turns and circles are found where eq. 7,
//      one step at a time, misses them;
//   2. training: a straight step is a measurement only when its heading lies within the gate of a
//      corridor AND the normalised innovations (of the heading, and of the model) are plausible
//      (below nis_gate): a diagonal crossing or an open hall is not forced onto the nearest corridor;
//   3. learning: one filter over the whole walk, never reset at a turn, so the model gathers
//      headings from several corridors and becomes well conditioned. Its R is the gait jitter plus
//      the walker's deviation from the corridor's axis (jitter² + corridor_sd², not 1e-4), the
//      jitter estimated from the walk (the compass's step-to-step change against the gyro's); q a
//      slow drift. A local magnetic disturbance is not a function of heading and must not be
//      learned: a step whose compass heading changed over the last few steps by more than the gyro
//      says is not a measurement, and a run of steps that are rejected or fall outside every
//      corridor's gate inflates P (up to the prior), so the filter re-learns;
//   4. correction only where supported: the model's δ = h x corrects the compass where
//      √(h P hᵀ) < support_sd; elsewhere the compass counts as uncorrected (compass_sd_unsupported);
//   5. consistency: the normalised innovation squared (NIS) of the accepted updates, about 1 when
//      R and q are right;
//   6. the heading itself is a scalar Kalman filter carried from step to step by the gyro (its
//      integrated yaw between the steps), updated by the corrected compass (variance jitter² +
//      h P hᵀ; not while turning, when the phone's fused heading lags the gyro; skipped when its
//      innovation is implausible, and a run of such restarts the heading from the compass) and by
//      the matched corridor (variance corridor_sd²: on the shared recordings the corridor is the
//      strongest evidence there is, GHD beats LHD and KHD on every one). Right after a turn the
//      heading is the previous one plus the turn, not the lagging compass.
#include <array>
#include <optional>
#include <string>
#include <span>
#include <vector>

#include "headway/heading/heading_error_model.hpp"

namespace headway {

/// RKHD's two forms: `rules`, the rule-based filter described above, and `filter`, the single
/// model of heading_smoother.hpp, the default: chosen by leave-one-group-out cross-validation on
/// the 30 benchmark walks (all 15 folds chose it over `rules`: IPIN 3.27 m against 3.49, MS 3.70 m
/// against 4.41, mean of the walks' mean errors; docs/rkhd.md, docs/decisions.md).
enum class RkhdModel { rules, filter };

const char* to_string(RkhdModel m);                                   ///< "rules" or "filter"
std::optional<RkhdModel> parse_rkhd_model(const std::string& name);  ///< nullopt for any other name

struct RobustHeadingOptions {
  RkhdModel model = RkhdModel::filter;
  bool smoother = true;              ///< filter: forward-backward (RTS) with leg-wise corridors; off: real time
  /// filter: a step interval beyond this is a pause … (3 s and 3°/√s chosen by leave-one-group-out
  /// cross-validation with K and the stride threshold, every fold: a walker stands at a mark for tens
  /// of seconds and handles the phone there, while the intervals of a turn on the spot, 1–2 s, are
  /// steps; docs/rkhd.md, docs/decisions.md)
  double pause_after_s = 3.0;
  double pause_sd_deg = 3.0;         ///< … adding pause_sd² per second of it to the heading's variance, deg²/s
  int association_passes = 5;        ///< filter: at most this many re-assignments of the corridors
  double leg_bend_deg = 10.0;        ///< filter: a leg ends where its heading has bent this far from its start
  int turn_window_steps = 3;         ///< the gyro is summed over steps i−w … i+w
  double turn_on_deg = 30.0;         ///< a turn begins when |Σ SGyr| over the window exceeds this
  double turn_off_deg = 15.0;        ///< and ends when it falls below this
  int settle_steps = 0;              ///< straight steps after a turn not used (the gyro carries the heading
                                     ///< through the turn; the compass's lag is caught by the consistency check)
  double gate_deg = 25.0;            ///< largest |corridor − corrected heading| for a measurement
  double nis_gate = 9.0;             ///< largest ν²/S (3σ) for a measurement
  double jitter_sd_deg = 3.0;        ///< gait jitter: R = jitter_sd², deg² (the start, with estimate_jitter)
  double process_sd_deg = 0.05;      ///< drift of the coefficients per step: q = process_sd², deg²
  double prior_sd_offset_deg = 30.0; ///< prior sd of A (a constant offset may be large)
  double prior_sd_trig_deg = 5.0;    ///< prior sd of B…E
  double support_sd_deg = 4.0;       ///< correct only where √(h P hᵀ) is below this
  int disturbance_run = 4;           ///< this many rejected or out-of-gate straight steps in a row …
  double inflation = 4.0;            ///< … multiply P by this
  double corridor_sd_deg = 2.0;      ///< walkers' deviation from a matched corridor's axis, degrees
  int consistency_window_steps = 4;  ///< compass and gyro compared over this many steps …
  double consistency_deg = 10.0;     ///< … a larger disagreement marks a magnetic disturbance
  bool gyro_propagation = true;      ///< the heading is carried from step to step by the gyro (point 6)
  double gyro_sd_per_step_deg = 0.5; ///< the gyro's heading noise per step (bias, integration, sway), degrees
  double gyro_scale_sd = 0.03;       ///< and its scale error: a fraction of the rotation measured
  double gyro_bias_prior_sd_dps = 0.5;  ///< filter: prior sd of the z-gyro's bias, °/s, a state of its own (0: none)
  double gyro_bias_drift_sd_dps = 0.005;///< filter: the bias's random walk, °/s per √s
  int compass_rejections_reset = 6;  ///< this many compass rejections in a row re-start the heading from it
  double compass_sd_unsupported_deg = 10.0;  ///< the raw compass's error where the model is not supported
  bool estimate_jitter = true;       ///< R from the walk itself: the compass's step-to-step change against the
                                     ///< gyro's over the last straight steps (robust: 1.4826 · median |·| / √2)
  int jitter_window_steps = 50;      ///< the straight steps the estimate looks back on (jitter_sd_deg until 10)
  double jitter_floor_deg = 0.5;     ///< the estimate is kept in [floor, 10°]
  bool operator==(const RobustHeadingOptions&) const = default;
};

struct RobustHeadingResult {
  std::vector<bool> turning;
  std::vector<double> heading_deg;              ///< [0, 360)
  std::vector<std::optional<double>> delta_deg; ///< heading − raw where a correction applies (the model is
                                                ///< supported, or a corridor was matched); empty where the
                                                ///< heading is the gyro-carried raw compass alone
  std::vector<bool> measured;                   ///< the step updated the filter
  std::vector<double> predicted_sd_deg;         ///< √(h P hᵀ) at the step's heading, after it
  std::size_t updates = 0, rejected = 0, inflations = 0, disturbed = 0;
  double nis_mean = 0.0;                        ///< over the accepted updates (≈ 1 when consistent)
  double jitter_sd_deg = 0.0;                   ///< √R at the end of the walk (estimated, or the option's)
  HeadingErrorCoefficients final_state;
  /// The single filter's state [h, A, B, C, D, E] (degrees) and the diagonal of its covariance
  /// (degrees²) at every step, smoothed when the smoother is on; empty for the rules model, whose
  /// filters restart by segment. The GUI's Kalman plots and rkhd_trace.csv draw them.
  std::vector<std::array<double, 6>> state_deg, variance_deg2;
  /// The filter's estimate of the z-gyro's bias at every step, °/s clockwise (0 without the bias state).
  std::vector<double> gyro_bias_dps;
};

/// `gyro_yaw_deg`, when given, is the gyro's integrated yaw at each step (Step::gyro_yaw_deg): its
/// differences carry the heading from step to step. Without it the rotation between two steps is
/// taken as half of each one's SGyr (which misses any turn between steps that are not contiguous).
/// `step_t_s`, when given, is each step's time (the filter's pause rule).
RobustHeadingResult run_robust_heading(std::span<const double> raw_heading_deg, std::span<const double> gyro_z_sum_deg,
                                       std::span<const double> directions_deg, const RobustHeadingOptions& options = {},
                                       std::span<const double> gyro_yaw_deg = {}, std::span<const double> step_t_s = {});

/// The turning steps of RKHD alone (point 1), for tests and plots.
std::vector<bool> robust_turning_steps(std::span<const double> gyro_z_sum_deg, const RobustHeadingOptions& options = {});

}  // namespace headway
