// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The figures of one variant of a walk-set evaluation, per dataset and method: what
// `headway-cli evaluate` writes to summary.json and summary.md, and the GUI's Set tab shows.
#include <optional>
#include <string>
#include <vector>

#include "headway/evaluation/set_statistics.hpp"
#include "headway/evaluation/walk_set.hpp"

namespace headway {

/// A method harms a walk where its mean error is above OHD's by more than 30 % and 1 m together
/// (helps: OHD's above its by as much): a change of a few decimetres on a short walk is neither.
inline constexpr double kHarmRatio = 1.3, kHarmMetres = 1.0;

struct MethodSetFigures {
  Method method = Method::ohd;
  std::size_t walks = 0;             ///< walks with a position error
  double mean_of_means_m = 0.0;      ///< the mean of the walks' mean errors
  double median_of_means_m = 0.0;    ///< their median
  double pooled_p75_m = 0.0;         ///< p75 of every reference-point error of the dataset, pooled (the IPIN metric)
  double pooled_p50_m = 0.0, pooled_p90_m = 0.0, pooled_p95_m = 0.0;  ///< the same errors' p50 (CEP), p90, p95 (CE95)
  std::optional<double> median_growth_m_per_100m;  ///< median over walks of error_growth_m_per_100m
  std::size_t growth_walks = 0;                    ///< the walks that have one (10 m walked or more)
  std::size_t best_on = 0;           ///< walks on which this method has the lowest mean among the methods compared
  /// Against the raw heading (do no harm): the walks on which the method is worse than OHD by more
  /// than kHarmRatio and kHarmMetres together (harms), and those on which OHD is worse than it by
  /// as much (helps). Zero for OHD itself.
  std::size_t harms = 0, helps = 0;
  struct HarmedWalk {
    std::string name;     ///< the walk (WalkEntry::name)
    double mean_m = 0.0;  ///< the method's mean error on it
    double ohd_m = 0.0;   ///< OHD's
  };
  std::vector<HarmedWalk> harmed_walks;  ///< the walks it harms, in the set's order
  /// Paired with the baseline: the mean over walks of (this − baseline) walk mean errors, with a
  /// 95 % bootstrap interval that resamples whole groups. Absent for the baseline itself.
  std::optional<MeanInterval> minus_baseline_m;
  std::vector<double> pooled_errors_m;  ///< every reference-point error (for the CDF)
};

struct DatasetFigures {
  std::string dataset;
  std::size_t walks = 0, failed = 0, without_truth = 0;
  std::size_t repeated = 0;  ///< walks that repeat an earlier one (find_repeated_walks), scored too
  std::vector<MethodSetFigures> methods;  ///< in the order asked
};

/// Per dataset (in order of first appearance), then "all" when there are several.
std::vector<DatasetFigures> summarise_walk_set(const std::vector<WalkEntry>& walks, const std::vector<WalkScore>& scores,
                                               const std::vector<Method>& methods, Method baseline,
                                               std::size_t resamples = 10000);

}  // namespace headway
