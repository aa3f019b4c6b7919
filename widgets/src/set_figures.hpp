// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The walk set's figures, per dataset (not "all"): the error CDF, the walks' mean errors sorted,
// against walk length, the error against distance walked, and per group. One list for the report (walk_set_figures, as PNG files)
// and the Walks panel's Set tab, which draws one per turn of the event loop so that the window
// repaints between them.
#include <QImage>
#include <QString>
#include <memory>
#include <vector>

#include <qcustomplot.h>

#include "headway/evaluation/set_summary.hpp"

namespace headway::widgets {

struct SetFigureSpec {
  enum class Kind { error_cdf, sorted_walk_errors, error_against_length, error_growth, errors_by_group };
  Kind kind = Kind::error_cdf;
  std::size_t dataset = 0;  ///< its index in the set's figures
  QString name;             ///< the file stem: KIND_DATASET ("cdf_msilc2020"), unique in the set
  QString caption;          ///< its title
  int width_px = 640, height_px = 440;
};

/// The figures of these datasets, in the report's order.
std::vector<SetFigureSpec> set_figure_specs(const std::vector<DatasetFigures>& figures, const std::vector<WalkEntry>& walks);

/// The plot of one of them, ready to render at its size.
std::unique_ptr<QCustomPlot> make_set_figure(const SetFigureSpec& spec, const std::vector<DatasetFigures>& figures,
                                             const std::vector<WalkEntry>& walks, const std::vector<WalkScore>& scores,
                                             const std::vector<Method>& methods);

/// It drawn into an image at its size.
QImage draw_set_figure(const SetFigureSpec& spec, const std::vector<DatasetFigures>& figures,
                       const std::vector<WalkEntry>& walks, const std::vector<WalkScore>& scores,
                       const std::vector<Method>& methods);

}  // namespace headway::widgets
