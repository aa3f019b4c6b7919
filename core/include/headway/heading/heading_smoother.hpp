// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// RKHD's single model (RkhdModel::filter, the default form): one Kalman filter whose state holds the
// heading h, the five coefficients c = [A…E] of the paper's compass error model (eq. 4) and the
// z-gyro's bias b (°/s), x = [h, A, B, C, D, E, b]ᵀ, degrees; h is kept unwrapped, so a smoother never
// crosses 0°/360°. Why each part: docs/rkhd.md; the figures that chose them: docs/decisions.md.
// - Propagation, step to step: h ← h + (the gyro's integrated yaw between the steps) − b·Δt, with variance
//   gyro_sd² + (gyro_scale_sd · rotation)², plus pause_sd² · (seconds beyond pause_after_s) when the
//   walker stood still (a z-gyro does not measure the heading while the phone is handled); c is a
//   slow random walk (process_sd² a step).
// - The compass: ξ = h − h(ξ) c + jitter, the row [1, −h(ξ)], variance jitter² (estimated from the
//   walk). Not while turning (the phone's fused heading lags the gyro) nor where the compass's change
//   over the last steps disagrees with the gyro's (a local magnetic disturbance). An implausible
//   innovation (ν²/S above nis_gate) is not thrown away but down-weighted until it sits on the gate
//   (a robust, Huber-like update): a gyro that went astray is pulled back by a run of them, a single
//   outlier moves little.
// - The corridor: d = h + the walker's deviation from its axis, variance corridor_sd².
//   Offline (smoother on) the corridors are assigned leg by leg (a leg: a run of straight steps):
//   a leg takes the corridor nearest to its smoothed heading when, without the leg's own corridor
//   evidence (the "cavity": the smoothed heading with that evidence divided out), it lies within the
//   gate and its ν²/(P + corridor_sd²) is below nis_gate. A leg that fails keeps the gyro-carried,
//   model-corrected compass. The assignment starts from the gyro and compass alone and is iterated
//   (forward filter, Rauch–Tung–Striebel backward pass, re-assignment) until it no longer changes,
//   so a corridor seen after a turn corrects the steps before it.
//   Real time (smoother off, for teaching) a straight step is matched at once on the predicted
//   heading, with the same gate and NIS test, and the output is the forward filter's.
#include <span>

#include "headway/heading/robust_heading.hpp"

namespace headway {

/// RKHD as the single filter (RobustHeadingOptions::model == RkhdModel::filter). `step_t_s`, when
/// given, is each step's time (the pause rule needs it); `gyro_yaw_deg` as for run_robust_heading.
RobustHeadingResult run_rkhd_filter(std::span<const double> raw_heading_deg, std::span<const double> gyro_z_sum_deg,
                                    std::span<const double> directions_deg, const RobustHeadingOptions& options,
                                    std::span<const double> gyro_yaw_deg, std::span<const double> step_t_s);

}  // namespace headway
