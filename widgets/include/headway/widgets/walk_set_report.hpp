// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The self-contained HTML report of a walk-set evaluation: the error CDF per dataset, each walk's
// mean error per method, the tables, a sweep's sensitivity, and each walk's trajectories (small,
// linked to the walk's own outputs). `headway-cli evaluate` and the GUI's Walks panel write it.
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
  std::vector<QByteArray> sweep_pngs;  ///< one per dataset, when a sweep ran
  std::vector<QByteArray> walk_pngs;   ///< per walk, its trajectories (empty: none)
  std::vector<QString> walk_links;     ///< per walk, a relative link to its outputs
};

/// A rendered figure of the set: its file stem ("cdf_ipin2023-t3", "walk_errors_msilc2020") and PNG.
struct SetFigure {
  QString name;
  QByteArray png;
};

/// The set's plots, per dataset: the error CDF and each walk's mean error per method.
std::vector<SetFigure> walk_set_figures(const WalkSetReport& r);

/// Composes the page around the figures (from walk_set_figures).
QString walk_set_report_html(const WalkSetReport& r, const std::vector<SetFigure>& figures);

/// Writes the set's figures (DIR/NAME.png) and DIR/report.html, atomically; throws
/// std::runtime_error naming the file on failure. `headway-cli evaluate` and the Walks panel call it.
void write_walk_set_report(const std::string& dir, const WalkSetReport& r);

/// Markdown headings, paragraphs and pipe tables as HTML (what summary.md holds).
QString markdown_tables_to_html(const QString& md);

}  // namespace headway::widgets
