// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// RKHD, Headway's own robust heading method (not in the paper): one Kalman filter whose state holds
// the heading h, the five coefficients c = [A…E] of the paper's compass error model (eq. 4) and the
// z-gyro's bias b (°/s), x = [h, A, B, C, D, E, b]ᵀ, degrees; h is kept unwrapped, so a smoother never
// crosses 0°/360°. Why each part: docs/rkhd.md; the figures that chose them: docs/decisions.md.
// Implemented in core/src/heading/heading_smoother.cpp.
// - Turns: the z-gyro summed over a window of steps, with hysteresis (a turn begins above turn_on,
//   ends below turn_off), so gradual turns, U-turns and circles are found where eq. 7, one step at a
//   time, misses them (robust_turning_steps).
// - Propagation, step to step: h ← h + (the gyro's integrated yaw between the steps) − b·Δt, with variance
//   gyro_sd² + (gyro_scale_sd · rotation)², plus pause_sd² · (seconds beyond pause_after_s) when the
//   walker stood still (a z-gyro does not measure the heading while the phone is handled); c is a
//   slow random walk (process_sd² a step).
// - The compass: ξ = h − h(ξ) c + jitter, the row [1, −h(ξ)], variance jitter² (estimated from the
//   walk: the compass's step-to-step change against the gyro's). Not while turning (the phone's fused
//   heading lags the gyro) nor where the compass's change over the last steps disagrees with the
//   gyro's (a local magnetic disturbance). An implausible innovation (ν²/S above nis_gate) is not
//   thrown away but down-weighted until it sits on the gate (a robust, Huber-like update): a gyro that
//   went astray is pulled back by a run of them, a single outlier moves little.
// - The corridor: d = h + the walker's deviation from its axis, variance corridor_sd².
//   Offline (smoother on) the corridors are assigned leg by leg (a leg: a run of straight steps):
//   a leg takes the corridor nearest to its smoothed heading when, without the leg's own corridor
//   evidence (the "cavity": the smoothed heading with that evidence divided out), it lies within the
//   gate, its ν²/(P + corridor_sd²) is below nis_gate, and the corridor explains it better than a leg
//   at any angle (corridor_share · N(ν; 0, P + leg_sd²) against (1 − corridor_share) / the spacing
//   of the directions). A leg that fails keeps the gyro-carried, model-corrected compass. The first
//   assignment, on the gyro and compass alone, fits the compass's offset to all the legs at once as
//   a mixture of legs on corridors and legs at any angle, and takes no corridor at all where that
//   mixture explains the walk no better than legs at any angle: the fused heading is the fallback.
//   The assignment is then iterated (forward filter, Rauch–Tung–Striebel backward pass,
//   re-assignment) until it no longer changes, so a corridor seen after a turn corrects the steps
//   before it.
//   Real time (smoother off, for teaching and live walks) a straight step is matched at once on the
//   predicted heading, with the same gate and NIS test, the turn test's window is the 2w + 1 steps up
//   to the step instead of centred on it, and the output is the forward filter's: nothing depends on
//   a later step (RobustHeadingFilter runs it step by step).
#include <array>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "headway/heading/heading_error_model.hpp"

namespace headway {

struct RobustHeadingOptions {
  bool smoother = true;              ///< forward-backward (RTS) with leg-wise corridors; off: real time
  /// A step interval beyond this is a pause … (3 s and 3°/√s chosen by leave-one-group-out
  /// cross-validation with K and the stride threshold, every fold: a walker stands at a mark for tens
  /// of seconds and handles the phone there, while the intervals of a turn on the spot, 1–2 s, are
  /// steps; docs/rkhd.md, docs/decisions.md)
  double pause_after_s = 3.0;
  double pause_sd_deg = 3.0;         ///< … adding pause_sd² per second of it to the heading's variance, deg²/s
  int association_passes = 5;        ///< at most this many re-assignments of the corridors
  double leg_bend_deg = 10.0;        ///< a leg ends where its heading has bent this far from its start
  int turn_window_steps = 3;         ///< the gyro is summed over steps i−w … i+w (in real time i−2w … i)
  double turn_on_deg = 30.0;         ///< a turn begins when |Σ SGyr| over the window exceeds this
  double turn_off_deg = 15.0;        ///< and ends when it falls below this
  double gate_deg = 25.0;            ///< largest |corridor − heading| for a corridor to be matched
  double nis_gate = 9.0;             ///< largest ν²/S (3σ) of a measurement before it is down-weighted or refused
  double jitter_sd_deg = 3.0;        ///< the compass's gait jitter: its variance jitter_sd², deg² (the start, with estimate_jitter)
  double process_sd_deg = 0.05;      ///< drift of the coefficients per step: q = process_sd², deg²
  double prior_sd_offset_deg = 10.0; ///< prior sd of A, the compass's constant offset
  double prior_sd_trig_deg = 5.0;    ///< prior sd of B…E
  double corridor_sd_deg = 4.0;      ///< walkers' deviation from a matched corridor's axis a step, degrees
  /// The prior probability that a straight leg follows a corridor; the other legs cross halls and atria
  /// at any angle (on the MS floors about half of the truth's leg length lies within 10° of a listed
  /// direction, a quarter more than 20° off). A leg takes its corridor only where that explains its
  /// heading better than a leg at any angle would; 1: every leg within the gate (the gate and NIS alone).
  double corridor_share = 0.5;
  /// The spread of a leg's mean heading about its corridor: the walker's line in the corridor and the
  /// compass's error that changes from place to place, which a leg's many steps do not average out.
  double leg_sd_deg = 8.0;
  int consistency_window_steps = 4;  ///< compass and gyro compared over this many steps …
  double consistency_deg = 10.0;     ///< … a larger disagreement marks a magnetic disturbance
  bool gyro_propagation = true;      ///< the gyro carries the heading from step to step; off: the compass alone
  double gyro_sd_per_step_deg = 0.5; ///< the gyro's heading noise per step (bias, integration, sway), degrees
  double gyro_scale_sd = 0.03;       ///< and its scale error: a fraction of the rotation measured
  double gyro_bias_prior_sd_dps = 0.5;  ///< prior sd of the z-gyro's bias, °/s, a state of its own (0: none)
  double gyro_bias_drift_sd_dps = 0.005;///< the bias's random walk, °/s per √s
  bool estimate_jitter = true;       ///< the jitter from the walk itself: the compass's step-to-step change against
                                     ///< the gyro's over the last straight steps (robust: 1.4826 · median |·| / √2)
  int jitter_window_steps = 50;      ///< the straight steps the estimate looks back on (jitter_sd_deg until 10)
  double jitter_floor_deg = 0.5;     ///< the estimate is kept in [floor, 10°]
  /// The compass's error that is neither white nor in the model: a local magnetic field, the phone's
  /// attitude in the hand, staying for a few steps. Added to the jitter in the compass's variance
  /// (R = jitter² + place_sd²), so that a leg's many readings do not count as many independent ones
  /// and the gyro carries the heading across a turn where the compass's error changes with the heading.
  /// 10°: on the 485 MS traces the raw heading's error left by each walk's own five-term model has an sd
  /// of 9° a step, correlated 0.58 from one step to the next; held out by floor or trial the sweep
  /// over 0–20° chose 10° on 14 of 15 folds (docs/decisions.md).
  double compass_place_sd_deg = 10.0;
  bool operator==(const RobustHeadingOptions&) const = default;
};

struct RobustHeadingResult {
  std::vector<bool> turning;
  std::vector<double> heading_deg;              ///< [0, 360)
  std::vector<std::optional<double>> delta_deg; ///< heading − raw compass at every step (optional as the
                                                ///< paper's LHD and KHD deltas are, which some steps lack)
  std::vector<bool> measured;                   ///< the step took a corridor as a measurement
  std::vector<double> predicted_sd_deg;         ///< √(h P hᵀ): the sd of the model's correction at the step's raw heading
  std::size_t updates = 0;                      ///< corridor measurements
  std::size_t rejected = 0;                     ///< compass readings down-weighted, and legs refused their corridor
  std::size_t pauses = 0;                       ///< step intervals beyond pause_after_s
  std::size_t disturbed = 0;                    ///< straight steps whose compass disagreed with the gyro
  double nis_mean = 0.0;                        ///< over the compass and corridor updates (≈ 1 when consistent)
  double jitter_sd_deg = 0.0;                   ///< the compass's jitter at the end of the walk (estimated, or the option's)
  HeadingErrorCoefficients final_state;         ///< the model's coefficients at the last step
  /// The filter's state [h, A, B, C, D, E] (degrees) and the diagonal of its covariance (degrees²)
  /// at every step, smoothed when the smoother is on. The GUI's Kalman plots and rkhd_trace.csv draw them.
  std::vector<std::array<double, 6>> state_deg, variance_deg2;
  /// The filter's estimate of the z-gyro's bias at every step, °/s clockwise (0 without the bias state).
  std::vector<double> gyro_bias_dps;
};

/// `gyro_yaw_deg`, when given, is the gyro's integrated yaw at each step (Step::gyro_yaw_deg): its
/// differences carry the heading from step to step. Without it the rotation between two steps is
/// taken as half of each one's SGyr (which misses any turn between steps that are not contiguous).
/// `step_t_s`, when given, is each step's time (the pause rule needs it).
RobustHeadingResult run_robust_heading(std::span<const double> raw_heading_deg, std::span<const double> gyro_z_sum_deg,
                                       std::span<const double> directions_deg, const RobustHeadingOptions& options = {},
                                       std::span<const double> gyro_yaw_deg = {}, std::span<const double> step_t_s = {});

/// RKHD at one step of a real-time run: what run_robust_heading gives at that step with the smoother off.
struct RobustHeadingStep {
  double heading_deg = 0.0;  ///< [0, 360)
  double delta_deg = 0.0;    ///< heading − raw compass
  bool turning = false, measured = false;
  double predicted_sd_deg = 0.0;
  std::array<double, 6> state_deg{}, variance_deg2{};  ///< [h, A…E] and the covariance's diagonal
  double gyro_bias_dps = 0.0;
  double jitter_sd_deg = 0.0;  ///< the compass's jitter estimated so far
};

/// RKHD in real time, one step at a time as a live walk brings them: the same filter as
/// run_robust_heading with the smoother off, whose every step it gives equal.
class RobustHeadingFilter {
 public:
  /// Throws std::invalid_argument for options out of range, bad directions or the smoother on.
  RobustHeadingFilter(std::vector<double> directions_deg, const RobustHeadingOptions& options);
  ~RobustHeadingFilter();
  RobustHeadingFilter(const RobustHeadingFilter&) = delete;
  RobustHeadingFilter& operator=(const RobustHeadingFilter&) = delete;
  /// The next step: its raw heading ξ, SGyr, the gyro's integrated yaw and its time (Step's fields).
  RobustHeadingStep add_step(double raw_heading_deg, double gyro_z_sum_deg, double gyro_yaw_deg, double t_s);
  std::size_t steps() const;
  /// Every step so far, as run_robust_heading gives them with the smoother off.
  RobustHeadingResult result() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

/// RKHD's turning steps alone (the windowed turn test), for tests and plots.
std::vector<bool> robust_turning_steps(std::span<const double> gyro_z_sum_deg, const RobustHeadingOptions& options = {});

}  // namespace headway
