// SPDX-License-Identifier: GPL-3.0-or-later
// The signals plot: acceleration with the detected steps, the yaw rate and the heading, on one time axis.
#include "headway/widgets/signals_plot.hpp"

#include <algorithm>
#include <cmath>

#include "plot_drawing.hpp"

namespace headway::widgets {

namespace {

// The detected steps' marks on the filtered acceleration: valleys, the peaks of strides, and the
// peaks of steps that walk no distance.
struct StepMarks {
  QVector<double> valley_t_s, valley_mps2, stride_t_s, stride_mps2, none_t_s, none_mps2;
  qsizetype no_strides = 0;  // counted apart: the marks are dropped on long walks, the count is not
};

StepMarks step_marks(const Analysis& a, double t0) {
  const PdrSignals& s = a.pdr().series;
  StepMarks m;
  auto value_at = [&](double time) {
    const auto i = static_cast<qsizetype>(std::llround((time - t0) * s.rate_hz));
    return s.acc_filtered_mps2[static_cast<std::size_t>(std::clamp<qsizetype>(i, 0, static_cast<qsizetype>(s.acc_filtered_mps2.size()) - 1))];
  };
  for (const Step& st : a.pdr().steps) {
    m.no_strides += st.stride() ? 0 : 1;
    m.valley_t_s.push_back(st.t_start_s - t0);
    m.valley_mps2.push_back(value_at(st.t_start_s));
    (st.stride() ? m.stride_t_s : m.none_t_s).push_back(st.t_peak_s - t0);
    (st.stride() ? m.stride_mps2 : m.none_mps2).push_back(value_at(st.t_peak_s));
  }
  if (!a.pdr().steps.empty()) {
    m.valley_t_s.push_back(a.pdr().steps.back().t_s - t0);
    m.valley_mps2.push_back(value_at(a.pdr().steps.back().t_s));
  }
  if (a.pdr().steps.size() > 2000) {  // marks of thousands of steps are a smear: the count stays in the legend
    for (QVector<double>* v : {&m.valley_t_s, &m.valley_mps2, &m.stride_t_s, &m.stride_mps2, &m.none_t_s, &m.none_mps2}) {
      v->clear();
    }
  }
  return m;
}

}  // namespace

void SignalsPlot::show_analysis(const Analysis& a, const PlotContext& ctx) {
  if (!gyro_rect_) add_axis_rects();
  const QString title = ctx.title + QStringLiteral(": signals and detected steps");
  if (a.pdr_data && shown_pdr_.lock() == a.pdr_data && title == shown_title_) return;  // the same PDR: nothing to redraw
  shown_pdr_ = a.pdr_data;
  shown_title_ = title;
  reset(title);
  const PdrSignals& s = a.pdr().series;
  const double t0 = s.t_s.empty() ? 0.0 : s.t_s.front();
  step_times_.reserve(a.pdr().steps.size());
  for (const Step& st : a.pdr().steps) step_times_.push_back(st.t_s - t0);
  // Every series is reduced straight from the analysis (no copy of millions of samples on the GUI
  // thread: a ten-hour log's four copies and their page faults were most of its first drawing).
  draw_acceleration(a, t0);
  rescaleAxes();
  draw_yaw_rate(s, t0);
  draw_heading(a, t0);
}

// The yaw rate's and the heading's axis rects below the acceleration's, on one time axis.
void SignalsPlot::add_axis_rects() {
  gyro_rect_ = new QCPAxisRect(this);
  heading_rect_ = new QCPAxisRect(this);
  plotLayout()->addElement(2, 0, gyro_rect_);
  plotLayout()->addElement(3, 0, heading_rect_);
  auto* group = new QCPMarginGroup(this);
  for (QCPAxisRect* r : {axisRect(), gyro_rect_, heading_rect_}) {
    r->setMarginGroup(QCP::msLeft | QCP::msRight, group);
    style_axis_rect(r);
  }
  // One time axis: zooming or panning the acceleration moves the other two.
  for (QCPAxisRect* r : {gyro_rect_, heading_rect_}) {
    connect(xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), r->axis(QCPAxis::atBottom),
            qOverload<const QCPRange&>(&QCPAxis::setRange));
  }
}

// |a| − g raw and low-passed, with the detected steps' valleys and peaks.
void SignalsPlot::draw_acceleration(const Analysis& a, double t0) {
  const PdrSignals& s = a.pdr().series;
  xAxis->setLabel(QString());
  yAxis->setLabel(QStringLiteral("|a| − g (m/s²)"));
  QVector<double> dx, dy;
  decimate_series(s.t_s, t0, s.acc_dynamic_mps2, false, dx, dy);
  QCPGraph* raw = addGraph();
  raw->setData(dx, dy, true);
  raw->setPen(QPen(QColor(190, 190, 190), 0.8));
  raw->setName(QStringLiteral("|a| − g"));
  decimate_series(s.t_s, t0, s.acc_filtered_mps2, false, dx, dy);
  QCPGraph* filt = addGraph();
  filt->setData(dx, dy, true);
  filt->setPen(line_pen(QColor(31, 119, 180), 1.3, dx.size()));
  filt->setName(QStringLiteral("FIR low-pass"));
  const StepMarks m = step_marks(a, t0);
  QCPGraph* valleys = addGraph();
  valleys->setData(m.valley_t_s, m.valley_mps2, true);
  valleys->setLineStyle(QCPGraph::lsNone);
  valleys->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssTriangleInverted, QColor(214, 39, 40), 6));
  valleys->setName(QStringLiteral("valleys"));
  QCPGraph* peaks = addGraph();
  peaks->setData(m.stride_t_s, m.stride_mps2, true);
  peaks->setLineStyle(QCPGraph::lsNone);
  peaks->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssTriangle, QColor(44, 160, 44), 6));
  peaks->setName(QStringLiteral("peaks (%1 steps)").arg(a.pdr().steps.size()));
  if (m.no_strides > 0) {  // too weak or too hurried for a stride (pdr.hpp): they walk no distance
    QCPGraph* none = addGraph();
    none->setData(m.none_t_s, m.none_mps2, true);
    none->setLineStyle(QCPGraph::lsNone);
    none->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssTriangle, QPen(QColor(120, 120, 120), 1.2), Qt::white, 7));
    none->setName(QStringLiteral("no stride (%1: weak or hurried)").arg(m.no_strides));
  }
}

void SignalsPlot::draw_yaw_rate(const PdrSignals& s, double t0) {
  QCPAxis* gx = gyro_rect_->axis(QCPAxis::atBottom);
  QCPAxis* gy = gyro_rect_->axis(QCPAxis::atLeft);
  gy->setLabel(QStringLiteral("yaw rate (°/s, clockwise)"));
  QVector<double> dx, dy;
  decimate_series(s.t_s, t0, s.yaw_rate_cw_dps, false, dx, dy);
  QCPGraph* gyro = addGraph(gx, gy);
  gyro->setData(dx, dy, true);
  gyro->setPen(QPen(QColor(255, 127, 14), 1.0));
  gyro->removeFromLegend();
  gyro->rescaleAxes();
}

// The heading source's azimuth, on the acceleration's time range, 0–360° in steps of 90°.
void SignalsPlot::draw_heading(const Analysis& a, double t0) {
  const PdrSignals& s = a.pdr().series;
  QCPAxis* hx = heading_rect_->axis(QCPAxis::atBottom);
  QCPAxis* hy = heading_rect_->axis(QCPAxis::atLeft);
  hx->setLabel(QStringLiteral("time since the log's first sample (s)"));
  hy->setLabel(QStringLiteral("heading (°) [%1]").arg(QString::fromLatin1(to_string(a.pdr().heading_source))));
  QVector<double> dx, dy;
  decimate_series(s.t_s, t0, s.heading_deg, true, dx, dy);  // azimuths in [0, 360), cut where they wrap
  QCPGraph* heading = addGraph(hx, hy);
  heading->setData(dx, dy, true);
  heading->setPen(QPen(QColor(148, 103, 189), 1.0));
  heading->removeFromLegend();
  hx->setRange(xAxis->range());
  gyro_rect_->axis(QCPAxis::atBottom)->setRange(xAxis->range());
  hy->setRange(0.0, 360.0);
  QSharedPointer<QCPAxisTickerFixed> ticker(new QCPAxisTickerFixed);
  ticker->setTickStep(90.0);
  hy->setTicker(ticker);
}
}  // namespace headway::widgets
