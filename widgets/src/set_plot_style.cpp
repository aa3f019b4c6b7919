// SPDX-License-Identifier: GPL-3.0-or-later
#include "set_plot_style.hpp"

#include <algorithm>
#include <cmath>

#include "headway/metrics/metrics.hpp"
#include "headway/widgets/method_style.hpp"

namespace headway::widgets {

void start_set_plot(QCustomPlot& p, const QString& title, const QString& x, const QString& y) {
  p.clearGraphs();
  p.clearItems();
  p.clearPlottables();
  if (p.legend->layout() == p.plotLayout()) {  // below the axes (legend_below): back inside them
    p.plotLayout()->take(p.legend);
    p.plotLayout()->simplify();
    p.axisRect()->insetLayout()->addElement(p.legend, Qt::AlignRight | Qt::AlignTop);
    p.legend->setFillOrder(QCPLegend::foRowsFirst);
  }
  if (p.plotLayout()->rowCount() > 1) p.plotLayout()->removeAt(0);
  p.plotLayout()->simplify();
  p.plotLayout()->insertRow(0);
  auto* t = new QCPTextElement(&p, title, QFont(QStringLiteral("DejaVu Sans"), 10, QFont::Bold));
  p.plotLayout()->addElement(0, 0, t);
  p.xAxis->setLabel(x);
  p.yAxis->setLabel(y);
  p.xAxis->setTickLabelRotation(0);
  p.axisRect()->setMinimumMargins(QMargins());
  p.legend->setVisible(true);
  p.legend->setFont(QFont(QStringLiteral("DejaVu Sans"), 8));
  p.setBackground(Qt::white);
}

// The legend in a row of its own below the axes, three entries to a line: over the plot it would
// hide walks.
void legend_below(QCustomPlot& p) {
  const int row = p.plotLayout()->rowCount();
  p.plotLayout()->addElement(row, 0, p.legend);
  p.legend->setFillOrder(QCPLegend::foColumnsFirst);
  p.legend->setWrap(3);
  p.legend->setBorderPen(Qt::NoPen);
  p.plotLayout()->setRowStretchFactor(row, 0.001);
}

QPen method_pen(Method m) {
  QPen pen(method_color(m));
  pen.setWidthF(1.6);
  return pen;
}

// The top of the error axis: above the largest error, unless a few lie far above the rest (the
// largest over 1.5 times the 99th percentile): then 1.3 times that percentile, with a note of how
// many are off the scale.
double error_axis_top(QCustomPlot& p, std::vector<double> errors_m, const QString& what) {
  std::sort(errors_m.begin(), errors_m.end());
  if (errors_m.empty()) return 1.0;
  const double p99 = quantile_of_sorted(errors_m, 0.99), largest = errors_m.back();
  if (errors_m.size() < 50 || largest <= 1.5 * p99) return std::max(1.0, largest * 1.05);
  const double top = 1.3 * p99;
  const auto above = errors_m.end() - std::upper_bound(errors_m.begin(), errors_m.end(), top);
  auto* note = new QCPItemText(&p);
  note->position->setType(QCPItemPosition::ptAxisRectRatio);
  note->position->setCoords(0.99, 0.01);
  note->setPositionAlignment(Qt::AlignRight | Qt::AlignTop);
  note->setFont(QFont(QStringLiteral("DejaVu Sans"), 8));
  note->setColor(QColor(90, 90, 90));
  note->setText(QObject::tr("%1 %2 above %3 m, off the scale (the largest %4 m)").arg(above).arg(what).arg(top, 0, 'f', 1).arg(largest, 0, 'f', 1));
  return top;
}

// Points sorted by x cut into bins of equal count (at least 10 points each, at most 12 bins): each
// bin's median x and median y. Empty below 30 points, where a trend says little.
std::pair<QVector<double>, QVector<double>> binned_medians(const std::vector<std::pair<double, double>>& points) {
  QVector<double> mx, my;
  if (points.size() < 30) return {mx, my};
  const std::size_t bins = std::min<std::size_t>(12, points.size() / 10);
  for (std::size_t b = 0; b < bins; ++b) {
    const std::size_t from = b * points.size() / bins, to = (b + 1) * points.size() / bins;
    std::vector<double> xs, ys;
    for (std::size_t i = from; i < to; ++i) {
      xs.push_back(points[i].first);
      ys.push_back(points[i].second);
    }
    std::sort(ys.begin(), ys.end());
    mx << quantile_of_sorted(xs, 0.5);  // xs are sorted: the points are
    my << quantile_of_sorted(ys, 0.5);
  }
  return {mx, my};
}

}  // namespace headway::widgets
