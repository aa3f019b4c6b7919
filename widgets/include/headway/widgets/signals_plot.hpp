// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The raw signals and the detected steps.
#include <memory>

#include "headway/widgets/analysis_plot.hpp"

namespace headway::widgets {

/// The raw signals: acceleration with the detected peaks and valleys, the yaw rate, the heading.
/// It shows the PDR's signals only: an analysis that reuses the PDR shown (a corridor or method
/// edit) leaves it as it is, which on a ten-hour log saves rebuilding millions of samples.
class SignalsPlot : public AnalysisPlot {
 public:
  using AnalysisPlot::AnalysisPlot;
  void show_analysis(const Analysis& a, const PlotContext& ctx) override;
  QString figure_name() const override { return QStringLiteral("signals"); }

 private:
  void add_axis_rects();
  void draw_acceleration(const Analysis& a, double t0);
  void draw_yaw_rate(const PdrSignals& s, double t0);
  void draw_heading(const Analysis& a, double t0);

  QCPAxisRect* gyro_rect_ = nullptr;
  QCPAxisRect* heading_rect_ = nullptr;
  std::weak_ptr<const PdrResult> shown_pdr_;  // what is drawn (not kept alive by the plot)
  QString shown_title_;
};

}  // namespace headway::widgets
