// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The tables `headway-cli evaluate` writes: walks.csv (one row per walk and method),
// summary.json and summary.md (per dataset and method, the paired comparison with the baseline),
// and for a sweep sweep.csv and the cross-validation.
#include <nlohmann/json.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "headway/evaluation/set_summary.hpp"

namespace headway {

/// One swept grid point: the options' names and values, in the order given.
struct SweepPoint {
  std::vector<std::pair<std::string, double>> values;
  std::string label() const;  ///< "pdr.step_k=0.4 methods.gate_deg=15": parameter keys
};

/// The cross-validation of one method over a sweep.
struct MethodCrossValidation {
  Method method = Method::ohd;
  CrossValidation cv;
};

std::string walks_csv(const std::vector<WalkEntry>& walks, const std::vector<WalkScore>& scores,
                      const std::vector<Method>& methods);

/// The most walks any list of walks names per method (summary.md, the report): the worst, then
/// how many more.
inline constexpr std::size_t kWorstWalksListed = 10;

nlohmann::json summary_json(const std::vector<DatasetFigures>& figures, Method baseline);
/// Per dataset a table of the methods' figures (with the walks each harms and helps against OHD)
/// and, per method, the kWorstWalksListed walks it harms by the most metres, with how many more.
std::string summary_md(const std::vector<DatasetFigures>& figures, Method baseline, const std::string& title);
/// summary_md's text with, when MPF was scored over several seeds (evaluate_walk_set's mpf_seeds),
/// a line saying so after its title and legend, before the first table.
std::string with_mpf_seeds_note(std::string md, int mpf_seeds, std::uint64_t first_seed);

/// What the scoring assumed, for summary.json ("assumptions") and summary.md: where the start
/// position and heading come from, that the trajectories are not aligned to the truth before
/// scoring, and how truth and trajectory are matched (by time).
nlohmann::json assumptions_json(const PdrOptions& pdr);
std::string assumptions_md(const PdrOptions& pdr);

/// One table for a front page: a row per dataset, the mean of the walks' mean errors per method
/// (the best in bold), and each method's paired difference to the baseline with its 95 % interval
/// for `highlight`.
std::string headline_md(const std::vector<DatasetFigures>& figures, Method baseline, Method highlight);

/// sweep.csv: one row per grid point, dataset and method.
std::string sweep_csv(const std::vector<SweepPoint>& grid, const std::vector<std::vector<DatasetFigures>>& figures);

/// The cross-validated figures per dataset and method, beside the in-sample best, and the value
/// chosen in each fold; as JSON (for summary.json's "sweep") and Markdown.
nlohmann::json cross_validation_json(const std::vector<SweepPoint>& grid, const std::vector<WalkEntry>& walks,
                                     const std::vector<MethodCrossValidation>& cvs, const std::string& folds);
std::string cross_validation_md(const std::vector<SweepPoint>& grid, const std::vector<WalkEntry>& walks,
                                const std::vector<MethodCrossValidation>& cvs, const std::string& folds);

/// The fold label of a walk by a manifest column ("group", "dataset", or any other column).
std::string fold_of(const WalkEntry& w, const std::string& column);

}  // namespace headway
