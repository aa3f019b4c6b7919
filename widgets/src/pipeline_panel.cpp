// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/pipeline_panel.hpp"

#include <QScrollBar>
#include <QTextBrowser>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include "headway/teaching/step_explanation.hpp"
#include "headway/widgets/step_explanation_html.hpp"

namespace headway::widgets {
namespace {

void mark_time(QCustomPlot* plot, double t_s, const QColor& color, const QString& label) {
  auto* line = new QCPItemStraightLine(plot);
  line->point1->setCoords(t_s, 0.0);
  line->point2->setCoords(t_s, 1.0);
  line->setPen(QPen(color, 1.0, Qt::DashLine));
  auto* text = new QCPItemText(plot);
  text->position->setType(QCPItemPosition::ptPlotCoords);
  text->position->setCoords(t_s, plot->yAxis->range().upper);
  text->setPositionAlignment(Qt::AlignTop | Qt::AlignHCenter);
  text->setText(label);
  text->setColor(color);
}

void level(QCustomPlot* plot, double a_mps2, const QColor& color) {
  auto* line = new QCPItemStraightLine(plot);
  line->point1->setCoords(0.0, a_mps2);
  line->point2->setCoords(1.0, a_mps2);
  line->setPen(QPen(color, 1.0, Qt::DotLine));
}

}  // namespace

PipelinePanel::PipelinePanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  setMinimumWidth(380);
  plot_ = new QCustomPlot;
  plot_->setMinimumHeight(150);
  plot_->setMaximumHeight(190);
  plot_->xAxis->setLabel(tr("t from the recording's start (s)"));
  plot_->yAxis->setLabel(tr("|a| − |g| (m/s²)"));
  layout->addWidget(plot_);
  text_ = new QTextBrowser;
  text_->setOpenLinks(false);
  layout->addWidget(text_, 1);
  connect(text_, &QTextBrowser::anchorClicked, this, [this](const QUrl& url) { follow_section(url.fragment()); });
  connect(text_->verticalScrollBar(), &QScrollBar::valueChanged, this, [this] {
    if (!scrolling_) section_.clear();
  });
  clear();
}

void PipelinePanel::clear() {
  step_ = -1;
  plot_->clearGraphs();
  plot_->clearItems();
  plot_->replot(QCustomPlot::rpQueuedReplot);
  text_->setHtml(tr("<p>Play the walk (Space), or step through it (period and comma), and each step is explained "
                    "here: how it was detected, its length, whether it turned (eq. 7), the corridor it was matched "
                    "to, the Kalman update it made and the correction applied.</p>"));
}

void PipelinePanel::show_step(const Analysis& a, int step) {
  if (step < 0 || step >= static_cast<int>(a.pdr().steps.size())) {
    clear();
    return;
  }
  step_ = step;
  const StepExplanation e = explain_step(a, static_cast<std::size_t>(step));
  const PdrSignals& s = a.pdr().series;
  plot_->clearGraphs();
  plot_->clearItems();
  if (!s.t_s.empty() && s.acc_filtered_mps2.size() == s.t_s.size()) {
    // Seconds since the recording's first sample, as the Signals plot: an MS ILC trace's clock is
    // epoch seconds, which an axis cannot show step by step (1.57457·10⁹ at every tick).
    const double t0 = s.t_s.front();
    QVector<double> t, acc, raw;
    for (std::size_t i = e.detection.window_first; i <= e.detection.window_last; ++i) {
      t.push_back(s.t_s[i] - t0);
      acc.push_back(s.acc_filtered_mps2[i]);
      if (s.acc_dynamic_mps2.size() == s.t_s.size()) raw.push_back(s.acc_dynamic_mps2[i]);
    }
    if (raw.size() == t.size()) {
      QCPGraph* g = plot_->addGraph();
      g->setData(t, raw, true);
      g->setPen(QPen(QColor(190, 190, 190), 1.0));
      g->setName(tr("|a| − |g|"));
    }
    QCPGraph* f = plot_->addGraph();
    f->setData(t, acc, true);
    f->setPen(QPen(QColor(30, 60, 160), 2.0));
    f->setName(tr("low-passed"));
    plot_->rescaleAxes();
    plot_->yAxis->scaleRange(1.25);
    level(plot_, e.detection.a_max_mps2, QColor(200, 40, 40));
    level(plot_, e.detection.a_min_mps2, QColor(40, 140, 40));
    mark_time(plot_, e.detection.t_start_s - t0, QColor(40, 140, 40), tr("valley"));
    mark_time(plot_, e.detection.t_peak_s - t0, QColor(200, 40, 40), tr("peak"));
    mark_time(plot_, e.detection.t_end_s - t0, QColor(40, 140, 40), tr("valley"));
  }
  plot_->replot(QCustomPlot::rpQueuedReplot);
  scrolling_ = true;
  const int kept = text_->verticalScrollBar()->value();
  text_->setHtml(step_explanation_html(e, &a.mpf_options));
  if (section_.isEmpty()) text_->verticalScrollBar()->setValue(kept);
  else text_->scrollToAnchor(section_);
  scrolling_ = false;
}

void PipelinePanel::follow_section(const QString& anchor) {
  section_ = anchor;
  scrolling_ = true;
  if (!anchor.isEmpty()) text_->scrollToAnchor(anchor);
  scrolling_ = false;
}

QString PipelinePanel::text() const { return text_->toPlainText(); }

}  // namespace headway::widgets
