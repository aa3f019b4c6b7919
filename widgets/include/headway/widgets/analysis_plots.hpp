// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Every analysis plot, each its own class over AnalysisPlot (analysis_plot.hpp), and one of each
// in the order they are exported.
#include <memory>
#include <vector>

#include "headway/widgets/analysis_plot.hpp"
#include "headway/widgets/correction_plot.hpp"
#include "headway/widgets/heading_plot.hpp"
#include "headway/widgets/kalman_plots.hpp"
#include "headway/widgets/position_error_plot.hpp"
#include "headway/widgets/signals_plot.hpp"
#include "headway/widgets/trajectory_plot.hpp"

namespace headway::widgets {

/// One of each plot, in the window's order (the Kalman plots show KHD's filter).
std::vector<std::unique_ptr<AnalysisPlot>> make_all_plots();

/// Every exported figure, in order: the window's plots, then RKHD's Kalman covariance and coefficients.
std::vector<std::unique_ptr<AnalysisPlot>> make_figure_plots();

}  // namespace headway::widgets
