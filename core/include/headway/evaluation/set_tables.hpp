#pragma once
// The tables `headway-cli evaluate` writes: walks.csv (one row per walk and method),
// summary.json and summary.md (per dataset and method, the paired comparison with the baseline),
// and for a sweep sweep.csv and the cross-validation.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "headway/evaluation/set_summary.hpp"

namespace headway {

/// One swept grid point: the options' names and values, in the order given.
struct SweepPoint {
  std::vector<std::pair<std::string, double>> values;
  std::string label() const;  ///< "step-k=0.4 gate=15"
};

/// The cross-validation of one method over a sweep.
struct MethodCrossValidation {
  Method method = Method::ohd;
  CrossValidation cv;
};

std::string walks_csv(const std::vector<WalkEntry>& walks, const std::vector<WalkScore>& scores,
                      const std::vector<Method>& methods);

nlohmann::json summary_json(const std::vector<DatasetFigures>& figures, Method baseline);
std::string summary_md(const std::vector<DatasetFigures>& figures, Method baseline, const std::string& title);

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
