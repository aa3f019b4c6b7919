// SPDX-License-Identifier: GPL-3.0-or-later
// headway-cli run LOG --out DIR: the PDR chain and the heading methods on one recording.
#include <iostream>

#include "arguments.hpp"
#include "commands.hpp"
#include "headway/io/read_recording.hpp"
#include "method_options.hpp"
#include "run_outputs.hpp"
#include "run_request.hpp"

namespace headway::cli {

void run_on_recording(const RunRequest& req, const std::string& log, const std::string& out_dir) {
  Recording rec = read_recording(log, req.format);
  AnalysisOptions options = req.options;
  std::string plan_path = req.plan_path.value_or(""), plan_source;
  for (const auto& line : take_plan_beside(req, log, rec, options, plan_path, plan_source)) std::cerr << line << '\n';
  const Analysis an = analyse(std::move(rec), options);
  const auto summary = write_run_outputs(an, options, out_dir, {req.tum, plan_path, plan_source});
  for (const auto& w : summary["warnings"]) std::cerr << w.get<std::string>() << '\n';
  std::cerr << run_outcome_line(an, summary) << " -> " << out_dir << '\n';
}

int command_run(const std::vector<std::string>& args) {
  std::set<std::string> value_options = run_value_options();
  value_options.insert("out");
  const Arguments a(args, value_options, run_flags());
  const std::string usage = "usage: headway-cli run LOG --out DIR [options]   (--help lists the options)\n";
  if (a.has("help") || a.has("help-all")) {
    std::cout << "usage: headway-cli run LOG --out DIR [options]\n" << run_options_help(a);
    return 0;
  }
  if (a.positional().size() != 1) throw UsageError("run needs one LOG\n" + usage);
  const auto out_dir = a.get("out");
  if (!out_dir) throw UsageError("run needs --out DIR\n" + usage);
  run_on_recording(run_request(a), a.positional()[0], *out_dir);
  return 0;
}

}  // namespace headway::cli
