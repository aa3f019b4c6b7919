// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The four heading methods of the paper, per step:
//   OHD  the raw heading ξ (the phone's "original direction sensor");
//   GHD  map-aided (section 3.1): a straight step takes the corridor direction nearest to ξ;
//   LHD  least squares (section 3.2): the five-term model fitted on each straight segment's
//        first N steps, then applied to the segment's later straight steps;
//   KHD  Kalman filter (section 3.3): the same model learned by HeadingKalman on those steps.
//
// Departures from the paper's Appendix A, on purpose (see README, "Departures from the paper"):
//   - its X(5)*cos(2*ori(i)) lacks the degree-to-radian conversion: all terms use radians here;
//   - its arithmetic means and differences break across 0°/360° (the paper's own walk has a 0°
//     corridor): the training mean is a circular mean, differences are wrapped to (−180, 180];
//   - its "Sgyr(i) < 10" needs an absolute value: a turn is |SGyr| > T (eq. 7);
//   - its sentinel sigma = 1000 becomes "no correction" (an empty delta);
//   - its 9-step window against the text's 10 steps becomes the parameter N, default 10.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "headway/heading/heading_error_model.hpp"

namespace headway {

/// Parameters with the paper's defaults.
struct HeadingMethodOptions {
  double turn_threshold_deg = 10.0;  ///< T of eq. 7, degrees of accumulated z-gyro per step
  std::size_t train_steps = 10;      ///< N, training steps per straight segment
  double gate_deg = 15.0;            ///< G, most |wrap(d − m)| for a segment to be fitted
  double kf_p0 = 1000.0;             ///< initial P diagonal, deg²
  double kf_q = 1e-4;                ///< process noise per update, deg²
  double kf_r = 1e-4;                ///< measurement noise, deg²
  bool operator==(const HeadingMethodOptions&) const = default;
};

/// Throws std::invalid_argument naming the bad value.
void validate(const HeadingMethodOptions& o);
/// Each direction finite and in [0, 360), at least one. Throws std::invalid_argument.
void validate_directions(std::span<const double> directions_deg);

/// The direction of `directions_deg` nearest to `heading_deg` (smallest |wrap(d − h)|; the first
/// of equals).
double nearest_direction_deg(std::span<const double> directions_deg, double heading_deg);

/// Paper eq. 7: step i turns when |s_i| > T and (i = 0 or s_i · s_{i−1} > 0).
std::vector<bool> turning_steps(std::span<const double> gyro_z_sum_deg, double threshold_deg);

struct StraightSegment {
  std::size_t first_step = 0, last_step = 0;  ///< inclusive; every step between is straight
  std::vector<std::size_t> training_steps;    ///< its first N straight steps (fewer if it is short)
  std::optional<double> mean_heading_deg;     ///< m, once N training steps are reached
  std::optional<double> direction_deg;        ///< d nearest to m, once N training steps are reached
  bool fitted = false;                        ///< |wrap(d − m)| < G
  HeadingErrorCoefficients lhd, khd;          ///< the fits (zero when not fitted)
};

/// One Kalman update of a segment's training: the data of the paper's Figures 6 and 7.
struct KalmanTraceRow {
  std::size_t segment = 0, step = 0, update = 0;  ///< update counts from 1 within the segment
  double xi_deg = 0.0;                            ///< ξ, the step's raw heading
  double measurement_deg = 0.0;                   ///< z = FPH − OriH (eq. 14): the corridor minus ξ
  Eigen::Matrix<double, 5, 1> p_diagonal_before;  ///< diag P after the prediction P + q I, before the update
  Eigen::Matrix<double, 5, 1> p_diagonal;         ///< diag P after the update
  Eigen::Matrix<double, 5, 1> gain;               ///< K = P hᵀ / (h P hᵀ + r)
  HeadingErrorCoefficients x_before;              ///< the coefficients before the update
  double innovation_deg = 0.0;                    ///< z − h x before the update
  double innovation_variance = 0.0;               ///< h P hᵀ + r
  HeadingErrorCoefficients x;                     ///< after the update
};

struct HeadingMethodsResult {
  std::vector<bool> turning;
  std::vector<int> segment;  ///< index into segments, −1 for a turning step
  std::vector<double> ohd_deg, ghd_deg, lhd_deg, khd_deg;
  std::vector<std::optional<double>> lhd_delta_deg, khd_delta_deg;  ///< empty where no correction
  std::vector<StraightSegment> segments;
  std::vector<KalmanTraceRow> kf_trace;
};

/// The four methods one step at a time, as a live walk brings the steps: every step depends only on
/// the steps up to it (eq. 7's turn test looks back one step, a segment is fitted at its N-th
/// straight step), so run_heading_methods is this run over the walk.
class HeadingMethodsRun {
 public:
  /// Throws std::invalid_argument on bad options or directions.
  HeadingMethodsRun(std::vector<double> directions_deg, const HeadingMethodOptions& options);
  /// The next step's raw heading ξ and SGyr; throws std::invalid_argument when one is not finite.
  void add_step(double raw_heading_deg, double gyro_z_sum_deg);
  /// Every step so far (its kf_trace row's `step` counts from the walk's first step).
  const HeadingMethodsResult& result() const { return r_; }
  HeadingMethodsResult take() { return std::move(r_); }

 private:
  std::vector<double> directions_, xi_;
  HeadingMethodOptions o_;
  HeadingMethodsResult r_;
  double previous_sgyr_ = 0.0;
  bool segment_open_ = false;
};

/// Runs OHD, GHD, LHD and KHD on per-step raw headings ξ and accumulated z-gyro SGyr (degrees).
/// Throws std::invalid_argument on bad options, directions, or inputs of different length.
HeadingMethodsResult run_heading_methods(std::span<const double> raw_heading_deg,
                                         std::span<const double> gyro_z_sum_deg,
                                         std::span<const double> directions_deg,
                                         const HeadingMethodOptions& options = {});

/// LHD's fit: the least-squares solution of H x = z, the minimum-norm one when H is rank
/// deficient, by a complete orthogonal decomposition (never the normal equations).
HeadingErrorCoefficients fit_least_squares(std::span<const double> xi_deg, std::span<const double> z_deg);

}  // namespace headway
