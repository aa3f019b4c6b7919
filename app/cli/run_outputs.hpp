// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Everything `run` writes for one analysis: steps.csv, kf_trace.csv, summary.json,
// trajectories.geojson and, on request, TUM trajectories.
#include <nlohmann/json.hpp>
#include <string>

#include "headway/pipeline/analysis.hpp"

namespace headway::cli {

struct RunOutputOptions {
  bool tum = false;
  std::string plan_path;  ///< for the summary, empty when none
  std::string plan_source;  ///< where a plan found beside the recording came from, empty otherwise
};

/// Writes the files into `dir` (created) and returns the summary that went into summary.json.
nlohmann::json write_run_outputs(const Analysis& a, const AnalysisOptions& options, const std::string& dir,
                                 const RunOutputOptions& out);

/// "N steps, D m; mean position error ohd … m" for the terminal.
std::string run_outcome_line(const Analysis& a, const nlohmann::json& summary);

}  // namespace headway::cli
