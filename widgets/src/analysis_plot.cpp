// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/analysis_plot.hpp"

#include <QMouseEvent>
#include <QToolTip>
#include <algorithm>
#include <cmath>

#include "axis_titles.hpp"
#include "plot_drawing.hpp"

namespace headway::widgets {

AnalysisPlot::AnalysisPlot(QWidget* parent) : QCustomPlot(parent) {
  plotLayout()->insertRow(0);
  QFont f = font();
  f.setPointSizeF(f.pointSizeF() + 1.5);
  f.setBold(true);
  title_ = new QCPTextElement(this, QString(), f);
  plotLayout()->addElement(0, 0, title_);
  QFont lf = font();
  lf.setPointSizeF(std::max(6.0, lf.pointSizeF() - 1.0));
  legend->setFont(lf);
  legend->setBrush(QColor(255, 255, 255, 220));
  legend->setVisible(true);
  setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  setNoAntialiasingOnDrag(true);
  // Spiky polylines of thousands of points (signals, filter traces) stroke slowly as one path.
  setPlottingHint(QCP::phFastPolylines, true);
  style_axis_rect(axisRect());
  // Before each redraw, long axis titles are shortened to what the plot's height leaves room for.
  connect(this, &QCustomPlot::beforeReplot, this, [this] { fit_axis_titles(*this, width(), height()); });
}

void AnalysisPlot::reset(const QString& title) {
  clearPlottables();
  clearItems();
  cursor_line_ = nullptr;
  x_to_step_.clear();
  step_times_.clear();
  step_axis_ = false;
  title_->setText(title);
  yAxis->setScaleType(QCPAxis::stLinear);
  yAxis->setTicker(QSharedPointer<QCPAxisTicker>(new QCPAxisTicker));
}

void AnalysisPlot::set_cursor_step(int step) {
  cursor_step_ = step;
  if (!step_axis_ && step_times_.empty()) return;
  double x = static_cast<double>(step);
  if (!step_times_.empty()) {
    x = step >= 0 && step < static_cast<int>(step_times_.size()) ? step_times_[static_cast<std::size_t>(step)] : std::nan("");
  } else if (!x_to_step_.empty()) {  // the first x (update) of that step
    const auto it = std::find(x_to_step_.begin(), x_to_step_.end(), step);
    x = it == x_to_step_.end() ? std::nan("") : static_cast<double>(it - x_to_step_.begin() + 1);
  }
  if (!cursor_line_) {
    cursor_line_ = new QCPItemStraightLine(this);
    cursor_line_->setPen(QPen(QColor(0, 0, 0, 140), 1.0));
  }
  cursor_line_->setVisible(step >= 0 && !std::isnan(x));
  cursor_line_->point1->setCoords(x, 0.0);
  cursor_line_->point2->setCoords(x, 1.0);
  replot(QCustomPlot::rpQueuedReplot);
}

QString AnalysisPlot::readout(double x, double y) const {
  return QStringLiteral("%1: %2\n%3: %4")
      .arg(xAxis->label().isEmpty() ? QStringLiteral("x") : xAxis->label())
      .arg(x, 0, 'f', 2)
      .arg(yAxis->label().isEmpty() ? QStringLiteral("y") : yAxis->label())
      .arg(y, 0, 'g', 5);
}

void AnalysisPlot::mouseMoveEvent(QMouseEvent* e) {
  QCustomPlot::mouseMoveEvent(e);
  if (e->buttons() != Qt::NoButton) return;
  const double x = xAxis->pixelToCoord(e->position().x());
  if (axisRect()->rect().contains(e->position().toPoint())) {  // the hover read-out
    QToolTip::showText(e->globalPosition().toPoint(), readout(x, yAxis->pixelToCoord(e->position().y())), this);
  }
  if (!step_times_.empty()) {
    const auto it = std::lower_bound(step_times_.begin(), step_times_.end(), x);
    const int step = it == step_times_.end() ? -1 : static_cast<int>(it - step_times_.begin());
    if (step != cursor_step_) Q_EMIT stepHovered(step);
    return;
  }
  if (!step_axis_) return;
  int step = static_cast<int>(std::lround(x));
  if (!x_to_step_.empty()) {
    const long k = std::lround(x) - 1;
    step = k >= 0 && k < static_cast<long>(x_to_step_.size()) ? x_to_step_[static_cast<std::size_t>(k)] : -1;
  }
  if (step != cursor_step_) Q_EMIT stepHovered(step);
}

void AnalysisPlot::set_axis_titles(const QString& x, const QString& y) {
  xAxis->setLabel(x);
  yAxis->setLabel(y);
}

}  // namespace headway::widgets
