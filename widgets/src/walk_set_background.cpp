// SPDX-License-Identifier: GPL-3.0-or-later
#include "walk_set_background.hpp"

#include <QFileInfo>
#include <exception>

#include "headway/base/diagnostics.hpp"
#include "headway/evaluation/set_tables.hpp"
#include "headway/io/find_recordings.hpp"
#include "headway/widgets/walk_set_report.hpp"

namespace headway::widgets {

FoundWalkSet find_walk_set(const std::string& path, const std::vector<BroughtTrajectory>& given) {
  FoundWalkSet found;
  try {
    if (QFileInfo(QString::fromStdString(path)).isDir() && !is_recording(path)) {
      found.walks = walks_in_folder(path, find_recordings(path));
      if (found.walks.empty()) throw InputError(path, 0, "no recordings found in this folder");
    } else {
      found.walks = read_walk_manifest(path);
      if (found.walks.empty()) throw InputError(path, 0, "the manifest lists no walks");
    }
    found.brought = brought_trajectories(found.walks, given);
    found.methods.assign(std::begin(kMethods), std::end(kMethods));
    for (const BroughtTrajectory& b : found.brought) found.methods.push_back(b.method);
  } catch (const std::exception& e) {
    found.walks.clear();
    found.error = e.what();
  }
  return found;
}

EvaluatedWalkSet evaluate_walk_set_run(const WalkSetRun& run) {
  EvaluatedWalkSet out;
  WalkSetProgress progress;
  progress.cancel = run.cancel.get();
  progress.walk_done = [done = run.done](std::size_t n, std::size_t, const WalkEntry&) { done->store(n); };
  out.result = evaluate_walk_set(run.walks, {run.options}, run.threads, progress, true, run.mpf_seeds, run.brought);
  if (out.result.cancelled) return out;
  const std::vector<WalkScore>& scores = out.result.scores.front();
  out.rows = walk_rows(scores, run.methods);
  out.figures = summarise_walk_set(out.result.walks, scores, run.methods, Method::ghd);
  out.summary_md = with_mpf_seeds_note(summary_md(out.figures, Method::ghd, "Walk set: " + std::to_string(run.walks.size()) + " walks"),
                                       out.result.mpf_seeds, out.result.mpf_first_seed);
  out.tables_html = markdown_tables_to_html(QString::fromStdString(out.summary_md));
  return out;
}

}  // namespace headway::widgets
