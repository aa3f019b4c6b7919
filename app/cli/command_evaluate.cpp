// SPDX-License-Identifier: GPL-3.0-or-later
// headway-cli evaluate SET... --out DIR [run options] [--methods LIST] [--jobs N]
//   [--sweep OPTION=V1,V2,...]... [--folds COLUMN] [--baseline METHOD] [--no-report]
// Every method on a set of walks (a manifest or a folder): per-walk metrics, per-dataset figures
// with a paired bootstrap against a baseline, a sweep of any numeric run option with
// leave-one-group-out cross-validation, and a self-contained HTML report.
#include <unistd.h>

#include <condition_variable>
#include <deque>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <thread>

#include "arguments.hpp"
#include "commands.hpp"
#include "headway/evaluation/set_tables.hpp"
#include "headway/evaluation/walker_transfer.hpp"
#include "floor_image.hpp"
#include "headway/io/file_output.hpp"
#include "headway/io/find_recordings.hpp"
#include "headway/widgets/analysis_plots.hpp"
#include "headway/widgets/walk_set_plots.hpp"
#include "headway/widgets/walk_set_report.hpp"
#include "method_options.hpp"
#include "parameter_flags.hpp"
#include "run_outputs.hpp"
#include "run_request.hpp"

namespace headway::cli {
namespace fs = std::filesystem;
namespace {

constexpr const char* kUsage =
    "usage: headway-cli evaluate SET... --out DIR [run options] [--methods LIST] [--jobs N] [--mpf-seeds N]\n"
    "         [--sweep KEY=V1,V2,...]... [--folds COLUMN] [--calibrate-by COLUMN] [--baseline METHOD] [--no-report]\n"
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
    "  --no-report           skip report.html and the trajectory figures\n"
    "  --no-auto-plan        a row without plan or directions does not take the plan found beside its recording\n";

struct Sweep {
  const ParameterRow* row = nullptr;
  std::vector<double> values;
};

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

std::vector<Method> parse_methods(const std::string& list) {
  std::vector<Method> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const auto comma = list.find(',', start);
    const std::string name = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::optional<Method> m = parse_method(name);
    if (!m) throw UsageError("unknown method '" + name + "' (ohd, ghd, lhd, khd, rkhd, mpf)");
    if (std::find(out.begin(), out.end(), *m) == out.end()) out.push_back(*m);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::vector<WalkEntry> read_sets(const std::vector<std::string>& sets) {
  std::vector<WalkEntry> walks;
  for (const std::string& set : sets) {
    if (!fs::exists(set)) throw UsageError("no such walk set: " + set);
    std::vector<WalkEntry> found;
    if (fs::is_directory(set) && !is_recording(set)) {
      found = walks_in_folder(set, find_recordings(set));
      if (found.empty()) throw InputError(set, 0, "no recordings found in this folder");
    } else {
      found = read_walk_manifest(set);
    }
    walks.insert(walks.end(), found.begin(), found.end());
  }
  name_walks(walks);
  return walks;
}

std::string failure_line(const WalkEntry& w, const std::string& error) {
  if (w.line > 0) {
    return fs::path(w.source).filename().string() + ":" + std::to_string(w.line) + ": error: " + w.recording + ": " + error;
  }
  return error;
}

// Each walk's trajectories, drawn on the main thread (Qt's widgets live there) while the workers
// go on with the other walks.
struct ThumbnailQueue {
  struct Item {
    std::size_t walk = 0;
    std::shared_ptr<const Analysis> analysis;
    AnalysisOptions options;
  };
  std::mutex lock;
  std::condition_variable ready;
  std::deque<Item> items;
  bool finished = false;
};

QByteArray trajectory_png(const Analysis& a, const AnalysisOptions& o, const WalkEntry& w) {
  widgets::TrajectoryPlot plot;
  widgets::PlotContext ctx;
  ctx.title = QString::fromStdString(w.name);
  ctx.plan = o.plan;
  ctx.floor_image = load_floor_image(o.plan, w.plan.value_or(""));
  plot.show_analysis(a, ctx);
  plot.prepare_for_size(480, 380);
  return widgets::plot_png(plot, 480, 380);
}

// The walk set again, each walk with K calibrated on the other groups' walks of its walker
// (calibration.csv; summary.json "calibrated"); returns the section of summary.md.
std::string calibrated_section(const std::vector<WalkEntry>& walks, const std::vector<std::optional<StraightLegFit>>& fits,
                               const std::string& walker_column, const RunRequest& base, unsigned jobs, int mpf_seeds,
                               const std::vector<Method>& methods, Method baseline, const std::string& out,
                               nlohmann::json& summary) {
  const std::vector<TransferredStepK> k = step_k_from_other_walks(walks, fits, walker_column, "group");
  std::vector<WalkEntry> calibrated = walks;
  std::string csv = "dataset,group,recording,walker,own_fit_k,own_fit_legs,own_fit_truth_m,calibrated_k,from_walks\n";
  for (std::size_t w = 0; w < walks.size(); ++w) {
    calibrated[w].step_k = k[w].step_k;
    const auto& f = fits[w];
    csv += walks[w].dataset + ',' + walks[w].group + ',' + walks[w].recording + ',' + fold_of(walks[w], walker_column) + ',' +
           (f ? format_fixed(f->step_k, 4) + ',' + std::to_string(f->legs) + ',' + format_fixed(f->truth_m, 1) : std::string(",,")) +
           ',' + (k[w].step_k ? format_fixed(*k[w].step_k, 4) : std::string()) + ',' + std::to_string(k[w].from_walks) + '\n';
  }
  write_file_atomically(out + "/calibration.csv", csv);
  const WalkSetResult r = evaluate_walk_set(calibrated, {base.options}, jobs, {}, base.auto_plan, mpf_seeds);
  const std::vector<DatasetFigures> figures = summarise_walk_set(calibrated, r.scores[0], methods, baseline);
  summary["calibrated"] = {{"by", walker_column}, {"figures", summary_json(figures, baseline)}};
  std::size_t without = 0;
  for (const TransferredStepK& t : k) without += t.step_k ? 0 : 1;
  std::string md = "## Calibrated on another walk\n\nEach walk's K is the median of the K fitted on the straight truth legs of the "
                   "walks with the same " + walker_column + " in the other groups (never the walk's own group); " +
                   std::to_string(without) + " walks had none and kept the default (`calibration.csv`).\n\n";
  std::string tables = summary_md(figures, baseline, "Calibrated on another walk");
  const auto first = tables.find("\n### ");  // the tables, without their own title and legend
  md += first == std::string::npos ? tables : tables.substr(first + 1);
  return md;
}

}  // namespace

int command_evaluate(const std::vector<std::string>& all_args) {
  std::vector<std::string> args, sweep_specs;
  for (std::size_t i = 0; i < all_args.size(); ++i) {
    if (all_args[i] == "--sweep") {
      if (i + 1 >= all_args.size()) throw UsageError("--sweep needs OPTION=V1,V2,...");
      sweep_specs.push_back(all_args[++i]);
    } else if (all_args[i].starts_with("--sweep=")) {
      sweep_specs.push_back(all_args[i].substr(8));
    } else {
      args.push_back(all_args[i]);
    }
  }
  std::set<std::string> value_options = run_value_options();
  value_options.insert({"out", "jobs", "mpf-seeds", "methods", "folds", "baseline", "calibrate-by"});
  const Arguments a(args, value_options, {"help", "help-all", "no-report", "no-auto-plan"});
  if (a.has("help") || a.has("help-all")) {
    std::cout << kUsage << "Run options:\n" << run_options_help(a);
    return 0;
  }
  const auto out = a.get("out");
  if (!out || a.positional().empty()) throw UsageError(std::string("evaluate needs walk sets and --out DIR\n") + kUsage);
  const std::vector<Method> methods = a.get("methods") ? parse_methods(*a.get("methods")) : std::vector<Method>(std::begin(kMethods), std::end(kMethods));
  const Method baseline = parse_methods(a.get("baseline").value_or("ghd")).front();
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  if (auto j = a.number("jobs")) {
    if (*j < 1 || *j != std::floor(*j)) throw UsageError("--jobs must be a whole number >= 1");
    jobs = static_cast<unsigned>(*j);
  }
  int mpf_seeds = 1;
  if (auto n = a.number("mpf-seeds")) {
    if (*n < 1 || *n > 1000 || *n != std::floor(*n)) throw UsageError("--mpf-seeds must be a whole number from 1 to 1000");
    mpf_seeds = static_cast<int>(*n);
  }
  std::vector<Sweep> sweeps;
  for (const std::string& spec : sweep_specs) sweeps.push_back(parse_sweep(spec));
  if (a.has("profile")) {
    for (const Sweep& s : sweeps) {
      if (s.row->key == "pdr.step_k") throw UsageError("--profile and --sweep pdr.step_k both set K: give one");
    }
  }
  const std::optional<std::string> folds = a.get("folds");

  // Option variants: the command line's, then every grid point of the sweep (the command line's
  // request with the swept parameters set).
  const RunRequest base = run_request(a);
  std::vector<AnalysisOptions> variants{base.options};
  std::vector<SweepPoint> grid;
  if (!sweeps.empty()) {
    std::vector<std::size_t> index(sweeps.size(), 0);
    while (true) {
      SweepPoint p;
      for (std::size_t k = 0; k < sweeps.size(); ++k) p.values.emplace_back(std::string(sweeps[k].row->key), sweeps[k].values[index[k]]);
      variants.push_back(run_request(a, [&](Parameters& params) {
                           for (std::size_t k = 0; k < sweeps.size(); ++k) sweeps[k].row->set(params, sweeps[k].values[index[k]]);
                         }).options);
      grid.push_back(std::move(p));
      std::size_t k = 0;
      while (k < sweeps.size() && ++index[k] == sweeps[k].values.size()) index[k++] = 0;
      if (k == sweeps.size()) break;
    }
  }
  if (folds && grid.empty()) std::cerr << "warning: --folds needs --sweep (there is nothing to choose): ignored\n";

  std::vector<WalkEntry> walks = read_sets(a.positional());
  const bool report = !a.has("no-report");
  const bool terminal = ::isatty(STDERR_FILENO);
  ThumbnailQueue thumbs;
  WalkSetProgress progress;
  progress.walk_done = [&](std::size_t done, std::size_t total, const WalkEntry& w) {
    if (terminal) std::cerr << "\r\033[K[" << done << "/" << total << "] " << w.name << std::flush;
  };
  const std::optional<std::string> calibrate_by = a.get("calibrate-by");
  std::vector<std::optional<StraightLegFit>> fits(walks.size());  // each walk's own, written by its worker
  progress.first_variant = [&](std::size_t index, const Analysis& an, const AnalysisOptions& o) {
    const WalkEntry& w = walks[index];
    if (calibrate_by) fits[index] = fit_step_k_on_straight_legs(an.recording(), an.pdr(), o.pdr.step_k);
    write_run_outputs(an, o, *out + "/walks/" + w.name, {false, w.plan.value_or(""), {}});
    if (!report) return;
    const std::lock_guard guard(thumbs.lock);
    thumbs.items.push_back({index, std::make_shared<const Analysis>(an), o});
    thumbs.ready.notify_one();
  };
  WalkSetResult result;
  std::thread runner([&] {
    result = evaluate_walk_set(walks, variants, jobs, progress, base.auto_plan, mpf_seeds);
    const std::lock_guard guard(thumbs.lock);
    thumbs.finished = true;
    thumbs.ready.notify_one();
  });
  std::vector<QByteArray> walk_pngs(walks.size());
  std::string thumb_error;
  while (true) {
    std::unique_lock guard(thumbs.lock);
    thumbs.ready.wait(guard, [&] { return thumbs.finished || !thumbs.items.empty(); });
    if (thumbs.items.empty() && thumbs.finished) break;
    ThumbnailQueue::Item item = std::move(thumbs.items.front());
    thumbs.items.pop_front();
    guard.unlock();
    try {
      walk_pngs[item.walk] = trajectory_png(*item.analysis, item.options, walks[item.walk]);
      write_file_atomically(*out + "/walks/" + walks[item.walk].name + "/trajectories.png", walk_pngs[item.walk].toStdString());
    } catch (const std::exception& e) {
      thumb_error = e.what();
    }
  }
  runner.join();
  if (terminal) std::cerr << "\r\033[K";
  if (!thumb_error.empty()) std::cerr << "warning: a trajectory figure was not written: " << thumb_error << '\n';

  std::size_t failed = 0;
  for (std::size_t w = 0; w < walks.size(); ++w) {
    if (!result.scores[0][w].plan_source.empty()) {
      const WalkScore& s = result.scores[0][w];
      std::cerr << walks[w].recording << ": warning: "
                << (s.plan_walls_only ? "the row gives directions but no plan: MPF takes " : "no plan or directions in the row: using ")
                << s.plan_source << " (--no-auto-plan turns this off)\n";
    }
    if (result.scores[0][w].ok) continue;
    ++failed;
    std::cerr << failure_line(walks[w], result.scores[0][w].error) << '\n';
  }

  // The tables.
  fs::create_directories(*out);
  const std::vector<DatasetFigures> figures = summarise_walk_set(walks, result.scores[0], methods, baseline);
  write_file_atomically(*out + "/walks.csv", walks_csv(walks, result.scores[0], methods));
  nlohmann::json summary = summary_json(figures, baseline);
  std::string command = "headway-cli evaluate";
  for (const std::string& s : all_args) command += " " + s;
  summary["command"] = command;
  summary["walks"] = walks.size();
  summary["failed"] = failed;
  summary["mpf_seeds"] = mpf_seeds;
  std::string md = with_mpf_seeds_note(summary_md(figures, baseline, "Walk set: " + std::to_string(walks.size()) + " walks"),
                                       mpf_seeds, base.options.mpf.filter.seed);
  std::vector<QByteArray> sweep_pngs;
  if (!grid.empty()) {
    std::vector<std::vector<DatasetFigures>> sweep_figures;
    for (std::size_t v = 1; v < variants.size(); ++v) sweep_figures.push_back(summarise_walk_set(walks, result.scores[v], methods, baseline, 0));
    write_file_atomically(*out + "/sweep.csv", sweep_csv(grid, sweep_figures));
    nlohmann::json points = nlohmann::json::array();
    for (const SweepPoint& p : grid) points.push_back(p.label());
    summary["sweep"] = {{"points", points}};
    if (folds) {
      std::vector<std::string> fold_labels, datasets;
      for (const WalkEntry& w : walks) {
        fold_labels.push_back(fold_of(w, *folds));
        datasets.push_back(w.dataset);
      }
      std::vector<MethodCrossValidation> cvs;
      for (Method m : methods) {
        std::vector<std::vector<double>> score;
        for (std::size_t v = 1; v < variants.size(); ++v) {
          std::vector<double> s;
          for (const WalkScore& ws : result.scores[v]) s.push_back(ws.ok ? ws.mean_m(m) : std::nan(""));
          score.push_back(std::move(s));
        }
        cvs.push_back({m, leave_one_group_out(score, fold_labels, datasets)});
      }
      summary["sweep"]["cross_validation"] = cross_validation_json(grid, walks, cvs, *folds);
      md += cross_validation_md(grid, walks, cvs, *folds);
    }
    md += "## Sweep\n\n| point |";
    for (Method m : methods) md += std::string(" ") + to_string(m) + " |";
    md += " dataset |\n| --- |";
    for (std::size_t k = 0; k < methods.size(); ++k) md += " --- |";
    md += " --- |\n";
    for (std::size_t i = 0; i < grid.size(); ++i) {
      for (const DatasetFigures& d : sweep_figures[i]) {
        md += "| " + grid[i].label() + " |";
        for (const MethodSetFigures& f : d.methods) md += " " + (f.walks ? format_fixed(f.mean_of_means_m, 2) : std::string("–")) + " |";
        md += " " + d.dataset + " |\n";
      }
    }
    md += "\n";
    if (report) {
      for (std::size_t di = 0; di < sweep_figures.front().size(); ++di) {
        std::vector<double> x;
        QStringList labels;
        for (std::size_t i = 0; i < grid.size(); ++i) {
          x.push_back(sweeps.size() == 1 ? grid[i].values.front().second : static_cast<double>(i));
          if (sweeps.size() > 1) labels << QString::fromStdString(grid[i].label());
        }
        std::vector<std::vector<double>> y(methods.size(), std::vector<double>(grid.size()));
        for (std::size_t k = 0; k < methods.size(); ++k) {
          for (std::size_t i = 0; i < grid.size(); ++i) {
            const MethodSetFigures& f = sweep_figures[i][di].methods[k];
            y[k][i] = f.walks ? f.mean_of_means_m : std::nan("");
          }
        }
        widgets::SweepPlot plot;
        const QString name = QString::fromStdString(sweep_figures.front()[di].dataset);
        plot.show_sweep(QObject::tr("Sensitivity, %1").arg(name),
                        sweeps.size() == 1 ? QString::fromStdString(std::string(sweeps.front().row->key)) : QObject::tr("grid point"), x, labels,
                        methods, y);
        sweep_pngs.push_back(widgets::plot_png(plot, 720, 440));
        write_file_atomically(*out + "/sweep_" + name.toStdString() + ".png", sweep_pngs.back().toStdString());
      }
    }
  }
  if (calibrate_by) md += calibrated_section(walks, fits, *calibrate_by, base, jobs, mpf_seeds, methods, baseline, *out, summary);
  write_file_atomically(*out + "/summary.json", summary.dump(2) + "\n");
  write_file_atomically(*out + "/summary.md", md);
  write_file_atomically(*out + "/headline.md",
                        headline_md(figures, baseline, std::find(methods.begin(), methods.end(), Method::rkhd) != methods.end() ? Method::rkhd : methods.back()));
  if (report) {
    widgets::WalkSetReport r;
    r.title = QObject::tr("Headway: %1 walks").arg(walks.size());
    r.provenance = QString::fromStdString(command);
    r.walks = walks;
    r.scores = result.scores[0];
    r.methods = methods;
    r.figures = figures;
    r.tables_md = QString::fromStdString(md);
    r.sweep_pngs = sweep_pngs;
    r.walk_pngs = walk_pngs;
    for (const WalkEntry& w : walks) r.walk_links.push_back(QStringLiteral("walks/%1/summary.json").arg(QString::fromStdString(w.name)));
    widgets::write_walk_set_report(*out, r);
  }
  std::cerr << walks.size() - failed << " of " << walks.size() << " walks evaluated";
  if (!grid.empty()) std::cerr << " under " << grid.size() << " sweep points";
  std::cerr << " -> " << *out << "/summary.md\n";
  return failed == 0 ? 0 : 1;
}

}  // namespace headway::cli
