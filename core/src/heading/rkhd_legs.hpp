// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// RKHD's filter state and passes, shared by the filter and its smoother (heading_smoother.cpp) and the
// assignment of corridors to legs (rkhd_legs.cpp, docs/rkhd.md).
#include <Eigen/Dense>
#include <optional>
#include <span>
#include <vector>

#include "headway/heading/robust_heading.hpp"

namespace headway::rkhd {

// The state: [h, A, B, C, D, E, b]; b is the z-gyro's bias, degrees per second (clockwise).
inline constexpr int kBias = 6;
using StateVec = Eigen::Matrix<double, 7, 1>;
using StateMat = Eigen::Matrix<double, 7, 7>;
using StateRow = Eigen::Matrix<double, 1, 7>;

// What the passes share: per step, the gyro's rotation since the last step, the heading's process
// variance, whether the compass is a measurement, and the compass's variance.
struct StepInputs {
  std::vector<double> rotation_deg, process_var, compass_var;
  std::vector<double> dt_s;  ///< seconds since the previous step (0 without step times): the bias's lever
  std::vector<bool> compass_ok;
  double jitter_var = 0.0;  ///< the compass's gait jitter² at the last step (estimated or the option's), deg²
  std::size_t pauses = 0, disturbed = 0;
};

struct Pass {
  std::vector<StateVec> x_pred, x_filt, x_smooth;
  std::vector<StateMat> p_pred, p_filt, p_smooth;
  std::vector<bool> matched;
  std::vector<double> dt_s;  ///< the bias's lever into the heading at each step (0: none)
  std::size_t compass_updates = 0, corridor_updates = 0, downweighted = 0;
  double nis_sum = 0.0;
};

// A leg: a run of straight steps [first, last] whose smoothed heading stays within leg_bend_deg of
// its first.
struct Leg {
  std::size_t first = 0, last = 0;
  double mean_deg = 0.0;  ///< the circular mean of its smoothed heading
};

// What a leg's deviation ν from its corridor says for the corridor against a leg at any angle: the
// log of share · N(ν; 0, var) over (1 − share) / spacing, the spacing of the directions being the
// range a leg at any angle falls in about its nearest corridor (90° for four directions).
struct LegEvidence {
  double share = 1.0, spacing_deg = 90.0;
  /// Above 0 where the corridor is the likelier (a deviation ν of variance var, degrees²).
  double log_ratio(double nu, double var) const;
};

LegEvidence leg_evidence(std::span<const double> directions, const RobustHeadingOptions& o);

// The first assignment, on the gyro and compass alone: the compass's offset A is fitted to all the
// legs at once, each leg either on its corridor (its mean heading + A within leg_sd of it) or at any
// angle, A with its prior; a leg takes its corridor where that is the likelier of the two at the best
// A. Where the mixture, A integrated over its prior, explains the legs no better than legs that are
// all at any angle, no leg takes a corridor (the fused heading stands: a mall's atrium, a walk the
// corridors do not describe). Legs fitted one at a time, the first leg within the gate would teach the
// offset and the others follow it.
std::vector<std::optional<double>> first_assignment(const std::vector<Leg>& legs, std::size_t n,
                                                    std::span<const double> directions, const RobustHeadingOptions& o,
                                                    std::size_t* legs_rejected);

// The legs of a smoothed pass: runs of straight steps whose smoothed heading stays within
// leg_bend_deg of their first (a gentle bend onto a diagonal is below the turn detector's threshold).
std::vector<Leg> legs_of(const Pass& s, const std::vector<bool>& turning, const RobustHeadingOptions& o);

// The corridor each leg takes from a smoothed pass (after the first assignment).
std::vector<std::optional<double>> assign(const Pass& s, const StepInputs& in, const std::vector<bool>& turning,
                                          std::span<const double> directions, const RobustHeadingOptions& o,
                                          std::size_t* legs_rejected);

}  // namespace headway::rkhd
