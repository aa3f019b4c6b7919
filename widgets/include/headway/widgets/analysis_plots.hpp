#pragma once
// The plots of an analysis, each a QCustomPlot: the GUI embeds them, `headway-cli export` renders
// the very same widgets offscreen. They draw what core computed; they compute nothing.
#include <QImage>
#include <array>
#include <memory>
#include <vector>

#include <qcustomplot.h>

#include "headway/pipeline/analysis.hpp"

namespace headway::widgets {

/// What a plot needs besides the analysis.
struct PlotContext {
  QString title;                 ///< names the recording
  std::optional<Plan> plan;      ///< corridors (and the floor image's placement)
  QImage floor_image;            ///< the plan's image, null when none
  std::array<bool, kMethodCount> visible{true, true, true, true, true};  ///< per method, in kMethods order
  bool visible_method(Method m) const { return visible[static_cast<std::size_t>(m)]; }
};

class AnalysisPlot : public QCustomPlot {
  Q_OBJECT
 public:
  explicit AnalysisPlot(QWidget* parent = nullptr);
  /// Clears and draws the analysis.
  virtual void show_analysis(const Analysis& a, const PlotContext& ctx) = 0;
  /// File name stem of the exported figure ("trajectories", "headings", ...).
  virtual QString figure_name() const = 0;
  /// Called before rendering at a given size (the map keeps metres square).
  virtual void prepare_for_size(int /*width*/, int /*height*/) {}
  /// The shared cursor: marks a step (−1: none). Plots over steps draw a vertical line.
  virtual void set_cursor_step(int step);
  int cursor_step() const { return cursor_step_; }

 Q_SIGNALS:
  /// The mouse is over a step (plots whose x axis is the step, or maps to one).
  void stepHovered(int step);

 protected:
  void reset(const QString& title);
  void set_axis_titles(const QString& x, const QString& y);
  void mouseMoveEvent(QMouseEvent* e) override;
  template <class Value>
  void add_kalman_graphs(const HeadingMethodsResult& r, const Value& value, const QString& name_pattern);
  /// The step under an x coordinate, for plots whose x is (or maps to) a step; −1 if none.
  std::vector<int> x_to_step_;  ///< empty: x is the step itself when step_axis_ is set
  bool step_axis_ = false;
  /// For plots over time: the end time of each step on the plot's x axis (seconds); the step
  /// under the mouse is the one being walked at that time.
  std::vector<double> step_times_;
  /// What the hover read-out shows for a point (axis units); the default: x and y.
  virtual QString readout(double x, double y) const;

 private:
  QCPTextElement* title_ = nullptr;
  QCPItemStraightLine* cursor_line_ = nullptr;
  int cursor_step_ = -1;
};

/// Trajectories over the floor plan: the floor image, corridors, truth and its reference points,
/// each method, the start point. Metres, x right, y up, equal scale.
class TrajectoryPlot : public AnalysisPlot {
 public:
  using AnalysisPlot::AnalysisPlot;
  void show_analysis(const Analysis& a, const PlotContext& ctx) override;
  QString figure_name() const override { return QStringLiteral("trajectories"); }
  void prepare_for_size(int width, int height) override;
};

/// Headings over step: raw, the four methods, the corridor directions, turning steps, training windows.
class HeadingPlot : public AnalysisPlot {
 public:
  using AnalysisPlot::AnalysisPlot;
  void show_analysis(const Analysis& a, const PlotContext& ctx) override;
  QString figure_name() const override { return QStringLiteral("headings"); }
};

/// The Kalman covariance convergence: the five diagonal entries of P over the updates, log scale (Figure 6).
class CovariancePlot : public AnalysisPlot {
 public:
  using AnalysisPlot::AnalysisPlot;
  void show_analysis(const Analysis& a, const PlotContext& ctx) override;
  QString figure_name() const override { return QStringLiteral("kalman_covariance"); }
};

/// The coefficients A…E over the updates (Figure 7).
class CoefficientPlot : public AnalysisPlot {
 public:
  using AnalysisPlot::AnalysisPlot;
  void show_analysis(const Analysis& a, const PlotContext& ctx) override;
  QString figure_name() const override { return QStringLiteral("kalman_coefficients"); }
};

/// The correction δ per step of LHD and KHD.
class CorrectionPlot : public AnalysisPlot {
 public:
  using AnalysisPlot::AnalysisPlot;
  void show_analysis(const Analysis& a, const PlotContext& ctx) override;
  QString figure_name() const override { return QStringLiteral("corrections"); }
};

/// The position error against the truth over time, per method.
class PositionErrorPlot : public AnalysisPlot {
 public:
  using AnalysisPlot::AnalysisPlot;
  void show_analysis(const Analysis& a, const PlotContext& ctx) override;
  QString figure_name() const override { return QStringLiteral("position_error"); }
};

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

/// One of each plot, in the order they are exported.
std::vector<std::unique_ptr<AnalysisPlot>> make_all_plots();

}  // namespace headway::widgets
