// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The position error against the truth over time.
#include "headway/widgets/analysis_plot.hpp"

namespace headway::widgets {

/// The position error against the truth over time, per method.
class PositionErrorPlot : public AnalysisPlot {
 public:
  using AnalysisPlot::AnalysisPlot;
  void show_analysis(const Analysis& a, const PlotContext& ctx) override;
  QString figure_name() const override { return QStringLiteral("position_error"); }
};

}  // namespace headway::widgets
