// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Evaluating every method on a set of walks, under one or several option variants (a sweep).
// Each recording is read once; variants that give the same PDR result reuse it (a gate or Kalman
// sweep reruns only the heading methods).
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "headway/base/diagnostics.hpp"
#include "headway/evaluation/brought_trajectory.hpp"
#include "headway/evaluation/walk_manifest.hpp"
#include "headway/metrics/metrics.hpp"
#include "headway/pipeline/analysis.hpp"

namespace headway {

/// One method on one walk: its errors at the truth points after the start (the start point is
/// not scored: its error is zero by construction), their statistics, and the heading error against
/// the truth's bearing between marks.
struct WalkMethodScore {
  bool ran = false;  ///< the method ran on the walk (MPF needs a plan with walls)
  std::optional<ErrorStats> position_m;
  std::vector<double> position_errors_m;
  std::optional<ErrorStats> heading_vs_truth_deg;
  std::string error;  ///< why a brought method has no score on the walk ("file:line: error: ..."), its row's status
};

struct WalkScore;
/// The method's error growth on the walk (error_growth_m_per_100m), none without enough walked.
std::optional<double> error_growth_m_per_100m(const WalkScore& s, Method m);

struct WalkScore {
  bool ok = false;
  std::string error;                  ///< why the walk failed ("file:line: error: ...")
  std::optional<std::size_t> repeats; ///< the earlier walk of the set it repeats (find_repeated_walks), scored as well
  std::size_t steps = 0;
  double distance_m = 0.0;            ///< the steps' summed length
  std::size_t truth_points = 0;       ///< scored truth points (after the start)
  std::vector<double> truth_walked_m; ///< the distance walked along the truth to each scored point
  bool has_methods = false;           ///< false without corridor directions
  std::string plan_source;            ///< where the plan found beside the recording came from, if one was used
  bool plan_walls_only = false;       ///< that plan serves MPF's walls only (the row named directions)
  std::array<WalkMethodScore, kMethodCount> methods;  ///< Headway's own, in kMethods order
  std::vector<std::pair<Method, WalkMethodScore>> brought;  ///< the brought methods scored on the walk

  /// Any method's score: Headway's own, or a brought one's (one that did not run when the walk has none).
  const WalkMethodScore& score(Method m) const;
  /// The score to fill in, a brought method's added when the walk has none yet.
  WalkMethodScore& score(Method m);
  /// The method's mean position error, NaN when it has none.
  double mean_m(Method m) const;
};

/// The options of one walk: the row's directions, declination, plan and profile (in that order)
/// override `base`. Throws InputError when the row's plan or profile cannot be read.
AnalysisOptions options_for_walk(const WalkEntry& walk, AnalysisOptions base);

/// The scores of one analysis.
WalkScore score_analysis(const Analysis& a);

struct WalkSetProgress {
  /// Called after each walk (from a worker thread, one call at a time): walks done, total, the walk.
  std::function<void(std::size_t done, std::size_t total, const WalkEntry& walk)> walk_done;
  /// Called with the first variant's analysis of each walk that succeeded, from a worker thread
  /// (concurrently for different walks): where a caller writes each walk's own outputs. An
  /// exception thrown here fails the walk.
  std::function<void(std::size_t walk, const Analysis& a, const AnalysisOptions& o)> first_variant;
  const std::atomic<bool>* cancel = nullptr;  ///< checked between walks and variants
};

struct WalkSetResult {
  std::vector<WalkEntry> walks;
  std::vector<std::vector<WalkScore>> scores;  ///< [variant][walk]
  bool cancelled = false;
  int mpf_seeds = 1;                 ///< MPF's runs per walk the scores average (evaluate_walk_set's mpf_seeds)
  std::uint64_t mpf_first_seed = 1;  ///< the first variant's seed, the first of those runs
};

/// Evaluates every walk under every variant on `jobs` threads. A walk that fails is reported in
/// its WalkScore (the others still run); never throws for a bad recording. With `auto_plan`, a walk
/// whose row and variant give neither a plan nor directions takes the plan found beside its
/// recording (find_plan_beside: an MS ILC floor, a .cal), named in WalkScore::plan_source.
/// MPF, a particle filter, draws random numbers: with `mpf_seeds` > 1 each variant's MPF runs that
/// many times (seeds s, s + 1, … from its options' seed) and is scored by its mean error at each truth
/// point over the runs (and the mean of the runs' mean heading errors), so that a table does not
/// rest on one seed's luck (a run that gave no trajectory is left out of the mean). The walk's own
/// outputs (first_variant) are the first seed's.
/// Each `brought` method's trajectory (brought_path) is read and scored on every walk with truth,
/// the same score under every variant; a file that is missing, malformed or on another clock is
/// that method's error on that walk (WalkMethodScore::error), not the walk's.
WalkSetResult evaluate_walk_set(std::vector<WalkEntry> walks, const std::vector<AnalysisOptions>& variants,
                                unsigned jobs, const WalkSetProgress& progress = {}, bool auto_plan = true,
                                int mpf_seeds = 1, const std::vector<BroughtTrajectory>& brought = {});

/// The score of MPF over several runs of it on one walk (each run's score, the same truth points):
/// the mean error at each truth point, its statistics, and the mean of the runs' mean heading
/// errors. Throws std::invalid_argument when the runs differ in their truth points or none ran.
WalkMethodScore mean_over_runs(const std::vector<WalkMethodScore>& runs);

}  // namespace headway
