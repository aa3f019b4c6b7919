// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <cmath>

#include "headway/widgets/method_style.hpp"
#include "headway/widgets/walk_set_plots.hpp"
#include "set_plot_style.hpp"

namespace headway::widgets {
namespace {

// Every (distance walked, error) of a method at the walks' truth points, by distance.
std::vector<std::pair<double, double>> error_by_distance(const std::vector<WalkScore>& scores, const std::vector<std::size_t>& walks,
                                                         Method m) {
  std::vector<std::pair<double, double>> points;
  for (std::size_t w : walks) {
    const WalkScore& s = scores[w];
    if (!s.ok) continue;
    const std::vector<double>& errors = s.score(m).position_errors_m;
    if (errors.size() != s.truth_walked_m.size()) continue;  // no score, or not at the truth's points
    for (std::size_t k = 0; k < errors.size(); ++k) points.emplace_back(s.truth_walked_m[k], errors[k]);
  }
  std::sort(points.begin(), points.end());
  return points;
}

std::optional<double> median_growth(const DatasetFigures& d, Method m) {
  for (const MethodSetFigures& f : d.methods) {
    if (f.method == m) return f.median_growth_m_per_100m;
  }
  return std::nullopt;
}

}  // namespace

void ErrorGrowthPlot::show_walks(const QString& title, const DatasetFigures& d, const std::vector<WalkScore>& scores,
                                 const std::vector<std::size_t>& walks, const std::vector<Method>& methods) {
  start_set_plot(*this, title, tr("distance walked along the truth (m); lines: the median error at similar distance"),
                 tr("position error at the truth point (m)"));
  legend_below(*this);
  legend->setWrap(2);  // the entries carry their slopes: two to a line
  double line_end_x = 1.0;
  std::vector<double> shown_m;
  for (Method m : methods) {
    const std::vector<std::pair<double, double>> points = error_by_distance(scores, walks, m);
    if (points.empty()) continue;
    auto [x, y] = binned_medians(points);
    const bool dots = x.isEmpty();
    if (dots) {
      for (const auto& [walked_m, error_m] : points) {
        x << walked_m;
        y << error_m;
      }
    }
    QCPGraph* g = addGraph();
    QPen pen = method_pen(m);
    pen.setWidthF(dots ? 1.0 : 2.4);
    g->setPen(pen);
    g->setLineStyle(dots ? QCPGraph::lsNone : QCPGraph::lsLine);
    g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, dots ? 5 : 4));
    g->setData(x, y, true);
    line_end_x = std::max(line_end_x, x.back());
    shown_m.insert(shown_m.end(), y.begin(), y.end());
    const std::optional<double> growth = median_growth(d, m);
    g->setName(growth ? tr("%1  %2 m/100 m").arg(method_label(m)).arg(*growth, 0, 'f', 2) : method_label(m));
  }
  for (Method m : methods) {  // the slopes, as far as the lines go (not extrapolated past them)
    const std::optional<double> growth = median_growth(d, m);
    if (!growth || error_by_distance(scores, walks, m).empty()) continue;
    QCPGraph* slope = addGraph();
    QPen pen = method_pen(m);
    pen.setStyle(Qt::DashLine);
    pen.setWidthF(1.2);
    slope->setPen(pen);
    slope->setData(QVector<double>{0.0, line_end_x}, QVector<double>{0.0, *growth * line_end_x / 100.0}, true);
    slope->removeFromLegend();
  }
  xAxis->setRange(0.0, line_end_x * 1.05);
  yAxis->setRange(0.0, error_axis_top(*this, shown_m, tr("point errors")));
}

}  // namespace headway::widgets
