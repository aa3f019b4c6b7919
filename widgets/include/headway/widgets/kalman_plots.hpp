#pragma once
// The Kalman filter's covariance and state over its updates (the paper's Figures 6 and 7).
#include "headway/widgets/analysis_plot.hpp"

namespace headway::widgets {

/// What the two Kalman plots share: one graph per coefficient over the filter's updates.
class KalmanPlot : public AnalysisPlot {
 public:
  using AnalysisPlot::AnalysisPlot;

 protected:
  /// One graph per coefficient over the Kalman updates; `value(row, j)` picks what is drawn.
  /// Fills the update → step map of the shared cursor.
  template <class Value>
  void add_kalman_graphs(const HeadingMethodsResult& r, const Value& value, const QString& name_pattern);
};

/// The Kalman covariance convergence: the five diagonal entries of P over the updates, log scale (Figure 6).
class CovariancePlot : public KalmanPlot {
 public:
  using KalmanPlot::KalmanPlot;
  void show_analysis(const Analysis& a, const PlotContext& ctx) override;
  QString figure_name() const override { return QStringLiteral("kalman_covariance"); }
};

/// The coefficients A…E over the updates (Figure 7).
class CoefficientPlot : public KalmanPlot {
 public:
  using KalmanPlot::KalmanPlot;
  void show_analysis(const Analysis& a, const PlotContext& ctx) override;
  QString figure_name() const override { return QStringLiteral("kalman_coefficients"); }
};

}  // namespace headway::widgets
