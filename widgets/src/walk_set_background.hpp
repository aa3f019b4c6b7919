// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the Walks panel does off the GUI thread: finding a set's walks (a manifest read, a folder
// searched) and evaluating them, with everything the panel shows that does not draw: the set's
// figures per dataset (the bootstrap's intervals), the table's rows and the summary's tables.
// Nothing here touches a widget.
#include <QString>
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "headway/evaluation/set_summary.hpp"
#include "walk_set_table_model.hpp"

namespace headway::widgets {

/// A set's walks, or why there are none.
struct FoundWalkSet {
  std::vector<WalkEntry> walks;
  std::vector<BroughtTrajectory> brought;  ///< the trajectories given, then those of the manifest's trajectory_NAME columns
  std::vector<Method> methods;             ///< the set's methods: Headway's, then the brought ones
  std::string error;  ///< empty when the set was found
};

/// Reads a manifest, or searches a folder that is no recording itself, with the trajectories
/// `given` (NAME=PATTERN) brought beside its own; never throws.
FoundWalkSet find_walk_set(const std::string& path, const std::vector<BroughtTrajectory>& given = {});

/// One evaluation of a set, as the panel starts it.
struct WalkSetRun {
  std::vector<WalkEntry> walks;
  std::vector<BroughtTrajectory> brought;
  std::vector<Method> methods;  ///< what it is summarised with (FoundWalkSet::methods)
  AnalysisOptions options;
  unsigned threads = 1;
  int mpf_seeds = 1;
  std::shared_ptr<std::atomic<bool>> cancel;       ///< set to stop between walks
  std::shared_ptr<std::atomic<std::size_t>> done;  ///< walks evaluated so far
};

/// The evaluation and what the panel shows of it.
struct EvaluatedWalkSet {
  WalkSetResult result;
  std::vector<DatasetFigures> figures;  ///< empty when cancelled
  std::vector<WalkRow> rows;
  std::string summary_md;               ///< summary.md as `headway-cli evaluate` writes it
  QString tables_html;                  ///< the same tables as HTML
};

/// Evaluates the run's walks on its threads and summarises them against GHD.
EvaluatedWalkSet evaluate_walk_set_run(const WalkSetRun& run);

}  // namespace headway::widgets
