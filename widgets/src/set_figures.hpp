// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The walk-set report's figures (walk_set_figures: per dataset its error CDF and each walk's mean
// error per method), each drawn on its own with the same plot, name and size as the report's, so
// that the Walks panel draws one per turn of the event loop and the window repaints between them.
#include <QImage>
#include <QString>
#include <vector>

#include "headway/evaluation/set_summary.hpp"

namespace headway::widgets {

struct SetFigureSpec {
  enum class Kind { error_cdf, walk_errors };
  Kind kind = Kind::error_cdf;
  std::size_t dataset = 0;  ///< its index in the set's figures
  QString name;             ///< as walk_set_figures names it ("cdf_msilc2020")
};

/// The report's figures of these datasets, in the report's order.
std::vector<SetFigureSpec> set_figure_specs(const std::vector<DatasetFigures>& figures);

/// Draws one of them (at the report's size, 640 × 440).
QImage draw_set_figure(const SetFigureSpec& spec, const std::vector<DatasetFigures>& figures,
                       const std::vector<WalkEntry>& walks, const std::vector<WalkScore>& scores,
                       const std::vector<Method>& methods);

}  // namespace headway::widgets
