// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The trajectories over the floor plan (the map is one, with editing on top: map_view.hpp).
#include "headway/widgets/analysis_plot.hpp"

namespace headway::widgets {

/// Trajectories over the floor plan: the floor image, corridors, truth and its reference points,
/// each method, the start point. Metres, x right, y up, equal scale.
class TrajectoryPlot : public AnalysisPlot {
 public:
  using AnalysisPlot::AnalysisPlot;
  void show_analysis(const Analysis& a, const PlotContext& ctx) override;
  QString figure_name() const override { return QStringLiteral("trajectories"); }
  void prepare_for_size(int width, int height) override;

 protected:
  /// The curve a trajectory or the truth is drawn with (the map's are decimated to the screen).
  virtual QCPCurve* new_path_curve() { return new QCPCurve(xAxis, yAxis); }
};

}  // namespace headway::widgets
