// SPDX-License-Identifier: GPL-3.0-or-later
// headway-cli calibrate LOG --out PROFILE.json [--name NAME] [run's PDR options]: fits the
// walker's Weinberg K and the constant heading offset on a recording with truth.
#include <iostream>

#include "arguments.hpp"
#include "commands.hpp"
#include "headway/io/file_output.hpp"
#include "headway/io/read_recording.hpp"
#include "headway/metrics/walker_calibration.hpp"
#include "run_request.hpp"

namespace headway::cli {

int command_calibrate(const std::vector<std::string>& args) {
  std::set<std::string> value_options = run_value_options();
  value_options.insert({"out", "name"});
  const Arguments a(args, value_options, run_flags());
  const std::string usage = "usage: headway-cli calibrate LOG --out PROFILE.json [--name NAME] [run options]\n";
  if (a.has("help") || a.has("help-all")) {
    std::cout << usage << run_options_help(a);
    return 0;
  }
  const auto out = a.get("out");
  if (a.positional().size() != 1 || !out) throw UsageError("calibrate needs one LOG and --out PROFILE.json\n" + usage);
  const RunRequest req = run_request(a);
  WalkerProfile p = calibrate_walker(read_recording(a.positional()[0], req.format), req.options.pdr);
  p.name = a.get("name").value_or("");
  write_profile(*out, p);
  std::cerr << "K " << format_fixed(p.step_k, 4) << " (truth " << format_fixed(p.truth_distance_m, 1) << " m, PDR "
            << format_fixed(p.pdr_distance_m, 1) << " m with K " << format_fixed(req.options.pdr.step_k, 3)
            << "), heading offset " << format_fixed(p.heading_offset_deg, 2) << "°, residual "
            << format_fixed(p.residual_m, 2) << " m -> " << *out << '\n';
  return 0;
}

}  // namespace headway::cli
