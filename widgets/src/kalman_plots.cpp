// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/kalman_plots.hpp"

#include <algorithm>

#include "plot_drawing.hpp"

namespace headway::widgets {
namespace {

constexpr std::size_t kMaxMarkedUpdates = 300;  // beyond this, markers and segment lines are clutter

void mark_segments(QCustomPlot* plot, const HeadingMethodsResult& r) {
  if (r.kf_trace.size() > kMaxMarkedUpdates) return;
  for (std::size_t k = 1; k < r.kf_trace.size(); ++k) {
    if (r.kf_trace[k].segment == r.kf_trace[k - 1].segment) continue;
    auto* l = new QCPItemStraightLine(plot);
    l->point1->setCoords(static_cast<double>(k) + 0.5, 0.0);
    l->point2->setCoords(static_cast<double>(k) + 0.5, 1.0);
    l->setPen(QPen(QColor(150, 150, 150), 1.0, Qt::DotLine));
  }
}
const QColor kCoefficientColors[5] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40}, {148, 103, 189}};
const char* const kCoefficientNames[5] = {"A", "B", "C", "D", "E"};

bool has_rkhd_trace(const Analysis& a) { return a.robust && !a.robust->state_deg.empty(); }

QString why_no_rkhd_trace(const Analysis& a) {
  return a.robust ? QStringLiteral("the walk has no steps: RKHD's filter has no state to draw")
                  : QStringLiteral("no corridor directions: RKHD did not run");
}

void log_scale(QCPAxis* axis) {
  axis->setScaleType(QCPAxis::stLogarithmic);
  axis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
  axis->setNumberFormat(QStringLiteral("eb"));
  axis->setNumberPrecision(0);
}

QString rkhd_title(const Analysis& a, const QString& what) {
  const bool smoothed = a.robust_options.smoother;
  return QStringLiteral("RKHD filter: ") + what + (smoothed ? QStringLiteral(" (smoothed)") : QStringLiteral(" (real time)"));
}

}  // namespace

// One graph per coefficient over the Kalman updates; `value(row, j)` picks what is drawn.
// Fills the update → step map of the shared cursor.
template <class Value>
void KalmanPlot::add_kalman_graphs(const HeadingMethodsResult& r, const Value& value, const QString& name_pattern) {
  const auto& tr = r.kf_trace;
  step_axis_ = true;
  for (const KalmanTraceRow& row : tr) x_to_step_.push_back(static_cast<int>(row.step));
  for (int j = 0; j < 5; ++j) {
    QVector<double> x, y;
    for (std::size_t k = 0; k < tr.size(); ++k) {
      x.push_back(static_cast<double>(k + 1));
      y.push_back(value(tr[k], j));
    }
    QCPGraph* g = addGraph();
    g->setData(x, y, true);
    g->setPen(line_pen(kCoefficientColors[j], 1.5, tr.size() > kMaxMarkedUpdates ? 100000 : 0));
    if (tr.size() <= kMaxMarkedUpdates) g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 4));
    g->setName(name_pattern.arg(QString::fromLatin1(kCoefficientNames[j])));
  }
  mark_segments(this, r);
  rescaleAxes();
  xAxis->setRange(0.5, static_cast<double>(tr.size()) + 0.5);
}

template <class Value>
void KalmanPlot::add_rkhd_graphs(std::size_t steps, const Value& value, int first, const QString& name_pattern) {
  step_axis_ = true;
  const QVector<double> x = step_axis(steps);
  for (int j = first; j < 6; ++j) {
    QVector<double> y(x.size());
    for (qsizetype i = 0; i < y.size(); ++i) y[i] = value(static_cast<std::size_t>(i), j);
    QCPGraph* g = addGraph();
    g->setData(x, y, true);
    if (j == 0) {
      g->setPen(QPen(QColor(90, 90, 90), 1.0, Qt::DashLine));
      g->setName(name_pattern.arg(QStringLiteral("h")));
    } else {
      g->setPen(line_pen(kCoefficientColors[j - 1], 1.5, y.size()));
      g->setName(name_pattern.arg(QString::fromLatin1(kCoefficientNames[j - 1])));
    }
  }
  rescaleAxes();
  if (yAxis->scaleType() == QCPAxis::stLinear) {  // a margin, so that no line runs along the frame
    const double pad = std::max(0.5, 0.06 * yAxis->range().size());
    yAxis->setRange(yAxis->range().lower - pad, yAxis->range().upper + pad);
  }
  xAxis->setRange(-0.5, static_cast<double>(steps) - 0.5);
}

void KalmanPlot::note_empty(const QString& why) {
  auto* text = new QCPItemText(this);
  text->position->setType(QCPItemPosition::ptAxisRectRatio);
  text->position->setCoords(0.5, 0.5);
  text->setText(why);
  text->setColor(QColor(110, 110, 110));
}

void CovariancePlot::show_analysis(const Analysis& a, const PlotContext& ctx) {
  if (source_ == KalmanFilterSource::rkhd) {
    reset(ctx.title + QStringLiteral(": ") + rkhd_title(a, QStringLiteral("covariance")));
    set_axis_titles(QStringLiteral("step"), QStringLiteral("diagonal of P (deg²), log scale"));
    log_scale(yAxis);
    if (!has_rkhd_trace(a)) {
      note_empty(why_no_rkhd_trace(a));
      return;
    }
    const auto& var = a.robust->variance_deg2;
    add_rkhd_graphs(var.size(), [&](std::size_t i, int j) { return std::max(1e-12, var[i][static_cast<std::size_t>(j)]); }, 0,
                    QStringLiteral("P[%1,%1]"));
    yAxis->setRange(yAxis->range().lower / 2.0, yAxis->range().upper * 2.0);
    axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
    return;
  }
  reset(ctx.title + QStringLiteral(": Kalman covariance (paper Fig. 6)"));
  set_axis_titles(QStringLiteral("Kalman update (training steps of the fitted segments in order)"),
                  QStringLiteral("diagonal of P (deg²), log scale"));
  log_scale(yAxis);
  if (!a.methods || a.methods->kf_trace.empty()) return;
  add_kalman_graphs(*a.methods, [](const KalmanTraceRow& row, int j) { return std::max(1e-12, row.p_diagonal(j)); },
                    QStringLiteral("P[%1,%1]"));
  yAxis->setRange(yAxis->range().lower / 2.0, yAxis->range().upper * 2.0);  // a margin in log scale
  axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignLeft);
}

void CoefficientPlot::show_analysis(const Analysis& a, const PlotContext& ctx) {
  if (source_ == KalmanFilterSource::rkhd) {
    reset(ctx.title + QStringLiteral(": ") + rkhd_title(a, QStringLiteral("compass model A…E")));
    set_axis_titles(QStringLiteral("step"), QStringLiteral("coefficient (°)"));
    if (!has_rkhd_trace(a)) {
      note_empty(why_no_rkhd_trace(a));
      return;
    }
    const auto& x = a.robust->state_deg;
    add_rkhd_graphs(x.size(), [&](std::size_t i, int j) { return x[i][static_cast<std::size_t>(j)]; }, 1, QStringLiteral("%1"));
    return;
  }
  reset(ctx.title + QStringLiteral(": Kalman state A…E (paper Fig. 7)"));
  set_axis_titles(QStringLiteral("Kalman update (training steps of the fitted segments in order)"),
                  QStringLiteral("coefficient (°)"));
  if (!a.methods || a.methods->kf_trace.empty()) return;
  add_kalman_graphs(*a.methods, [](const KalmanTraceRow& row, int j) { return row.x.x(j); }, QStringLiteral("%1"));
}

}  // namespace headway::widgets
