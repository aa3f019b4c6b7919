// SPDX-License-Identifier: GPL-3.0-or-later
// headway-cli evaluate SET... --out DIR [run options] [--methods LIST] [--jobs N]
//   [--sweep KEY=V1,V2,...]... [--folds COLUMN] [--baseline METHOD] [--no-report]
// Every method on a set of walks (a manifest or a folder): per-walk metrics, per-dataset figures
// with a paired bootstrap against a baseline, a sweep of any numeric parameter with
// leave-one-group-out cross-validation (evaluate_sweep.hpp), and a self-contained HTML report.
#include <unistd.h>

#include <condition_variable>
#include <deque>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "arguments.hpp"
#include "commands.hpp"
#include "headway/evaluation/set_tables.hpp"
#include "headway/evaluation/walker_transfer.hpp"
#include "floor_image.hpp"
#include "headway/io/file_output.hpp"
#include "headway/io/find_recordings.hpp"
#include "headway/pipeline/method_registry.hpp"
#include "headway/widgets/analysis_plots.hpp"
#include "headway/widgets/walk_set_plots.hpp"
#include "headway/widgets/walk_set_report.hpp"
#include "method_options.hpp"
#include "parameter_flags.hpp"
#include "run_outputs.hpp"
#include "run_request.hpp"
#include "evaluate_request.hpp"
#include "evaluate_partial.hpp"
#include "evaluate_sweep.hpp"

namespace headway::cli {
namespace fs = std::filesystem;
namespace {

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
// go on with the other walks. A worker waits while `most` analyses are queued, so that memory does
// not grow with the set when drawing is slower than analysing.
struct ThumbnailQueue {
  struct Item {
    std::size_t walk = 0;
    std::shared_ptr<const Analysis> analysis;
    AnalysisOptions options;
  };
  std::mutex lock;
  std::condition_variable ready, room;
  std::deque<Item> items;
  std::size_t most = 4;
  bool finished = false;
};

QByteArray trajectory_png(const Analysis& a, const AnalysisOptions& o, const WalkEntry& w,
                          const std::vector<BroughtTrajectory>& brought) {
  widgets::TrajectoryPlot plot;
  widgets::PlotContext ctx;
  ctx.title = QString::fromStdString(w.name);
  ctx.plan = o.plan;
  ctx.floor_image = load_floor_image(o.plan, w.plan.value_or(""));
  for (const BroughtTrajectory& b : brought) {
    try {
      ctx.brought.push_back({b.method, read_brought_track(brought_path(b, w))});
    } catch (const std::exception&) {  // its error is the walk's row in walks.csv
    }
  }
  plot.show_analysis(a, ctx);
  plot.prepare_for_size(480, 380);
  return widgets::plot_png(plot, 480, 380);
}

// The walk set again, each walk with K calibrated on the other groups' walks of its walker
// (calibration.csv; summary.json "calibrated"); returns the section of summary.md.
std::string calibrated_section(const EvaluateRequest& req, const std::vector<WalkEntry>& walks,
                               const std::vector<std::optional<StraightLegFit>>& fits, nlohmann::json& summary) {
  const std::string& walker_column = *req.calibrate_by;
  const Method baseline = req.baseline;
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
  write_file_atomically(req.out + "/calibration.csv", csv);
  const WalkSetResult r = evaluate_walk_set(calibrated, {req.base.options}, req.jobs, {}, req.base.auto_plan, req.mpf_seeds, req.brought);
  const std::vector<DatasetFigures> figures = summarise_walk_set(calibrated, r.scores[0], req.methods, baseline);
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

// Every walk evaluated on a worker thread; the trajectory figures drawn here, on the main thread
// (Qt's widgets live there), while the workers go on. Each walk's outputs go to walks/NAME/.
struct Evaluated {
  WalkSetResult result;
  std::vector<QString> walk_figures;  ///< per walk, its trajectories.png relative to r.out (empty: not written)
  std::vector<std::optional<StraightLegFit>> fits;  ///< with --calibrate-by: each walk's own K fit
};

Evaluated evaluate_walks(const EvaluateRequest& req, const std::vector<WalkEntry>& walks) {
  Evaluated e;
  e.walk_figures.resize(walks.size());
  e.fits.resize(walks.size());
  const bool terminal = ::isatty(STDERR_FILENO);
  ThumbnailQueue thumbs;
  thumbs.most = 2 * std::max(1u, req.jobs);
  WalkSetProgress progress;
  progress.walk_done = [&](std::size_t done, std::size_t total, const WalkEntry& w) {
    if (terminal) std::cerr << "\r\033[K[" << done << "/" << total << "] " << w.name << std::flush;
  };
  progress.first_variant = [&](std::size_t index, const Analysis& an, const AnalysisOptions& o) {
    const WalkEntry& w = walks[index];
    if (req.calibrate_by) e.fits[index] = fit_step_k_on_straight_legs(an.recording(), an.pdr(), o.pdr.step_k);
    write_run_outputs(an, o, req.out + "/walks/" + w.name, {false, w.plan.value_or(""), {}});
    if (!req.report) return;
    std::unique_lock guard(thumbs.lock);
    thumbs.room.wait(guard, [&] { return thumbs.items.size() < thumbs.most; });
    thumbs.items.push_back({index, std::make_shared<const Analysis>(an), o});
    thumbs.ready.notify_one();
  };
  std::thread runner([&] {
    e.result = evaluate_walk_set(walks, req.variants, req.jobs, progress, req.base.auto_plan, req.mpf_seeds, req.brought);
    const std::lock_guard guard(thumbs.lock);
    thumbs.finished = true;
    thumbs.ready.notify_one();
  });
  std::string thumb_error;
  while (true) {
    std::unique_lock guard(thumbs.lock);
    thumbs.ready.wait(guard, [&] { return thumbs.finished || !thumbs.items.empty(); });
    if (thumbs.items.empty() && thumbs.finished) break;
    ThumbnailQueue::Item item = std::move(thumbs.items.front());
    thumbs.items.pop_front();
    guard.unlock();
    thumbs.room.notify_all();
    try {
      const std::string figure = "walks/" + walks[item.walk].name + "/trajectories.png";
      write_file_atomically(req.out + "/" + figure, trajectory_png(*item.analysis, item.options, walks[item.walk], req.brought).toStdString());
      e.walk_figures[item.walk] = QString::fromStdString(figure);
    } catch (const std::exception& ex) {
      thumb_error = ex.what();
    }
  }
  runner.join();
  if (terminal) std::cerr << "\r\033[K";
  if (!thumb_error.empty()) std::cerr << "warning: a trajectory figure was not written: " << thumb_error << '\n';
  return e;
}

// The plans found beside recordings and the walks that failed, on stderr; returns how many failed.
// The walks' warnings of one kind (a plan taken from beside the recording, whole or for its walls).
// Keyed by what the walks were told: "no plan or directions in the row: using the MS ILC floor files".
struct WarningKind {
  std::vector<std::string> lines;  ///< each walk's whole line
  std::set<std::string> sources;   ///< the distinct plans taken
};

// The lines of one kind of warning: every one for warnings.log (returned); on stderr the line itself
// where it is the only one, else `many` (their count and an example).
std::string warn_lines(const std::vector<std::string>& lines, const std::string& many) {
  std::string log;
  for (const std::string& l : lines) log += l + '\n';
  if (lines.size() == 1) std::cerr << lines.front() << '\n';
  else if (lines.size() > 1) std::cerr << many << '\n';
  return log;
}

// The walks on which a brought method's trajectory could not be scored: each line for
// warnings.log, and on stderr one line per method (the walk's own where it is the only one).
std::string report_brought(const std::vector<WalkEntry>& walks, const WalkSetResult& result) {
  std::map<std::string, std::vector<std::string>> lines;  // by method
  for (std::size_t w = 0; w < walks.size(); ++w) {
    for (const auto& [m, score] : result.scores[0][w].brought) {
      if (score.error.empty()) continue;
      const std::string name(method_info(m).name);
      lines[name].push_back(walks[w].recording + ": warning: " + name + " not scored: " + score.error);
    }
  }
  std::string log;
  for (const auto& [name, l] : lines) {
    log += warn_lines(l, "warning: " + std::to_string(l.size()) + " walks: " + name + " not scored (e.g. " + l.front() +
                             "; each in warnings.log)");
  }
  return log;
}

// Every walk's warnings and failures to OUT/warnings.log; on stderr one line per kind of warning
// (a walk's own line where it is the only one), and the first failures.
std::size_t report_walks(const std::vector<WalkEntry>& walks, const WalkSetResult& result, const std::string& out) {
  constexpr std::size_t kFailuresShown = 10;
  std::map<std::string, WarningKind> kinds;
  std::vector<std::string> failures, repeats;
  for (std::size_t w = 0; w < walks.size(); ++w) {
    const WalkScore& s = result.scores[0][w];
    if (!s.plan_source.empty()) {
      const std::string head = s.plan_walls_only ? "the row gives directions but no plan: MPF takes " : "no plan or directions in the row: using ";
      const std::string kind = head + s.plan_source.substr(0, s.plan_source.find(" in "));
      WarningKind& k = kinds[kind];
      k.lines.push_back(walks[w].recording + ": warning: " + head + s.plan_source + " (--no-auto-plan turns this off)");
      k.sources.insert(s.plan_source);
    }
    if (s.repeats) {
      const WalkEntry& first = walks[*s.repeats];
      repeats.push_back(walks[w].recording + ": warning: the same bytes as walk " + first.name + " (" + first.recording +
                        ") in the same kind of row: it is scored again, so the recording weighs more than once in the figures");
    }
    if (!s.ok) failures.push_back(failure_line(walks[w], s.error));
  }
  std::string log = report_brought(walks, result);
  if (!repeats.empty()) {
    log += warn_lines(repeats, "warning: " + std::to_string(repeats.size()) +
                                   " walks repeat an earlier walk of the set byte for byte and are scored again (e.g. " +
                                   repeats.front() + "; each in warnings.log)");
  }
  for (const auto& [what, k] : kinds) {
    log += warn_lines(k.lines, "warning: " + std::to_string(k.lines.size()) + " walks: " + what + " beside them (" +
                                   std::to_string(k.sources.size()) + (k.sources.size() == 1 ? " plan" : " plans") +
                                   "; e.g. " + k.lines.front() + "; each walk in warnings.log)");
  }
  for (std::size_t f = 0; f < failures.size(); ++f) {
    log += failures[f] + '\n';
    if (f < kFailuresShown) std::cerr << failures[f] << '\n';
  }
  if (failures.size() > kFailuresShown) {
    std::cerr << failures.size() - kFailuresShown << " more walks failed (each in warnings.log)\n";
  }
  fs::create_directories(out);
  write_file_atomically(out + "/warnings.log", log);
  return failures.size();
}

void write_report(const EvaluateRequest& req, const std::vector<WalkEntry>& walks, const Evaluated& e,
                  const std::vector<DatasetFigures>& figures, const std::string& md, const std::vector<std::string>& sweep_figures) {
  widgets::WalkSetReport r;
  r.title = QObject::tr("Headway: %1 walks").arg(walks.size());
  r.provenance = QString::fromStdString(req.command);
  r.walks = walks;
  r.scores = e.result.scores[0];
  r.methods = req.methods;
  r.figures = figures;
  r.tables_md = QString::fromStdString(md);
  for (const std::string& f : sweep_figures) r.sweep_figures.push_back(QString::fromStdString(f));
  r.walk_figures = e.walk_figures;
  for (const WalkEntry& w : walks) r.walk_links.push_back(QStringLiteral("walks/%1/").arg(QString::fromStdString(w.name)));
  widgets::write_walk_set_report(req.out, r);
}

// The set's outputs from its walks' scores: walks.csv, summary.json/md, the sweep, the report.
int write_evaluation(const EvaluateRequest& req, const std::vector<WalkEntry>& walks, const Evaluated& e) {
  const std::size_t failed = report_walks(walks, e.result, req.out);
  fs::create_directories(req.out);
  const std::vector<DatasetFigures> figures = summarise_walk_set(walks, e.result.scores[0], req.methods, req.baseline);
  write_file_atomically(req.out + "/walks.csv", walks_csv(walks, e.result.scores[0], req.methods));
  nlohmann::json summary = summary_json(figures, req.baseline);
  summary["command"] = req.command;
  summary["walks"] = walks.size();
  summary["failed"] = failed;
  summary["mpf_seeds"] = req.mpf_seeds;
  summary["assumptions"] = assumptions_json(req.base.options.pdr);
  std::string md = with_mpf_seeds_note(summary_md(figures, req.baseline, "Walk set: " + std::to_string(walks.size()) + " walks"),
                                       req.mpf_seeds, req.base.options.mpf.filter.seed);
  const std::size_t first_table = md.find("\n### ");
  md.insert(first_table == std::string::npos ? md.size() : first_table + 1, assumptions_md(req.base.options.pdr));
  const SweepOutputs sweep = write_sweep_outputs(req, walks, e.result, summary);
  md += sweep.md;
  if (req.calibrate_by) md += calibrated_section(req, walks, e.fits, summary);
  write_file_atomically(req.out + "/summary.json", summary.dump(2) + "\n");
  write_file_atomically(req.out + "/summary.md", md);
  const bool with_rkhd = std::find(req.methods.begin(), req.methods.end(), Method::rkhd) != req.methods.end();
  write_file_atomically(req.out + "/headline.md", headline_md(figures, req.baseline, with_rkhd ? Method::rkhd : req.methods.back()));
  if (req.report) write_report(req, walks, e, figures, md, sweep.figures);
  std::cerr << walks.size() - failed << " of " << walks.size() << " walks evaluated";
  if (!req.grid.empty()) std::cerr << " under " << req.grid.size() << " sweep points";
  std::cerr << " -> " << req.out << "/summary.md\n";
  return failed == 0 ? 0 : 1;
}

// The brought methods: --trajectory's and the manifests' trajectory_NAME columns, scored after
// Headway's methods asked for.
void bring_trajectories(EvaluateRequest& req, const std::vector<WalkEntry>& walks) {
  try {
    req.brought = brought_trajectories(walks, req.brought);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("a manifest's trajectory column: ") + e.what());
  }
  for (const BroughtTrajectory& b : req.brought) req.methods.push_back(b.method);
}

// evaluate --merge DIR... --out DIR: the shards' scores put together, then the outputs of one run
// (the request is the shards' own arguments); each walk's outputs are copied beside them.
int merge_shards(const std::vector<std::string>& all_args) {
  std::vector<std::string> dirs;
  std::optional<std::string> out;
  for (std::size_t i = 0; i < all_args.size(); ++i) {
    if (all_args[i] == "--merge") continue;
    if (all_args[i] == "--out" && i + 1 < all_args.size()) out = all_args[++i];
    else if (all_args[i].starts_with("--")) throw UsageError("evaluate --merge takes the shards' folders and --out DIR only, not " + all_args[i]);
    else dirs.push_back(all_args[i]);
  }
  if (!out || dirs.empty()) throw UsageError("evaluate --merge needs the shards' folders and --out DIR");
  std::vector<PartialResult> parts;
  for (const std::string& d : dirs) parts.push_back(read_partial(d));
  const PartialResult whole = merge_partials(parts);
  std::vector<std::string> args = whole.args;
  args.insert(args.end(), {"--out", *out});
  std::optional<EvaluateRequest> req = evaluate_request(args);
  if (!req) return 0;
  bring_trajectories(*req, whole.walks);
  Evaluated e;
  e.result = whole.result;
  e.walk_figures.resize(whole.walks.size());
  e.fits.resize(whole.walks.size());
  for (const PartialResult& p : parts) {
    std::error_code ec;
    if (fs::equivalent(fs::path(p.dir), fs::path(*out), ec)) continue;  // merged into a shard's own folder
    for (const WalkEntry& w : p.walks) {
      const fs::path from = fs::path(p.dir) / "walks" / w.name, to = fs::path(*out) / "walks" / w.name;
      if (!fs::exists(from)) continue;
      fs::create_directories(to);
      fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    }
  }
  for (std::size_t w = 0; w < whole.walks.size(); ++w) {
    const std::string figure = "walks/" + whole.walks[w].name + "/trajectories.png";
    if (fs::exists(fs::path(*out) / figure)) e.walk_figures[w] = QString::fromStdString(figure);
  }
  return write_evaluation(*req, whole.walks, e);
}

}  // namespace

int command_evaluate(const std::vector<std::string>& all_args) {
  if (std::find(all_args.begin(), all_args.end(), "--merge") != all_args.end()) return merge_shards(all_args);
  std::optional<EvaluateRequest> request = evaluate_request(all_args);
  if (!request) return 0;  // the help
  EvaluateRequest& req = *request;
  std::vector<WalkEntry> walks = read_sets(req.sets);
  bring_trajectories(req, walks);
  PartialResult partial;
  if (req.shards > 1) {  // every N-th walk from the K-th, named as in the whole set
    partial.walks_in_set = walks.size();
    std::vector<WalkEntry> mine;
    for (std::size_t i = req.shard - 1; i < walks.size(); i += req.shards) {
      partial.indices.push_back(i);
      mine.push_back(walks[i]);
    }
    walks = std::move(mine);
  }
  const Evaluated e = evaluate_walks(req, walks);
  if (req.shards > 1) {
    partial.args = req.set_args;
    partial.shard = req.shard;
    partial.shards = req.shards;
    partial.walks = walks;
    partial.result = e.result;
    fs::create_directories(req.out);
    write_file_atomically(req.out + "/partial.json", partial_json(partial).dump() + "\n");
  }
  return write_evaluation(req, walks, e);
}

}  // namespace headway::cli
