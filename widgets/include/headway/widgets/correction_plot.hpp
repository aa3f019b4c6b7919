// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The corrections δ over the steps.
#include "headway/widgets/analysis_plot.hpp"

namespace headway::widgets {

/// The correction δ per step of LHD and KHD.
class CorrectionPlot : public AnalysisPlot {
 public:
  using AnalysisPlot::AnalysisPlot;
  void show_analysis(const Analysis& a, const PlotContext& ctx) override;
  QString figure_name() const override { return QStringLiteral("corrections"); }
};

}  // namespace headway::widgets
