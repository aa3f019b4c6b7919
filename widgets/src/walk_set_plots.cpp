// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/walk_set_plots.hpp"

#include <QBuffer>
#include <cmath>

#include "headway/widgets/method_style.hpp"

namespace headway::widgets {
namespace {

void start(QCustomPlot& p, const QString& title, const QString& x, const QString& y) {
  p.clearGraphs();
  p.clearItems();
  p.clearPlottables();
  if (p.plotLayout()->rowCount() > 1) p.plotLayout()->removeAt(0);
  p.plotLayout()->simplify();
  p.plotLayout()->insertRow(0);
  auto* t = new QCPTextElement(&p, title, QFont(QStringLiteral("DejaVu Sans"), 10, QFont::Bold));
  p.plotLayout()->addElement(0, 0, t);
  p.xAxis->setLabel(x);
  p.yAxis->setLabel(y);
  p.legend->setVisible(true);
  p.legend->setFont(QFont(QStringLiteral("DejaVu Sans"), 8));
  p.setBackground(Qt::white);
}

QPen method_pen(Method m) {
  QPen pen(method_color(m));
  pen.setWidthF(1.6);
  return pen;
}

}  // namespace

void ErrorCdfPlot::show_figures(const DatasetFigures& d) {
  start(*this, tr("Position error CDF, %1 (%2 walks)").arg(QString::fromStdString(d.dataset)).arg(d.walks),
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

void WalkErrorsPlot::show_walks(const QString& title, const std::vector<WalkEntry>& entries,
                                const std::vector<WalkScore>& scores, const std::vector<std::size_t>& walks,
                                const std::vector<Method>& methods) {
  start(*this, title, tr("walk"), tr("mean position error (m)"));
  auto ticker = QSharedPointer<QCPAxisTickerText>::create();
  for (std::size_t k = 0; k < walks.size(); ++k) {
    const WalkEntry& w = entries[walks[k]];
    ticker->addTick(static_cast<double>(k + 1), QString::fromStdString(w.group));
  }
  xAxis->setTicker(ticker);
  xAxis->setTickLabelRotation(60);
  xAxis->setTickLabelFont(QFont(QStringLiteral("DejaVu Sans"), 7));
  double max_y = 1.0;
  for (Method m : methods) {
    QVector<double> x, y;
    for (std::size_t k = 0; k < walks.size(); ++k) {
      const double v = scores[walks[k]].mean_m(m);
      if (std::isnan(v)) continue;
      x << static_cast<double>(k + 1);
      y << v;
      max_y = std::max(max_y, v);
    }
    QCPGraph* g = addGraph();
    g->setPen(method_pen(m));
    g->setLineStyle(QCPGraph::lsNone);
    g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, method_color(m), method_color(m), 6));
    g->setName(method_label(m));
    g->setData(x, y, true);
  }
  xAxis->setRange(0.3, static_cast<double>(walks.size()) + 0.7);
  yAxis->setRange(0.0, max_y * 1.08);
  axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignLeft | Qt::AlignTop);
}

void SweepPlot::show_sweep(const QString& title, const QString& x_title, const std::vector<double>& x,
                           const QStringList& labels, const std::vector<Method>& methods,
                           const std::vector<std::vector<double>>& y) {
  start(*this, title, x_title, tr("mean of the walks' mean errors (m)"));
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
