// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The options of `run`, shared by `export` and `batch`: how to read the recording and analyse it.
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "headway/pipeline/analysis.hpp"
#include "headway/io/recording.hpp"

namespace headway::cli {

struct RunRequest {
  std::optional<RecordingFormat> format;
  AnalysisOptions options;
  std::optional<std::string> plan_path;
  bool tum = false;  ///< --trajectory-format tum
  bool auto_plan = true;  ///< false with --no-auto-plan
};

/// The option names of `run` (with values), for Arguments.
std::set<std::string> run_value_options();
/// Its flags (no value): help, help-all, no-auto-plan.
std::set<std::string> run_flags();
extern const char* const kRunOptionsHelp;
/// The options' help: kRunOptionsHelp and the parameters' (every one with --help-all).
std::string run_options_help(const Arguments& a);

/// The request the arguments make; `adjust` (evaluate's sweep) changes the parameters after the
/// flags and before a walker profile applies.
RunRequest run_request(const Arguments& a, const std::function<void(Parameters&)>& adjust = {});

/// Without --plan, --directions (a list or walk) and --no-auto-plan: the plan found beside the
/// recording (find_plan_beside: plan.json, MS ILC floor files, an IPIN .cal) goes into `options`
/// and its first file into `plan_path`. Returns the lines to show: the plan's source as a warning,
/// and the files found but unusable.
std::vector<std::string> take_plan_beside(const RunRequest& req, const std::string& recording_path, const Recording& rec,
                                          AnalysisOptions& options, std::string& plan_path, std::string& plan_source);

/// What `run` does once its options are read: reads `log`, takes a plan found beside it, analyses it
/// and writes the outputs into `out_dir`, saying the warnings and the outcome on stderr.
void run_on_recording(const RunRequest& req, const std::string& log, const std::string& out_dir);

}  // namespace headway::cli
