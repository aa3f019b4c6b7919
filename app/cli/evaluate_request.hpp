// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What `headway-cli evaluate` is asked: the walk sets, the methods and baseline, the run options
// and, with --sweep, every grid point's options.
#include <optional>
#include <string>
#include <vector>

#include "headway/evaluation/brought_trajectory.hpp"
#include "headway/evaluation/set_tables.hpp"
#include "headway/pipeline/parameter_table.hpp"
#include "run_request.hpp"

namespace headway::cli {

/// One swept parameter and its values.
struct Sweep {
  const ParameterRow* row = nullptr;
  std::vector<double> values;
};

struct EvaluateRequest {
  std::vector<std::string> sets;  ///< manifests or folders
  std::string out;
  std::vector<Method> methods;  ///< Headway's asked for, then the brought ones (once the set is read)
  std::vector<BroughtTrajectory> brought;  ///< --trajectory's; with the manifest's columns once the set is read
  Method baseline = Method::ghd;
  unsigned jobs = 1;
  int mpf_seeds = 1;
  bool report = true;
  std::optional<std::string> folds, calibrate_by;
  std::string command;           ///< the command line, as the summary records it
  RunRequest base;               ///< the run options
  std::vector<Sweep> sweeps;
  /// The options of each variant: the command line's, then every grid point's.
  std::vector<AnalysisOptions> variants;
  std::vector<SweepPoint> grid;  ///< the grid points (variants 1...)
  /// With --shard K/N: this run evaluates every N-th walk of the set from the K-th (1-based) and
  /// writes partial.json beside its outputs; `set_args` are the arguments without --shard and --out.
  std::size_t shard = 1, shards = 1;
  std::vector<std::string> set_args;
};

/// The request of `evaluate`'s arguments; nullopt when they asked for the help (printed).
/// Throws UsageError.
std::optional<EvaluateRequest> evaluate_request(const std::vector<std::string>& args);

/// "ohd,rkhd" as methods, each once, in the order given. Throws UsageError for an unknown name.
std::vector<Method> parse_methods(const std::string& list);

}  // namespace headway::cli
