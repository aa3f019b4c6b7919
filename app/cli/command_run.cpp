// headway-cli run LOG --out DIR: the PDR chain on one recording.
#include <filesystem>
#include <iostream>

#include "arguments.hpp"
#include "commands.hpp"
#include "headway/analysis.hpp"
#include "headway/file_output.hpp"
#include "headway/pdr.hpp"
#include "headway/plan.hpp"
#include "headway/read_recording.hpp"
#include "method_options.hpp"
#include "output_files.hpp"

namespace headway::cli {
namespace {

constexpr const char* kRunUsage =
    "usage: headway-cli run LOG --out DIR [options]\n"
    "  --format F            ipin | msilc | phyphox | sensor-logger | csv (default: detected)\n"
    "  --heading-source S    device | compass | fused (default: device where the log has it, else fused)\n"
    "  --declination DEG     magnetic declination added to headings, degrees east (default 0)\n"
    "  --fusion-weight W     eq. 6 weight of the compass per IMU sample (default 0.02)\n"
    "  --step-k K            Weinberg K, m/(m/s^2)^(1/4) (default 0.45)\n"
    "  --start X,Y           start position, metres (default: the first truth point)\n"
    "  --start-time T        start time, seconds on the log's clock (default: the first truth point's)\n"
    "  --plan PLAN.json      a Headway plan: its corridor directions, and its frame for headings and positions\n";

PdrOptions pdr_options(const Arguments& a) {
  PdrOptions o;
  if (auto v = a.number("step-k")) {
    if (*v <= 0) throw UsageError("--step-k must be positive");
    o.step_k = *v;
  }
  if (auto v = a.get("heading-source")) {
    o.heading_source = parse_heading_source(*v);
    if (!o.heading_source) throw UsageError("--heading-source must be device, compass or fused, not '" + *v + "'");
  }
  if (auto v = a.number("declination")) o.declination_deg = *v;
  if (auto v = a.number("fusion-weight")) {
    if (*v < 0 || *v > 1) throw UsageError("--fusion-weight must be in [0, 1]");
    o.fusion_weight = *v;
  }
  if (auto v = a.pair("start")) {
    o.start_x_m = v->first;
    o.start_y_m = v->second;
  }
  if (auto v = a.number("start-time")) o.start_time_s = *v;
  return o;
}

std::string steps_csv(const PdrResult& pdr, const Track& raw_track, const HeadingMethodsResult* methods,
                      const MethodTracks* tracks) {
  std::string out = "step,t_s,length_m,heading_raw_deg,gyro_z_sum_deg,x_m,y_m";
  if (methods) out += ',' + method_heading_header() + ',' + method_position_header();
  out += '\n';
  out.reserve(pdr.steps.size() * (methods ? 220 : 64));
  for (std::size_t i = 0; i < pdr.steps.size(); ++i) {
    const Step& s = pdr.steps[i];
    out += std::to_string(i) + ',' + format_fixed(s.t_s, 4) + ',' + format_fixed(s.length_m, 4) + ',' +
           format_fixed(s.heading_raw_deg, 4) + ',' + format_fixed(s.gyro_z_sum_deg, 4) + ',' +
           format_fixed(raw_track.x_m[i], 4) + ',' + format_fixed(raw_track.y_m[i], 4);
    if (methods) out += ',' + method_heading_cells(*methods, i) + ',' + method_position_cells(*tracks, i);
    out += '\n';
  }
  return out;
}

}  // namespace

int command_run(const std::vector<std::string>& args) {
  std::set<std::string> value_options = {"out",   "format", "heading-source", "declination", "fusion-weight",
                                         "step-k", "start", "start-time",     "plan"};
  value_options.insert(kMethodOptionNames.begin(), kMethodOptionNames.end());
  const Arguments a(args, value_options, {"help"});
  if (a.has("help")) {
    std::cout << kRunUsage << kMethodOptionsHelp;
    return 0;
  }
  if (a.positional().size() != 1) throw UsageError(std::string("run needs one LOG\n") + kRunUsage);
  const auto out_dir = a.get("out");
  if (!out_dir) throw UsageError(std::string("run needs --out DIR\n") + kRunUsage);
  std::optional<RecordingFormat> format;
  if (auto f = a.get("format")) {
    format = parse_recording_format(*f);
    if (!format) throw UsageError("--format must be ipin, msilc, phyphox, sensor-logger or csv, not '" + *f + "'");
  }
  AnalysisOptions options;
  options.pdr = pdr_options(a);
  options.methods = method_options(a);
  options.directions_deg = directions_option(a);
  if (auto p = a.get("plan")) options.plan = read_plan(*p);

  const Analysis an = analyse(read_recording(a.positional()[0], format), options);
  const PdrResult& pdr = an.pdr;

  nlohmann::json summary;
  summary["recording"] = describe_recording(an.recording);
  summary["pdr"] = describe_pdr(pdr);
  if (options.plan) {
    summary["plan"] = {{"path", *a.get("plan")}, {"name", options.plan->name},
                       {"up_azimuth_deg", options.plan->up_azimuth_deg}};
  }
  nlohmann::json warnings = describe_warnings(an.recording, pdr);
  const MethodTracks tracks{&an.ohd.track, &an.ghd.track, &an.lhd.track, &an.khd.track};
  if (an.methods) {
    summary["options"] = describe_options(options.methods, an.directions_deg);
    summary["methods"] = describe_methods(an);
    summary["segments"] = describe_segments(*an.methods);
  } else {
    warnings.push_back("no corridor directions (--directions or --plan): the heading methods did not run");
  }
  summary["warnings"] = warnings;

  std::filesystem::create_directories(*out_dir);
  write_file_atomically(*out_dir + "/steps.csv", steps_csv(pdr, an.raw_track, an.methods ? &*an.methods : nullptr,
                                                           an.methods ? &tracks : nullptr));
  if (an.methods) write_file_atomically(*out_dir + "/kf_trace.csv", kf_trace_csv(*an.methods));
  write_file_atomically(*out_dir + "/summary.json", summary.dump(2) + "\n");
  for (const auto& w : warnings) std::cerr << w.get<std::string>() << '\n';
  std::cerr << pdr.steps.size() << " steps, " << summary["pdr"]["distance_m"].get<double>() << " m";
  if (an.methods && !an.recording.truth.empty()) {
    std::cerr << "; mean position error";
    for (const char* m : {"ohd", "ghd", "lhd", "khd"}) {
      std::cerr << ' ' << m << ' ' << format_fixed(summary["methods"][m]["position_error_m"]["mean"].get<double>(), 2);
    }
    std::cerr << " m";
  }
  std::cerr << " -> " << *out_dir << '\n';
  return 0;
}

}  // namespace headway::cli
