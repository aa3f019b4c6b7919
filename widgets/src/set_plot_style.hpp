// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The look every walk-set plot shares (walk_set_plots.hpp): a title above the axes, the legend
// below them, methods' pens, an error axis that a few far errors do not flatten, and a trend through
// many points.
#include <QString>
#include <QVector>
#include <utility>
#include <vector>

#include <qcustomplot.h>

#include "headway/pipeline/analysis.hpp"

namespace headway::widgets {

/// Clears the plot and sets its title and axis titles, the legend inside the axes.
void start_set_plot(QCustomPlot& p, const QString& title, const QString& x, const QString& y);
/// The legend in a row of its own below the axes, three entries to a line.
void legend_below(QCustomPlot& p);
QPen method_pen(Method m);
/// The top of the error axis for these errors; where a few lie far above the rest, below them,
/// with a note of how many of `what` ("walk means") are off the scale.
double error_axis_top(QCustomPlot& p, std::vector<double> errors_m, const QString& what = QObject::tr("walk means"));
/// Points sorted by x cut into bins of equal count: each bin's median x and median y (empty below 30 points).
std::pair<QVector<double>, QVector<double>> binned_medians(const std::vector<std::pair<double, double>>& points);

}  // namespace headway::widgets
