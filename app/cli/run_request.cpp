// SPDX-License-Identifier: GPL-3.0-or-later
#include "run_request.hpp"

#include <cmath>
#include <cstdint>
#include <iostream>

#include "headway/io/file_output.hpp"
#include "headway/plan/plan.hpp"
#include "headway/plan/plan_beside.hpp"
#include "headway/metrics/walker_calibration.hpp"
#include "method_options.hpp"
#include "parameter_flags.hpp"

namespace headway::cli {

std::set<std::string> run_value_options() {
  std::set<std::string> s = parameter_flags();
  s.insert({"format", "plan", "trajectory-format", "profile", "directions"});
  return s;
}

std::set<std::string> run_flags() { return {"help", "help-all", "no-auto-plan"}; }

const char* const kRunOptionsHelp =
    "  --format F            ipin | msilc | phyphox | sensor-logger | csv (default: detected)\n"
    "  --plan PLAN.json      a Headway plan: its corridor directions, and its frame for headings and positions\n"
    "  --directions LIST     corridor directions, degrees in [0, 360), e.g. 125,90,0,270 (overrides the plan's)\n"
    "  --directions walk     without a plan: the dominant axes of the raw walk itself as the corridor directions\n"
    "  --no-auto-plan        without --plan or --directions, do not take the plan found beside the recording\n"
    "                        (plan.json; MS ILC geojson_map.json, floor_image.png, floor_info.json beside the\n"
    "                        trace or in the folder above; an IPIN .cal beside the logfile)\n"
    "  --profile WALKER.json a walker profile from `calibrate`: its K, and its heading offset added to the declination\n"
    "  --trajectory-format tum  also write each method's trajectory in the TUM format\n"
    "Parameters (each also a key of the project file and summary.json: --mpf-particles is mpf.particles;\n"
    "`headway-cli parameters` lists them all):\n";

std::string run_options_help(const Arguments& a) { return kRunOptionsHelp + parameter_help(a.has("help-all")); }

RunRequest run_request(const Arguments& a, const std::function<void(Parameters&)>& adjust) {
  RunRequest r;
  if (auto f = a.get("format")) {
    r.format = parse_recording_format(*f);
    if (!r.format) throw UsageError("--format must be ipin, msilc, phyphox, sensor-logger or csv, not '" + *f + "'");
  }
  apply_parameter_flags(a, r.options, std::cerr);
  if (adjust) adjust(r.options);
  if (auto p = a.get("profile")) {
    if (a.has("step-k") || a.has("pdr-step-k")) throw UsageError("--profile and --pdr-step-k both set K: give one");
    r.options.pdr = apply_profile(r.options.pdr, read_profile(*p));
  }
  try {
    validate(r.options.methods);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  r.options.directions_deg = directions_option(a);
  r.options.directions_from_walk = a.get("directions") == std::optional<std::string>("walk");
  if (auto p = a.get("plan")) {
    r.plan_path = *p;
    r.options.plan = read_plan(*p);
    r.options.plan_file = *p;
  }
  r.auto_plan = !a.has("no-auto-plan");
  if (auto t = a.get("trajectory-format")) {
    if (*t != "tum") throw UsageError("--trajectory-format must be tum, not '" + *t + "'");
    r.tum = true;
  }
  return r;
}

std::vector<std::string> take_plan_beside(const RunRequest& req, const std::string& recording_path, const Recording& rec,
                                          AnalysisOptions& options, std::string& plan_path, std::string& plan_source) {
  std::vector<std::string> lines;
  if (!req.auto_plan || !wants_plan_beside(options)) return lines;
  const bool walls_only = names_corridors(options);  // directions named: the plan's walls may still serve MPF
  const PlanBeside found = find_plan_beside(recording_path, rec);
  if (!walls_only) {
    for (const Diagnostic& d : found.warnings) lines.push_back(d.to_string());
  }
  if (!found.plan || !takes_plan_beside(options, *found.plan)) return lines;
  options.plan = found.plan;
  plan_path = found.files.empty() ? std::string() : found.files.front();
  plan_source = walls_only ? "the walls of " + found.source : found.source;
  lines.push_back(recording_path + ": warning: " +
                  (walls_only ? "--directions without --plan: MPF takes the walls of " + found.source +
                                    " (the directions given stay; --no-auto-plan turns this off)"
                              : "no --plan or --directions: using " + found.source + " (--no-auto-plan turns this off)"));
  return lines;
}

}  // namespace headway::cli
