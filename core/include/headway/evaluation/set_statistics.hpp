// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Statistics over a set of walks: the figures that compare methods on a dataset, the paired
// bootstrap that gives a comparison its uncertainty, and leave-one-group-out cross-validation
// that chooses a parameter without scoring it on the walks it was chosen on.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace headway {

/// Median (the mean of the middle two for an even count). NaN for an empty set.
double median(std::vector<double> values);

/// The empirical cumulative distribution: the sorted values and, for each, the fraction of
/// values at or below it (i/n for the i-th of n, 1-based).
struct Cdf {
  std::vector<double> value, fraction;
};
Cdf empirical_cdf(std::vector<double> values);

/// A mean with a two-sided 95 % bootstrap percentile interval.
struct MeanInterval {
  double mean = 0.0, low = 0.0, high = 0.0;
  std::size_t resamples = 0;
  std::size_t groups = 0;        ///< distinct groups among the values
  bool walks_resampled = false;  ///< fewer than kLeastBootstrapGroups groups: walks were resampled instead
  /// False where the interval says nothing (a single value, or every resample the same): it is
  /// then not to be shown as an interval.
  bool informative() const { return resamples > 0 && high > low; }
};

/// Below this many groups a group bootstrap has too few distinct resamples to give an interval
/// (with 2 groups, 3 distinct means): the walks are resampled instead, and the tables say so.
inline constexpr std::size_t kLeastBootstrapGroups = 5;

/// The mean of per-walk `values` with a percentile bootstrap interval in which whole groups are
/// resampled (walks of one group are not independent: same route, floor or walker). Each
/// resample draws as many groups as there are, with replacement, and takes the mean over the
/// walks of the drawn groups. Deterministic for a seed. Throws std::invalid_argument when
/// `values` and `groups` differ in length or are empty.
MeanInterval bootstrap_group_mean(std::span<const double> values, std::span<const std::string> groups,
                                  std::size_t resamples = 10000, std::uint64_t seed = 20161);

/// bootstrap_group_mean where the values come from at least kLeastBootstrapGroups groups, else
/// the same bootstrap over the walks themselves (walks_resampled set).
MeanInterval bootstrap_mean(std::span<const double> values, std::span<const std::string> groups,
                            std::size_t resamples = 10000, std::uint64_t seed = 20161);

/// Leave-one-group-out cross-validation of a parameter with `candidates` values.
/// `score[c][w]` is walk w's error with candidate c (lower is better; NaN where the walk has no
/// score). For each group g, the candidate chosen is the one with the lowest criterion over the
/// walks of the other groups; the criterion is the mean over the datasets present of each
/// dataset's mean walk score (so a large dataset does not outvote a small one). The
/// cross-validated score of a walk is its score under the candidate chosen without its group.
struct CrossValidation {
  struct Fold {
    std::string group;
    std::size_t chosen = 0;  ///< candidate index
  };
  std::vector<Fold> folds;                 ///< one per group, in order of first appearance
  std::vector<double> walk_score;          ///< cross-validated, per walk (NaN where none)
  std::size_t in_sample_best = 0;          ///< the candidate with the lowest criterion on every walk
  std::vector<double> criterion;           ///< per candidate, over every walk
  std::vector<double> in_sample_walk_score;  ///< per walk, under the in-sample best
};
CrossValidation leave_one_group_out(const std::vector<std::vector<double>>& score, std::span<const std::string> groups,
                                    std::span<const std::string> datasets);

/// The criterion of leave_one_group_out over the walks where `use[w]` holds: the mean over the
/// datasets of each dataset's mean walk score (NaN scores skipped). NaN when no walk counts.
double balanced_mean(std::span<const double> score, std::span<const std::string> datasets, const std::vector<bool>& use);

}  // namespace headway
