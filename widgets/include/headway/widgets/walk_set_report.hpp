// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The HTML report of a walk-set evaluation, report.html, with its figures as PNG files beside it
// (figures/NAME.png, loaded lazily; never embedded): per dataset the error CDF, the walks' mean
// errors sorted, against walk length and per group; the tables; a sweep's sensitivity; the
// worst walks of each method with their trajectories; and every walk in one table that sorts by
// any column and filters by group and method, each row linked to the walk's own outputs. It reads
// the same at 30 walks and at 5,000. `headway-cli evaluate` and the GUI's Walks panel write it.
#include <QByteArray>
#include <QString>
#include <string>
#include <vector>

#include "headway/evaluation/set_summary.hpp"

namespace headway::widgets {

struct WalkSetReport {
  QString title;
  QString provenance;                  ///< the version, command and options: how to redo it
  std::vector<WalkEntry> walks;
  std::vector<WalkScore> scores;
  std::vector<Method> methods;
  std::vector<DatasetFigures> figures;
  QString tables_md;                   ///< summary.md (and the cross-validation), Markdown tables
  /// The sensitivity figures' PNG files, one per dataset when a sweep ran, relative to the
  /// report's folder ("sweep_ipin2023-t3.png").
  std::vector<QString> sweep_figures;
  /// Per walk, its trajectories' PNG file relative to the report's folder
  /// ("walks/NAME/trajectories.png"); empty (or shorter than `walks`): none.
  std::vector<QString> walk_figures;
  /// Per walk, a relative link to its outputs ("walks/NAME/"); empty: none.
  std::vector<QString> walk_links;
};

/// A rendered figure of the set: its file relative to the report's folder
/// ("figures/cdf_ipin2023-t3.png"), what it shows (the image's alt text) and its PNG.
struct SetFigure {
  QString dataset;
  QString file;
  QString caption;
  QByteArray png;
  int width_px = 0, height_px = 0;
};

/// The set's plots, per dataset (not "all"): the error CDF, the walks' mean errors sorted, against
/// walk length, and per group.
std::vector<SetFigure> walk_set_figures(const WalkSetReport& r);

/// Composes the page around the figures (from walk_set_figures), which it references by file.
QString walk_set_report_html(const WalkSetReport& r, const std::vector<SetFigure>& figures);

/// Writes the set's figures (DIR/figures/NAME.png) and DIR/report.html, atomically; throws
/// std::runtime_error naming the file on failure. `headway-cli evaluate` and the Walks panel call it.
void write_walk_set_report(const std::string& dir, const WalkSetReport& r);

/// Markdown headings, paragraphs and pipe tables as HTML (what summary.md holds), a table row per
/// line.
QString markdown_tables_to_html(const QString& md);

}  // namespace headway::widgets
