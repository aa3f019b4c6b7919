#pragma once
// The raw signals and the detected steps.
#include "headway/widgets/analysis_plot.hpp"

namespace headway::widgets {

/// The raw signals: acceleration with the detected peaks and valleys, the yaw rate, the heading.
class SignalsPlot : public AnalysisPlot {
 public:
  using AnalysisPlot::AnalysisPlot;
  void show_analysis(const Analysis& a, const PlotContext& ctx) override;
  QString figure_name() const override { return QStringLiteral("signals"); }

 private:
  QCPAxisRect* gyro_rect_ = nullptr;
  QCPAxisRect* heading_rect_ = nullptr;
};

}  // namespace headway::widgets
