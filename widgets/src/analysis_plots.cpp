// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/analysis_plots.hpp"


namespace headway::widgets {

std::vector<std::unique_ptr<AnalysisPlot>> make_all_plots() {
  std::vector<std::unique_ptr<AnalysisPlot>> plots;
  plots.push_back(std::make_unique<TrajectoryPlot>());
  plots.push_back(std::make_unique<HeadingPlot>());
  plots.push_back(std::make_unique<CovariancePlot>());
  plots.push_back(std::make_unique<CoefficientPlot>());
  plots.push_back(std::make_unique<CorrectionPlot>());
  plots.push_back(std::make_unique<PositionErrorPlot>());
  plots.push_back(std::make_unique<SignalsPlot>());
  return plots;
}

std::vector<std::unique_ptr<AnalysisPlot>> make_figure_plots() {
  auto plots = make_all_plots();
  plots.push_back(std::make_unique<CovariancePlot>(KalmanFilterSource::rkhd));
  plots.push_back(std::make_unique<CoefficientPlot>(KalmanFilterSource::rkhd));
  return plots;
}

}  // namespace headway::widgets
