// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `evaluate --sweep`'s outputs: every grid point's figures, the leave-one-group-out
// cross-validation with --folds, and the sensitivity figures.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "evaluate_request.hpp"
#include "headway/evaluation/walk_set.hpp"

namespace headway::cli {

struct SweepOutputs {
  std::string md;                ///< summary.md's cross-validation and sweep sections
  std::vector<std::string> figures;  ///< the sensitivity figures' files in r.out (with the report), one per dataset
};

/// Writes sweep.csv and, with the report, sweep_DATASET.png under r.out; sets summary["sweep"].
SweepOutputs write_sweep_outputs(const EvaluateRequest& r, const std::vector<WalkEntry>& walks, const WalkSetResult& result,
                                 nlohmann::json& summary);

}  // namespace headway::cli
