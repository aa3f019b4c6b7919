#pragma once
// The options of `run`, shared by `export` and `batch`: how to read the recording and analyse it.
#include <optional>
#include <set>
#include <string>

#include "arguments.hpp"
#include "headway/pipeline/analysis.hpp"
#include "headway/io/recording.hpp"

namespace headway::cli {

struct RunRequest {
  std::optional<RecordingFormat> format;
  AnalysisOptions options;
  std::optional<std::string> plan_path;
  bool tum = false;  ///< --trajectory-format tum
};

/// The option names of `run` (with values), for Arguments.
std::set<std::string> run_value_options();
extern const char* const kRunOptionsHelp;

RunRequest run_request(const Arguments& a);

}  // namespace headway::cli
