// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Accuracy metrics (defined in words and formulas in the README, "Metrics").
#include <optional>
#include <span>
#include <vector>

#include "headway/heading/heading_methods.hpp"
#include "headway/pdr/pdr.hpp"
#include "headway/io/recording.hpp"

namespace headway {

/// Summary statistics of a set of errors e_1..e_n:
/// min, mean = Σe/n, max, std = sqrt(Σ(e − mean)²/n) (population), rmse = sqrt(Σe²/n),
/// p75 = the 75th percentile, linear between order statistics (rank 0.75·(n−1)).
struct ErrorStats {
  std::size_t count = 0;
  double min = 0.0, mean = 0.0, max = 0.0, std = 0.0, rmse = 0.0, p75 = 0.0;
};
ErrorStats error_stats(std::vector<double> errors);

/// The q-quantile (q in [0, 1]) of sorted values, linear between order statistics at rank
/// q·(n−1) (NumPy's and R's type 7); NaN when there are none.
double quantile_of_sorted(std::span<const double> sorted, double q);

/// How fast a walk's error grows with the distance walked: the least-squares slope through the
/// origin (the start is given, so its error is zero) of the errors e_i against the distance walked
/// along the truth to each point d_i, Σ d_i e_i / Σ d_i², in metres per 100 m walked. The error
/// accumulation gradient of PDR benchmarking (the PDR Benchmark Standardization Committee's EAG),
/// taken over distance rather than time. None when fewer than two points or under 10 m walked.
std::optional<double> error_growth_m_per_100m(std::span<const double> errors_m, std::span<const double> walked_m);

/// The distance walked along the truth, from its first point, to each truth point after `t0_s`
/// (the points position_errors_m scores).
std::vector<double> truth_walked_m(std::span<const TruthPoint> truth, double t0_s);

/// A trajectory in time: the start point at the start time, then the position after each
/// integrated step at the step's end time.
struct TimedTrack {
  std::vector<double> t_s, x_m, y_m;
};
TimedTrack timed_track(const PdrResult& pdr, const Track& track);

/// Position at time t, linear between the track's points; before the first point the first,
/// after the last the last.
std::pair<double, double> position_at(const TimedTrack& track, double t_s);

/// Euclidean distance between the track, interpolated at each truth point's time, and the truth
/// point; only truth points after the track's start time count (the point the walk starts from
/// is not scored: its error is zero by construction, and counting it only dilutes the mean).
std::vector<double> position_errors_m(const TimedTrack& track, std::span<const TruthPoint> truth);

/// Heading errors against the truth's own direction: for each integrated step whose peak lies
/// between two consecutive truth points and at least `margin_s` from both (away from the corners,
/// where the path between marks is not straight), |wrap(h_i − bearing from one mark to the
/// next)|. Truth points closer than `min_leg_m` are skipped over (their bearing is noise).
std::vector<double> heading_errors_vs_truth_deg(const PdrResult& pdr, std::span<const TruthPoint> truth,
                                                std::span<const double> heading_deg, double margin_s = 1.5,
                                                double min_leg_m = 2.0);

/// Heading errors |wrap(h_i − d)| over the straight steps of a matched segment.
struct SegmentHeadingError {
  std::size_t segment = 0;
  double direction_deg = 0.0;
  std::size_t steps = 0;
  double mean_abs_deg = 0.0, max_abs_deg = 0.0, min_abs_deg = 0.0;
};
/// One entry per segment that has a matched direction (fitted).
std::vector<SegmentHeadingError> segment_heading_errors(const HeadingMethodsResult& r,
                                                        std::span<const double> heading_deg);

}  // namespace headway
