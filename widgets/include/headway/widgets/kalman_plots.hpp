// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The Kalman filters' covariance and state: KHD's over its updates (the paper's Figures 6 and 7),
// or RKHD's single filter over every step of the walk (Headway's own method).
#include "headway/widgets/analysis_plot.hpp"

namespace headway::widgets {

/// Whose filter a Kalman plot draws.
enum class KalmanFilterSource { khd, rkhd };

/// What the two Kalman plots share: one graph per coefficient, over KHD's updates or RKHD's steps.
class KalmanPlot : public AnalysisPlot {
 public:
  explicit KalmanPlot(KalmanFilterSource source = KalmanFilterSource::khd, QWidget* parent = nullptr)
      : AnalysisPlot(parent), source_(source) {}
  KalmanFilterSource source() const { return source_; }
  /// Chooses the filter drawn; the caller shows the analysis again.
  void set_source(KalmanFilterSource s) { source_ = s; }

 protected:
  /// One graph per coefficient over the Kalman updates; `value(row, j)` picks what is drawn.
  /// Fills the update → step map of the shared cursor.
  template <class Value>
  void add_kalman_graphs(const HeadingMethodsResult& r, const Value& value, const QString& name_pattern);
  /// One graph per state entry over the steps; `value(step, j)` for j = 0 (the heading) … 5 (E),
  /// from `first` on (1: the coefficients alone). The x axis is the step.
  template <class Value>
  void add_rkhd_graphs(std::size_t steps, const Value& value, int first, const QString& name_pattern);
  /// Says on the plot why there is nothing to draw.
  void note_empty(const QString& why);
  KalmanFilterSource source_;
};

/// The Kalman covariance convergence: the five diagonal entries of P, log scale (Figure 6).
class CovariancePlot : public KalmanPlot {
 public:
  using KalmanPlot::KalmanPlot;
  void show_analysis(const Analysis& a, const PlotContext& ctx) override;
  QString figure_name() const override {
    return source_ == KalmanFilterSource::khd ? QStringLiteral("kalman_covariance") : QStringLiteral("rkhd_covariance");
  }
};

/// The coefficients A…E (Figure 7).
class CoefficientPlot : public KalmanPlot {
 public:
  using KalmanPlot::KalmanPlot;
  void show_analysis(const Analysis& a, const PlotContext& ctx) override;
  QString figure_name() const override {
    return source_ == KalmanFilterSource::khd ? QStringLiteral("kalman_coefficients") : QStringLiteral("rkhd_coefficients");
  }
};

}  // namespace headway::widgets
