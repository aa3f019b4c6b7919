// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/heading_plot.hpp"

#include <algorithm>
#include <cmath>

#include "headway/base/angles.hpp"
#include "headway/widgets/method_style.hpp"
#include "decimated_graph.hpp"
#include "shaded_windows.hpp"
#include "plot_drawing.hpp"

namespace headway::widgets {
namespace {

// Tick labels of an unwrapped heading axis, folded back into [0, 360).
class AzimuthTicker : public QCPAxisTickerFixed {
 protected:
  QString getTickLabel(double tick, const QLocale&, QChar, int) override {
    return QString::number(wrap360(std::round(tick)), 'f', 0);
  }
};

// The raw heading made continuous through north, within one band: it is unwrapped, and folded
// back into [0, 360) (with a gap) only when it leaves [−180°, 540°), so a corridor at 0° is not cut
// in two and a walk of many loops keeps a readable axis. Other series are placed on the same
// band, each value the turn nearest to the raw heading of its step.
constexpr double kBandLow = -180.0, kBandHigh = 540.0;
QVector<double> unwrap(const QVector<double>& azimuth) {
  QVector<double> u(azimuth.size());
  for (qsizetype i = 0; i < u.size(); ++i) {
    u[i] = i == 0 ? azimuth[0] : u[i - 1] + angle_diff(azimuth[i], azimuth[i - 1]);
    if (u[i] < kBandLow || u[i] >= kBandHigh) u[i] = wrap360(u[i]);
  }
  return u;
}
QVector<double> unwrap_near(const QVector<double>& azimuth, const QVector<double>& raw, const QVector<double>& raw_unwrapped) {
  QVector<double> u(azimuth.size());
  for (qsizetype i = 0; i < u.size(); ++i) u[i] = raw_unwrapped[i] + angle_diff(azimuth[i], raw[i]);
  return u;
}
// A graph of one point a step: on the screen it draws the few points a column of pixels needs
// (a ten-hour walk has thirty steps a column), in PDF and SVG every point.
QCPGraph* add_step_graph(QCustomPlot* plot) { return new DecimatedGraph(plot->xAxis, plot->yAxis); }

// A gap (NaN) wherever a banded series folds back.
void set_banded_data(QCPGraph* g, const QVector<double>& x, const QVector<double>& y) {
  QVector<double> xs, ys;
  insert_wrap_gaps(x, y, xs, ys);
  g->setData(xs, ys, true);
}

}  // namespace

void HeadingPlot::show_analysis(const Analysis& a, const PlotContext& ctx) {
  reset(ctx.title + QStringLiteral(": headings"));
  step_axis_ = true;
  set_axis_titles(QStringLiteral("step"), QStringLiteral("heading (°, clockwise from north or plan up)"));
  const QVector<double> x = step_axis(a.pdr().steps.size());
  // Headings are drawn unwrapped (continuous through north); the labels read as azimuths.
  QVector<double> raw;
  for (const Step& s : a.pdr().steps) raw.push_back(s.heading_raw_deg);
  const QVector<double> raw_u = unwrap(raw);
  QCPGraph* rg = add_step_graph(this);
  set_banded_data(rg, x, raw_u);
  rg->setPen(line_pen(kRawColor, 2.5, x.size()));
  rg->setName(QStringLiteral("raw ξ (= OHD)"));
  if (a.methods) {
    for (Method m : kMethods) {
      if (m == Method::ohd || !a.has(m) || !ctx.visible_method(m)) continue;
      QCPGraph* g = add_step_graph(this);
      set_banded_data(g, x, unwrap_near(qvec(a.result(m).heading_deg), raw, raw_u));
      g->setPen(line_pen(method_color(m), 1.3, x.size()));
      g->setName(method_label(m));
    }
    QVector<double> tx, ty;
    for (std::size_t i = 0; i < a.pdr().steps.size(); ++i) {
      if (!a.methods->turning[i]) continue;
      tx.push_back(static_cast<double>(i));
      ty.push_back(raw_u[static_cast<qsizetype>(i)]);
    }
    QCPGraph* t = add_step_graph(this);
    t->setData(tx, ty, true);
    t->setLineStyle(QCPGraph::lsNone);
    t->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssTriangle, QPen(Qt::black), QBrush(Qt::white), 7));
    t->setName(QStringLiteral("turning step (eq. 7)"));
  }
  xAxis->setRange(-1.0, std::max<double>(1.0, static_cast<double>(a.pdr().steps.size())));
  double lo = 0.0, hi = 360.0;
  if (!raw_u.isEmpty()) {
    lo = *std::min_element(raw_u.begin(), raw_u.end()) - 30.0;
    hi = *std::max_element(raw_u.begin(), raw_u.end()) + 30.0;
  }
  yAxis->setRange(lo, hi);
  for (double d : a.directions_deg) {  // every turn of each corridor direction in view
    for (double v = d + 360.0 * std::floor((lo - d) / 360.0); v <= hi; v += 360.0) {
      if (v < lo) continue;
      auto* l = new QCPItemStraightLine(this);
      l->point1->setCoords(0.0, v);
      l->point2->setCoords(1.0, v);
      l->setPen(QPen(kCorridorColor, 1.0, Qt::DashLine));
    }
  }
  if (a.methods) {  // the training windows: yellow fitted, grey rejected by the gate
    auto* windows = new ShadedWindows(this, lo, hi);
    for (const StraightSegment& seg : a.methods->segments) {
      if (!seg.mean_heading_deg) continue;
      windows->add(static_cast<double>(seg.training_steps.front()) - 0.5,
                   static_cast<double>(seg.training_steps.back()) + 0.5,
                   seg.fitted ? QColor(255, 238, 196) : QColor(234, 234, 234));
    }
  }
  QSharedPointer<AzimuthTicker> ticker(new AzimuthTicker);
  ticker->setTickStep(hi - lo > 600.0 ? 90.0 : 45.0);
  yAxis->setTicker(ticker);
  axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | (ctx.live ? Qt::AlignLeft : Qt::AlignRight));
}

}  // namespace headway::widgets
