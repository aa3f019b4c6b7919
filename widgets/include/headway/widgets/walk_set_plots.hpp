// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The plots of a walk-set evaluation (QCustomPlot): the cumulative distribution of the
// reference-point errors per method (the figure indoor-positioning papers show), the walks' mean
// errors sorted, against walk length and per group, the error against distance walked, and a
// sweep's sensitivity. The GUI's Set tab
// and `headway-cli evaluate`'s report draw the same widgets.
#include <QByteArray>
#include <QString>
#include <QStringList>
#include <vector>

#include <qcustomplot.h>

#include "headway/evaluation/set_summary.hpp"

namespace headway::widgets {

/// Error CDF of one dataset: x the position error (m), y the fraction of reference points at or
/// below it, one line per method in its colour; the legend gives each method's p75.
class ErrorCdfPlot : public QCustomPlot {
 public:
  using QCustomPlot::QCustomPlot;
  void show_figures(const DatasetFigures& d);
};

/// The walks' mean position errors of each method, sorted: x the percentage of the method's walks
/// at or below the error (y, m), one curve per method. Reads the same at 10 walks and at 10,000.
class SortedWalkErrorsPlot : public QCustomPlot {
 public:
  using QCustomPlot::QCustomPlot;
  /// `walks` are the indices (into `scores`) of the walks to show.
  void show_walks(const QString& title, const std::vector<WalkScore>& scores, const std::vector<std::size_t>& walks,
                  const std::vector<Method>& methods);
};

/// Each walk's mean position error (y, m) against its length (x, m: the steps' summed length), a
/// dot per walk and method; with enough walks, a line per method through the median error of walks
/// of similar length.
class ErrorAgainstLengthPlot : public QCustomPlot {
 public:
  using QCustomPlot::QCustomPlot;
  void show_walks(const QString& title, const std::vector<WalkScore>& scores, const std::vector<std::size_t>& walks,
                  const std::vector<Method>& methods);
};

/// The position error at each truth point (y, m) against the distance walked along the truth to it
/// (x, m), the points of a dataset's walks pooled: per method, a line through the median error of
/// points at similar distance walked (dots below 30 points), and a dashed line from the origin, as
/// far as those lines go, at its median error growth over walks (m per 100 m: the PDR benchmarking committee's error
/// accumulation gradient), which its legend entry gives.
class ErrorGrowthPlot : public QCustomPlot {
 public:
  using QCustomPlot::QCustomPlot;
  void show_walks(const QString& title, const DatasetFigures& d, const std::vector<WalkScore>& scores,
                  const std::vector<std::size_t>& walks, const std::vector<Method>& methods);
};

/// The walks' mean position errors per group (WalkEntry::group) and method: a box per group and
/// method (quartiles, median, whiskers to the furthest walk within 1.5 interquartile ranges, dots
/// beyond), the groups along x with their walk counts. At most kMostGroupsShown groups, the largest.
class GroupErrorsBoxPlot : public QCustomPlot {
 public:
  static constexpr std::size_t kMostGroupsShown = 24;
  using QCustomPlot::QCustomPlot;
  void show_walks(const QString& title, const std::vector<WalkEntry>& entries, const std::vector<WalkScore>& scores,
                  const std::vector<std::size_t>& walks, const std::vector<Method>& methods);
};

/// A sweep's sensitivity: the mean of the walks' mean errors (y) against the swept value (x) for
/// each method, one dataset.
class SweepPlot : public QCustomPlot {
 public:
  using QCustomPlot::QCustomPlot;
  /// `x` the value of each grid point (or its index), `labels` their text when several options
  /// are swept together (empty: numeric axis); `y[k][i]` method k at grid point i.
  void show_sweep(const QString& title, const QString& x_title, const std::vector<double>& x, const QStringList& labels,
                  const std::vector<Method>& methods, const std::vector<std::vector<double>>& y);
};

/// The PNG of any plot at a size (device pixels = logical).
QByteArray plot_png(QCustomPlot& plot, int width_px, int height_px);

}  // namespace headway::widgets
