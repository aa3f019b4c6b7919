// SPDX-License-Identifier: GPL-3.0-or-later
#include "evaluate_request.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <thread>

#include "headway/pipeline/method_registry.hpp"
#include "parameter_flags.hpp"

namespace headway::cli {
namespace {

constexpr const char* kUsage =
    "usage: headway-cli evaluate SET... --out DIR [run options] [--methods LIST] [--jobs N] [--mpf-seeds N]\n"
    "         [--sweep KEY=V1,V2,...]... [--folds COLUMN] [--calibrate-by COLUMN] [--baseline METHOD] [--no-report]\n"
    "         [--trajectory NAME=PATTERN]... [--shard K/N]\n"
    "       headway-cli evaluate --merge DIR... --out DIR\n"
    "  SET                   a walk manifest (CSV: recording, dataset, group, directions_deg, declination_deg,\n"
    "                        plan, profile, notes) or a folder searched for recordings\n"
    "  --methods LIST        methods to compare, e.g. ohd,ghd,rkhd (default: all)\n"
    "  --baseline METHOD     the paired comparison's reference (default ghd)\n"
    "  --jobs N              walks evaluated in parallel (default: the cores)\n"
    "  --mpf-seeds N         MPF runs N times per walk (seeds S, S+1, ...) and is scored by its mean error at each\n"
    "                        truth point over the runs (default 1; the walk's own outputs are seed S's)\n"
    "  --sweep KEY=V,...     evaluate every value of a numeric parameter, by its key (pdr.step_k) or flag name\n"
    "                        (pdr-step-k); repeat for a grid\n"
    "  --folds COLUMN        with --sweep: leave-one-COLUMN-out cross-validation (group, dataset, ...)\n"
    "  --calibrate-by COLUMN also score every walk with K calibrated on another walk: the median K fitted on the\n"
    "                        straight truth legs of the walks with the same COLUMN (one walker and phone: dataset,\n"
    "                        or a manifest column) in other groups (calibration.csv, a section of summary.md)\n"
    "  --trajectory NAME=PATTERN  score trajectories of your own method as method NAME: PATTERN is a path in\n"
    "                        which {stem} is the recording's name without extension (TUM, or CSV t_s,x_m,y_m on\n"
    "                        the recording's clock and frame, as `run --tum` writes); a manifest column\n"
    "                        trajectory_NAME gives a walk's own file\n"
    "  --no-report           skip report.html and the trajectory figures\n"
    "  --shard K/N           evaluate every N-th walk from the K-th and write partial.json (for --merge)\n"
    "  --merge DIR...        the summary, figures and report of shards' outputs, as one run's\n"
    "  --no-auto-plan        a row without plan or directions does not take the plan found beside its recording\n";

// "KEY=V1,V2,...": a numeric parameter (by key, flag or old name) and its values, each checked
// against the parameter's range.
Sweep parse_sweep(const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size()) {
    throw UsageError("--sweep takes KEY=V1,V2,..., not '" + spec + "'");
  }
  const std::string name = spec.substr(0, eq);
  Sweep s;
  s.row = find_parameter_named(name, std::cerr);
  if (!s.row || (s.row->kind != ParameterKind::number && s.row->kind != ParameterKind::integer)) {
    throw UsageError("--sweep: '" + name + "' is not a numeric parameter (`headway-cli parameters` lists them)");
  }
  std::string rest = spec.substr(eq + 1);
  std::size_t start = 0;
  while (start <= rest.size()) {
    const auto comma = rest.find(',', start);
    const std::string v = rest.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    try {
      s.values.push_back(std::get<double>(parse_parameter(*s.row, v)));
    } catch (const ParameterError& e) {
      throw UsageError("--sweep " + std::string(s.row->key) + ": " + e.what());
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return s;
}

// Every grid point of the sweeps: the command line's request with the swept parameters set.
void add_grid(const Arguments& a, EvaluateRequest& r) {
  if (r.sweeps.empty()) return;
  std::vector<std::size_t> index(r.sweeps.size(), 0);
  while (true) {
    SweepPoint p;
    for (std::size_t k = 0; k < r.sweeps.size(); ++k) {
      p.values.emplace_back(std::string(r.sweeps[k].row->key), r.sweeps[k].values[index[k]]);
    }
    r.variants.push_back(run_request(a, [&](Parameters& params) {
                           for (std::size_t k = 0; k < r.sweeps.size(); ++k) r.sweeps[k].row->set(params, r.sweeps[k].values[index[k]]);
                         }).options);
    r.grid.push_back(std::move(p));
    std::size_t k = 0;
    while (k < r.sweeps.size() && ++index[k] == r.sweeps[k].values.size()) index[k++] = 0;
    if (k == r.sweeps.size()) break;
  }
}

// --sweep may be given many times, so it is taken out before the other arguments are parsed.
// The values of an option that may be repeated (--sweep, --trajectory), taken out of the arguments.
std::vector<std::string> take_repeated(const std::vector<std::string>& all_args, const std::string& option,
                                       const char* value_name, std::vector<std::string>& values) {
  std::vector<std::string> args;
  const std::string flag = "--" + option;
  for (std::size_t i = 0; i < all_args.size(); ++i) {
    if (all_args[i] == flag) {
      if (i + 1 >= all_args.size()) throw UsageError(flag + " needs " + value_name);
      values.push_back(all_args[++i]);
    } else if (all_args[i].starts_with(flag + "=")) {
      values.push_back(all_args[i].substr(flag.size() + 1));
    } else {
      args.push_back(all_args[i]);
    }
  }
  return args;
}

// --jobs and --mpf-seeds: whole numbers in their ranges.
void read_counts(const Arguments& a, EvaluateRequest& r) {
  r.jobs = std::max(1u, std::thread::hardware_concurrency());
  if (auto j = a.number("jobs")) {
    if (*j < 1 || *j != std::floor(*j)) throw UsageError("--jobs must be a whole number >= 1");
    r.jobs = static_cast<unsigned>(*j);
  }
  if (auto n = a.number("mpf-seeds")) {
    if (*n < 1 || *n > 1000 || *n != std::floor(*n)) throw UsageError("--mpf-seeds must be a whole number from 1 to 1000");
    r.mpf_seeds = static_cast<int>(*n);
  }
}
// --shard K/N, and the arguments a merge of the shards runs again (without --shard and --out).
void read_shard(const Arguments& a, const std::vector<std::string>& all_args, EvaluateRequest& r) {
  for (std::size_t i = 0; i < all_args.size(); ++i) {
    const std::string& s = all_args[i];
    if (s == "--shard" || s == "--out") {
      ++i;
    } else if (!s.starts_with("--shard=") && !s.starts_with("--out=")) {
      r.set_args.push_back(s);
    }
  }
  const std::optional<std::string> spec = a.get("shard");
  if (!spec) return;
  const auto slash = spec->find('/');
  std::size_t k = 0, n = 0;
  try {
    std::size_t used_k = 0, used_n = 0;
    k = std::stoul(spec->substr(0, slash), &used_k);
    n = slash == std::string::npos ? 0 : std::stoul(spec->substr(slash + 1), &used_n);
    if (used_k != slash || used_n != spec->size() - slash - 1) n = 0;
  } catch (const std::exception&) {
    n = 0;
  }
  if (n < 1 || k < 1 || k > n) throw UsageError("--shard takes K/N with 1 <= K <= N, not '" + *spec + "'");
  if (r.calibrate_by) throw UsageError("--calibrate-by needs every walk in one run: not with --shard");
  r.shard = k;
  r.shards = n;
}
}  // namespace

std::vector<Method> parse_methods(const std::string& list) {
  std::vector<Method> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const auto comma = list.find(',', start);
    const std::string name = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::optional<Method> m = parse_method(name);
    if (!m) throw UsageError("unknown method '" + name + "' (" + method_names() + ")");
    if (std::find(out.begin(), out.end(), *m) == out.end()) out.push_back(*m);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::optional<EvaluateRequest> evaluate_request(const std::vector<std::string>& all_args) {
  std::vector<std::string> sweep_specs, trajectory_specs;
  const std::vector<std::string> args =
      take_repeated(take_repeated(all_args, "sweep", "KEY=V1,V2,...", sweep_specs), "trajectory", "NAME=PATTERN", trajectory_specs);
  std::set<std::string> value_options = run_value_options();
  value_options.insert({"out", "jobs", "mpf-seeds", "methods", "folds", "baseline", "calibrate-by", "shard"});
  const Arguments a(args, value_options, {"help", "help-all", "no-report", "no-auto-plan"});
  if (a.has("help") || a.has("help-all")) {
    std::cout << kUsage << "Run options:\n" << run_options_help(a);
    return std::nullopt;
  }
  EvaluateRequest r;
  if (!a.get("out") || a.positional().empty()) throw UsageError(std::string("evaluate needs walk sets and --out DIR\n") + kUsage);
  r.out = *a.get("out");
  r.sets = a.positional();
  r.methods = a.get("methods") ? parse_methods(*a.get("methods")) : std::vector<Method>(std::begin(kMethods), std::end(kMethods));
  r.baseline = parse_methods(a.get("baseline").value_or("ghd")).front();
  for (const std::string& spec : trajectory_specs) {
    try {
      r.brought.push_back(parse_brought_trajectory(spec));
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--trajectory: ") + e.what());
    }
  }
  read_counts(a, r);
  for (const std::string& spec : sweep_specs) r.sweeps.push_back(parse_sweep(spec));
  if (a.has("profile")) {
    for (const Sweep& s : r.sweeps) {
      if (s.row->key == "pdr.step_k") throw UsageError("--profile and --sweep pdr.step_k both set K: give one");
    }
  }
  r.folds = a.get("folds");
  r.calibrate_by = a.get("calibrate-by");
  r.report = !a.has("no-report");
  r.command = "headway-cli evaluate";
  for (const std::string& s : all_args) r.command += " " + s;
  read_shard(a, all_args, r);
  r.base = run_request(a);
  r.variants = {r.base.options};
  add_grid(a, r);
  if (r.folds && r.grid.empty()) std::cerr << "warning: --folds needs --sweep (there is nothing to choose): ignored\n";
  return r;
}

}  // namespace headway::cli
