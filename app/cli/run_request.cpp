// SPDX-License-Identifier: GPL-3.0-or-later
#include "run_request.hpp"

#include <cmath>
#include <cstdint>

#include "headway/io/file_output.hpp"
#include "headway/plan/plan.hpp"
#include "headway/plan/plan_beside.hpp"
#include "headway/metrics/walker_calibration.hpp"
#include "method_options.hpp"

namespace headway::cli {

std::set<std::string> run_value_options() {
  std::set<std::string> s = {"format", "heading-source", "declination", "fusion-weight", "step-k", "step-length-model", "min-stride-amplitude", "stride-ramp", "min-stride-period",
                             "start",  "start-time",     "plan",        "trajectory-format", "profile",
                             "rkhd-gyro", "rkhd-model", "rkhd-smoother", "rkhd-gate", "rkhd-corridor-sd",
                             "rkhd-pause-sd", "rkhd-pause-after", "rkhd-gyro-bias-sd", "rkhd-nis-gate", "mpf", "mpf-particles", "mpf-seed", "mpf-heading",
                             "mpf-heading-offset-sd", "mpf-heading-drift-sd", "mpf-length-scale-sd",
                             "mpf-length-scale-mean", "mpf-length-scale-drift", "mpf-track",
                             "mpf-alternative", "mpf-alternative-share"};
  s.insert(kMethodOptionNames.begin(), kMethodOptionNames.end());
  return s;
}

std::set<std::string> run_flags() { return {"help", "no-auto-plan"}; }

const char* const kRunOptionsHelp =
    "  --format F            ipin | msilc | phyphox | sensor-logger | csv (default: detected)\n"
    "  --heading-source S    device | compass | fused (default: device where the log has it, else fused)\n"
    "  --declination DEG     magnetic declination added to headings, degrees east (default 0)\n"
    "  --fusion-weight W     eq. 6 weight of the compass per IMU sample (default 0.02)\n"
    "  --step-k K            the step length model's K, m/(m/s^2)^(1/4) (default 0.38)\n"
    "  --step-length-model M excursion (default: K (A T^2/T0^2)^(1/4), T the step's period, T0 0.5 s) or\n"
    "                        weinberg (the paper's: K A^(1/4)); A = amax - amin\n"
    "  --min-stride-amplitude R  a step below R times the walk's median amplitude is no stride: length 0\n"
    "                        (a shuffle on the spot, a sway while standing; default 0.6, 0: every step)\n"
    "  --stride-ramp W       a step within W of that threshold (fractions of the median amplitude) walks\n"
    "                        part of its length, 0 at R - W to all at R + W (default 0: a hard threshold)\n"
    "  --min-stride-period P a step whose period, or the next step's, is below P times the median period\n"
    "                        of the 61 strides around it is no stride (hurried feet turning on the spot;\n"
    "                        default 0.7, 0: off)\n"
    "  --start X,Y           start position, metres (default: the first truth point)\n"
    "  --start-time T        start time, seconds on the log's clock (default: the first truth point's)\n"
    "  --plan PLAN.json      a Headway plan: its corridor directions, and its frame for headings and positions\n"
    "  --trajectory-format tum  also write each method's trajectory in the TUM format\n"
    "  --profile WALKER.json a walker profile from `calibrate`: its K, and its heading offset added to the declination\n"
    "  --directions walk     without a plan: the dominant axes of the raw walk itself as the corridor directions\n"
    "  --no-auto-plan        without --plan or --directions, do not take the plan found beside the recording\n"
    "                        (plan.json; MS ILC geojson_map.json, floor_image.png, floor_info.json beside the\n"
    "                        trace or in the folder above; an IPIN .cal beside the logfile)\n"
    "  --rkhd-gyro on|off    RKHD carries the heading from step to step by the gyro (default on; off: the compass alone)\n"
    "  --rkhd-model M        filter (default: one Kalman filter of heading and compass model) | rules (issue 8's)\n"
    "  --rkhd-smoother on|off  filter: forward-backward with corridors assigned leg by leg (default on; off: real time)\n"
    "  --rkhd-gate DEG       RKHD: largest |corridor - heading| for a corridor to be taken (default 25)\n"
    "  --rkhd-corridor-sd DEG  RKHD: walkers' deviation from a corridor's axis (default 2)\n"
    "  --rkhd-nis-gate X     RKHD: largest normalised innovation squared of a measurement (default 9)\n"
    "  --rkhd-pause-sd DEG   filter: heading sd added per square-root second of a pause (default 3)\n"
    "  --rkhd-pause-after S  filter: a step interval longer than S seconds is a pause (default 3)\n"
    "  --rkhd-gyro-bias-sd DPS  filter: prior sd of the z-gyro's bias, a state it estimates, deg/s (default 0.5; 0: none)\n"
    "  --mpf on|off          MPF, the map-matched particle filter, where the plan has walls (default on)\n"
    "  --mpf-particles N     MPF: number of particles (default 1000)\n"
    "  --mpf-seed S          MPF: seed of its random numbers; the same seed gives the same output (default 1)\n"
    "  --mpf-heading M       MPF: the method whose heading the particles walk: ohd|ghd|lhd|khd|rkhd (default rkhd)\n"
    "  --mpf-heading-offset-sd DEG  MPF: prior sd of a particle's heading offset (default 5)\n"
    "  --mpf-heading-drift-sd DEG   MPF: random walk of the offset per step (default 0.5)\n"
    "  --mpf-length-scale-sd S      MPF: prior sd of a particle's step-length scale (default 0.01)\n"
    "  --mpf-length-scale-mean S    MPF: centre of that prior, a factor on the steps' length (default 1)\n"
    "  --mpf-length-scale-drift S   MPF: random walk of a particle's scale per step (default 0)\n"
    "  --mpf-track T         MPF: the track it reports: mean (default: each step's posterior mean given the whole\n"
    "                        walk), lineage (one surviving particle's path) or filtered (the real-time estimate)\n"
    "  --mpf-alternative M   MPF: the heading a share of the particles walk instead of --mpf-heading's, for where\n"
    "                        that method's correction is wrong: ohd|ghd|lhd|khd|rkhd|none (default ohd, the raw compass)\n"
    "  --mpf-alternative-share F  MPF: that share, 0 to 1 (default 0.1)\n";

namespace {
void mpf_options(const Arguments& a, MpfOptions& m) {
  if (auto g = a.get("mpf")) {
    if (*g != "on" && *g != "off") throw UsageError("--mpf must be on or off, not '" + *g + "'");
    m.enabled = *g == "on";
  }
  const auto whole = [&](const char* name, double lo, double hi) -> std::optional<double> {
    auto v = a.number(name);
    if (v && (*v < lo || *v > hi || *v != std::floor(*v))) {
      throw UsageError(std::string("--") + name + " must be a whole number from " + format_fixed(lo, 0) + " to " + format_fixed(hi, 0));
    }
    return v;
  };
  if (auto v = whole("mpf-particles", 1, 1e6)) m.filter.particle_count = static_cast<std::size_t>(*v);
  if (auto v = whole("mpf-seed", 0, 9007199254740992.0)) m.filter.seed = static_cast<std::uint64_t>(*v);
  if (auto h = a.get("mpf-heading")) {
    const std::optional<Method> src = parse_mpf_heading_source(*h);
    if (!src) throw UsageError("--mpf-heading must be ohd, ghd, lhd, khd or rkhd, not '" + *h + "'");
    m.heading_source = *src;
  }
  const auto non_negative = [&](const char* name, double& field) {
    if (auto v = a.number(name)) {
      if (!(*v >= 0)) throw UsageError(std::string("--") + name + " must be zero or positive");
      field = *v;
    }
  };
  non_negative("mpf-heading-offset-sd", m.filter.heading_offset_sd_deg);
  non_negative("mpf-heading-drift-sd", m.filter.heading_drift_sd_deg);
  non_negative("mpf-length-scale-sd", m.filter.length_scale_sd);
  non_negative("mpf-length-scale-drift", m.filter.length_scale_drift);
  if (auto h = a.get("mpf-alternative")) {
    if (!set_alternative(m, *h)) throw UsageError("--mpf-alternative must be ohd, ghd, lhd, khd, rkhd or none, not '" + *h + "'");
  }
  if (auto v = a.number("mpf-alternative-share")) {
    if (!(*v >= 0 && *v <= 1)) throw UsageError("--mpf-alternative-share must be between 0 and 1");
    m.filter.alternative_share = *v;
  }
  if (auto t = a.get("mpf-track")) {
    if (!set_track(m.filter, *t)) throw UsageError("--mpf-track must be mean, lineage or filtered, not '" + *t + "'");
  }
  if (auto v = a.number("mpf-length-scale-mean")) {
    if (!(*v >= 0.3 && *v <= 2.0)) throw UsageError("--mpf-length-scale-mean must be between 0.3 and 2");
    m.filter.length_scale_mean = *v;
  }
}
}  // namespace

RunRequest run_request(const Arguments& a) {
  RunRequest r;
  if (auto f = a.get("format")) {
    r.format = parse_recording_format(*f);
    if (!r.format) throw UsageError("--format must be ipin, msilc, phyphox, sensor-logger or csv, not '" + *f + "'");
  }
  PdrOptions& o = r.options.pdr;
  if (auto v = a.number("step-k")) {
    if (*v <= 0) throw UsageError("--step-k must be positive");
    o.step_k = *v;
  }
  if (auto v = a.get("step-length-model")) {
    const std::optional<StepLengthModel> m = parse_step_length_model(*v);
    if (!m) throw UsageError("--step-length-model must be excursion or weinberg, not '" + *v + "'");
    o.step_length_model = *m;
  }
  if (auto v = a.number("min-stride-amplitude")) {
    if (!(*v >= 0 && *v < 1)) throw UsageError("--min-stride-amplitude must be in [0, 1)");
    o.min_stride_amplitude_ratio = *v;
  }
  if (auto v = a.number("stride-ramp")) {
    if (!(*v >= 0 && *v < 1)) throw UsageError("--stride-ramp must be in [0, 1)");
    o.stride_ramp = *v;
  }
  if (auto v = a.number("min-stride-period")) {
    if (!(*v >= 0 && *v < 1)) throw UsageError("--min-stride-period must be in [0, 1)");
    o.min_stride_period_ratio = *v;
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
  if (auto p = a.get("profile")) {
    if (a.has("step-k")) throw UsageError("--profile and --step-k both set K: give one");
    o = apply_profile(o, read_profile(*p));
  }
  r.options.methods = method_options(a);
  r.options.directions_deg = directions_option(a);
  r.options.directions_from_walk = a.get("directions") == std::optional<std::string>("walk");
  if (auto p = a.get("plan")) {
    r.plan_path = *p;
    r.options.plan = read_plan(*p);
  }
  if (auto g = a.get("rkhd-gyro")) {
    if (*g != "on" && *g != "off") throw UsageError("--rkhd-gyro must be on or off, not '" + *g + "'");
    r.options.robust.gyro_propagation = *g == "on";
  }
  RobustHeadingOptions& rk = r.options.robust;
  if (auto m = a.get("rkhd-model")) {
    const std::optional<RkhdModel> model = parse_rkhd_model(*m);
    if (!model) throw UsageError("--rkhd-model must be filter or rules, not '" + *m + "'");
    rk.model = *model;
  }
  if (auto g = a.get("rkhd-smoother")) {
    if (*g != "on" && *g != "off") throw UsageError("--rkhd-smoother must be on or off, not '" + *g + "'");
    rk.smoother = *g == "on";
  }
  const auto positive = [&](const char* name, double& field) {
    if (auto v = a.number(name)) {
      if (!(*v > 0)) throw UsageError(std::string("--") + name + " must be positive");
      field = *v;
    }
  };
  positive("rkhd-gate", rk.gate_deg);
  positive("rkhd-corridor-sd", rk.corridor_sd_deg);
  positive("rkhd-nis-gate", rk.nis_gate);
  if (auto v = a.number("rkhd-pause-sd")) {
    if (!(*v >= 0)) throw UsageError("--rkhd-pause-sd must be zero or positive");
    rk.pause_sd_deg = *v;
  }
  if (auto v = a.number("rkhd-pause-after")) {
    if (!(*v >= 0)) throw UsageError("--rkhd-pause-after must be zero or positive");
    rk.pause_after_s = *v;
  }
  if (auto v = a.number("rkhd-gyro-bias-sd")) {
    if (!(*v >= 0)) throw UsageError("--rkhd-gyro-bias-sd must be zero or positive");
    rk.gyro_bias_prior_sd_dps = *v;
  }
  mpf_options(a, r.options.mpf);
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
