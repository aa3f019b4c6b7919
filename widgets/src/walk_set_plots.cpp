// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/walk_set_plots.hpp"

#include <QBuffer>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <string_view>

#include "headway/metrics/metrics.hpp"
#include "headway/widgets/method_style.hpp"
#include "set_plot_style.hpp"

namespace headway::widgets {
namespace {

// The walks' mean errors of a method, sorted; walks that failed or have none left out.
std::vector<double> sorted_walk_means(const std::vector<WalkScore>& scores, const std::vector<std::size_t>& walks, Method m) {
  std::vector<double> out;
  for (std::size_t w : walks) {
    const double v = scores[w].ok ? scores[w].mean_m(m) : std::nan("");
    if (!std::isnan(v)) out.push_back(v);
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct GroupOfWalks {
  std::string name;
  std::vector<std::size_t> walks;
};

// Names in the order a reader expects: runs of digits by their value ("trial2" before "trial10").
bool natural_less(const std::string& a, const std::string& b) {
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (digit(a[i]) && digit(b[j])) {
      std::size_t ie = i, je = j;
      while (ie < a.size() && digit(a[ie])) ++ie;
      while (je < b.size() && digit(b[je])) ++je;
      std::string_view x(a.data() + i, ie - i), y(b.data() + j, je - j);
      while (x.size() > 1 && x.front() == '0') x.remove_prefix(1);
      while (y.size() > 1 && y.front() == '0') y.remove_prefix(1);
      if (x.size() != y.size()) return x.size() < y.size();
      if (x != y) return x < y;
      i = ie;
      j = je;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

// The walks by group, in natural order of their names; where there are more than `most` groups,
// the `most` with the most walks. `groups_in_all` is set to how many there are.
std::vector<GroupOfWalks> largest_groups(const std::vector<WalkEntry>& entries, const std::vector<std::size_t>& walks,
                                         std::size_t most, std::size_t& groups_in_all) {
  std::map<std::string, std::vector<std::size_t>> by_name;
  for (std::size_t w : walks) by_name[entries[w].group].push_back(w);
  std::vector<GroupOfWalks> groups;
  for (auto& [name, members] : by_name) groups.push_back({name, std::move(members)});
  groups_in_all = groups.size();
  auto by_name_naturally = [](const GroupOfWalks& a, const GroupOfWalks& b) { return natural_less(a.name, b.name); };
  std::sort(groups.begin(), groups.end(), by_name_naturally);
  if (groups.size() <= most) return groups;
  std::stable_sort(groups.begin(), groups.end(), [](const auto& a, const auto& b) { return a.walks.size() > b.walks.size(); });
  groups.resize(most);
  std::sort(groups.begin(), groups.end(), by_name_naturally);
  return groups;
}

// A box of sorted values: quartiles, median, whiskers to the furthest values within 1.5
// interquartile ranges of the box, the values beyond as outliers.
void add_box(QCPStatisticalBox& boxes, double key, const std::vector<double>& sorted) {
  const double q1 = quantile_of_sorted(sorted, 0.25), q3 = quantile_of_sorted(sorted, 0.75);
  const double reach = 1.5 * (q3 - q1);
  double low = q1, high = q3;
  QVector<double> outliers;
  for (double v : sorted) {
    if (v < q1 - reach || v > q3 + reach) outliers << v;
    else {
      low = std::min(low, v);
      high = std::max(high, v);
    }
  }
  boxes.addData(key, low, q1, quantile_of_sorted(sorted, 0.5), q3, high, outliers);
}

}  // namespace

void ErrorCdfPlot::show_figures(const DatasetFigures& d) {
  start_set_plot(*this, tr("Position error CDF, %1 (%2 walks)").arg(QString::fromStdString(d.dataset)).arg(d.walks),
        tr("position error at the reference points (m)"), tr("fraction of reference points"));
  double max_x = 1.0;
  for (const MethodSetFigures& f : d.methods) {
    const Cdf c = empirical_cdf(f.pooled_errors_m);
    QVector<double> x, y;
    // A step function: each value rises from the fraction below it to its own.
    double below = 0.0;
    for (std::size_t i = 0; i < c.value.size(); ++i) {
      x << c.value[i] << c.value[i];
      y << below << c.fraction[i];
      below = c.fraction[i];
    }
    if (!c.value.empty()) max_x = std::max(max_x, c.value.back());
    QCPGraph* g = addGraph();
    g->setPen(method_pen(f.method));
    g->setName(tr("%1  p75 %2 m").arg(method_label(f.method)).arg(f.pooled_p75_m, 0, 'f', 2));
    g->setData(x, y, true);
  }
  xAxis->setRange(0.0, max_x * 1.02);
  yAxis->setRange(0.0, 1.02);
  axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignRight | Qt::AlignBottom);
}

void SortedWalkErrorsPlot::show_walks(const QString& title, const std::vector<WalkScore>& scores,
                                      const std::vector<std::size_t>& walks, const std::vector<Method>& methods) {
  start_set_plot(*this, title, tr("walks at or below the error (%)"), tr("mean position error of the walk (m)"));
  std::vector<double> shown_m;
  for (Method m : methods) {
    const std::vector<double> sorted = sorted_walk_means(scores, walks, m);
    if (sorted.empty()) continue;
    QVector<double> x, y;
    const double n = static_cast<double>(sorted.size());
    for (std::size_t i = 0; i < sorted.size(); ++i) {
      x << 100.0 * static_cast<double>(i + 1) / n;
      y << sorted[i];
    }
    shown_m.insert(shown_m.end(), sorted.begin(), sorted.end());
    QCPGraph* g = addGraph();
    g->setPen(method_pen(m));
    if (sorted.size() <= 40) g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 4));
    g->setName(tr("%1  median %2 m, %3 walks").arg(method_label(m)).arg(quantile_of_sorted(sorted, 0.5), 0, 'f', 2).arg(sorted.size()));
    g->setData(x, y, true);
  }
  xAxis->setRange(0.0, 100.0);
  yAxis->setRange(0.0, error_axis_top(*this, shown_m));
  axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignLeft | Qt::AlignTop);
}

void ErrorAgainstLengthPlot::show_walks(const QString& title, const std::vector<WalkScore>& scores,
                                        const std::vector<std::size_t>& walks, const std::vector<Method>& methods) {
  const QString length_axis = tr("walk length: the steps' summed length (m)");
  start_set_plot(*this, title, length_axis, tr("mean position error of the walk (m)"));
  legend_below(*this);
  double max_x = 1.0;
  std::vector<double> shown_m;
  for (Method m : methods) {
    std::vector<std::pair<double, double>> points;  // (length, error), by length
    for (std::size_t w : walks) {
      const double e = scores[w].ok ? scores[w].mean_m(m) : std::nan("");
      if (!std::isnan(e)) points.emplace_back(scores[w].distance_m, e);
    }
    if (points.empty()) continue;
    std::sort(points.begin(), points.end());
    QVector<double> x, y;
    for (const auto& [length_m, error_m] : points) {
      x << length_m;
      y << error_m;
      max_x = std::max(max_x, length_m);
      shown_m.push_back(error_m);
    }
    QColor dot = method_color(m);
    dot.setAlpha(points.size() > 100 ? 80 : 200);
    QCPGraph* dots = addGraph();
    dots->setLineStyle(QCPGraph::lsNone);
    dots->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, dot, points.size() > 100 ? 3.5 : 6));
    dots->setData(x, y, true);
    dots->setName(method_label(m));
    const auto [median_x, median_y] = binned_medians(points);
    if (median_x.isEmpty()) continue;
    dots->removeFromLegend();
    QCPGraph* line = addGraph();
    QPen pen = method_pen(m);
    pen.setWidthF(2.6);
    line->setPen(pen);
    line->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 5));
    line->setData(median_x, median_y, true);
    line->setName(method_label(m));
    xAxis->setLabel(tr("%1; lines: the median error of walks of similar length").arg(length_axis));
  }
  xAxis->setRange(0.0, max_x * 1.03);
  yAxis->setRange(0.0, error_axis_top(*this, shown_m));
}

void GroupErrorsBoxPlot::show_walks(const QString& title, const std::vector<WalkEntry>& entries,
                                    const std::vector<WalkScore>& scores, const std::vector<std::size_t>& walks,
                                    const std::vector<Method>& methods) {
  std::size_t groups_in_all = 0;
  const std::vector<GroupOfWalks> groups = largest_groups(entries, walks, kMostGroupsShown, groups_in_all);
  const QString shown_title = groups.size() < groups_in_all
                                  ? tr("%1 (the %2 largest of %3 groups)").arg(title).arg(groups.size()).arg(groups_in_all)
                                  : title;
  start_set_plot(*this, shown_title, tr("group (walks)"), tr("mean position error of the walk (m)"));
  legend_below(*this);
  auto ticker = QSharedPointer<QCPAxisTickerText>::create();
  for (std::size_t g = 0; g < groups.size(); ++g) {
    ticker->addTick(static_cast<double>(g + 1), QStringLiteral("%1 (%2)").arg(QString::fromStdString(groups[g].name)).arg(groups[g].walks.size()));
  }
  xAxis->setTicker(ticker);
  const QFont label_font(QStringLiteral("DejaVu Sans"), 8);
  xAxis->setTickLabelFont(label_font);
  if (groups.size() > 5) {  // slanted, each label from its group down to the right: room for the last one's
    constexpr double kSlantDeg = 35.0;
    xAxis->setTickLabelRotation(kSlantDeg);
    const double last_px = QFontMetricsF(label_font).horizontalAdvance(ticker->ticks().last());
    axisRect()->setMinimumMargins(QMargins(0, 0, static_cast<int>(last_px * std::cos(kSlantDeg * std::numbers::pi / 180.0)) + 6, 0));
  }
  std::vector<Method> shown;
  for (Method m : methods) {
    if (!sorted_walk_means(scores, walks, m).empty()) shown.push_back(m);
  }
  const double slot = 0.84 / static_cast<double>(std::max<std::size_t>(1, shown.size()));
  std::vector<double> shown_m;
  for (std::size_t k = 0; k < shown.size(); ++k) {
    auto* boxes = new QCPStatisticalBox(xAxis, yAxis);
    const QColor colour = method_color(shown[k]);
    boxes->setName(method_label(shown[k]));
    boxes->setPen(QPen(colour, 1.2));
    boxes->setBrush(QColor(colour.red(), colour.green(), colour.blue(), 60));
    boxes->setMedianPen(QPen(colour.darker(140), 2.2));
    boxes->setWhiskerPen(QPen(colour, 1.0));
    boxes->setWhiskerBarPen(QPen(colour, 1.0));
    boxes->setOutlierStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, colour, 3));
    boxes->setWidth(slot * 0.8);
    boxes->setWhiskerWidth(slot * 0.4);
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const std::vector<double> sorted = sorted_walk_means(scores, groups[g].walks, shown[k]);
      if (sorted.empty()) continue;
      const double key = static_cast<double>(g + 1) - 0.42 + slot * (static_cast<double>(k) + 0.5);
      add_box(*boxes, key, sorted);
      shown_m.insert(shown_m.end(), sorted.begin(), sorted.end());
    }
  }
  xAxis->setRange(0.5, static_cast<double>(groups.size()) + 0.5);
  yAxis->setRange(0.0, error_axis_top(*this, shown_m));
}

void SweepPlot::show_sweep(const QString& title, const QString& x_title, const std::vector<double>& x,
                           const QStringList& labels, const std::vector<Method>& methods,
                           const std::vector<std::vector<double>>& y) {
  start_set_plot(*this, title, x_title, tr("mean of the walks' mean errors (m)"));
  if (!labels.isEmpty()) {
    auto ticker = QSharedPointer<QCPAxisTickerText>::create();
    for (int i = 0; i < labels.size(); ++i) ticker->addTick(x[static_cast<std::size_t>(i)], labels[i]);
    xAxis->setTicker(ticker);
    xAxis->setTickLabelRotation(45);
  }
  double lo = 1e300, hi = -1e300, max_y = 0.0;
  for (double v : x) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  for (std::size_t k = 0; k < methods.size(); ++k) {
    QVector<double> xs, ys;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (std::isnan(y[k][i])) continue;
      xs << x[i];
      ys << y[k][i];
      max_y = std::max(max_y, y[k][i]);
    }
    QCPGraph* g = addGraph();
    g->setPen(method_pen(methods[k]));
    g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 5));
    g->setName(method_label(methods[k]));
    g->setData(xs, ys, true);
  }
  const double pad = hi > lo ? 0.05 * (hi - lo) : 0.5;
  xAxis->setRange(lo - pad, hi + pad);
  yAxis->setRange(0.0, std::max(1.0, max_y * 1.1));
  axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignRight | Qt::AlignTop);
}

QByteArray plot_png(QCustomPlot& plot, int width_px, int height_px) {
  plot.resize(width_px, height_px);
  plot.replot(QCustomPlot::rpImmediateRefresh);
  const QImage img = plot.toPixmap(width_px, height_px, 1.0).toImage();
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  img.save(&buffer, "PNG");
  return bytes;
}

}  // namespace headway::widgets
