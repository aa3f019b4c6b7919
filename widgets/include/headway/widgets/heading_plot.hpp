// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The headings over the steps.
#include "headway/widgets/analysis_plot.hpp"

namespace headway::widgets {

/// Headings over step: raw, the four methods, the corridor directions, turning steps, training windows.
class HeadingPlot : public AnalysisPlot {
 public:
  using AnalysisPlot::AnalysisPlot;
  void show_analysis(const Analysis& a, const PlotContext& ctx) override;
  QString figure_name() const override { return QStringLiteral("headings"); }
};

}  // namespace headway::widgets
