// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The base of the analysis plots, each a QCustomPlot: the GUI embeds them, `headway-cli export`
// renders the very same widgets offscreen. They draw what core computed; they compute nothing.
// The base holds the title, the axis titles, the shared cursor and the hover read-out.
#include <QImage>
#include <array>
#include <optional>
#include <vector>

#include <qcustomplot.h>

#include "headway/metrics/metrics.hpp"
#include "headway/pipeline/analysis.hpp"

namespace headway::widgets {

/// What a plot needs besides the analysis.
struct PlotContext {
  QString title;                 ///< names the recording
  std::optional<Plan> plan;      ///< corridors (and the floor image's placement)
  QImage floor_image;            ///< the plan's image, null when none
  std::array<bool, kMethodCount> visible{true, true, true, true, true, true};  ///< per method, in kMethods order
  bool visible_method(Method m) const { return visible[static_cast<std::size_t>(m)]; }
  /// Trajectories brought from outside (a brought method's, on the recording's clock and frame),
  /// drawn beside Headway's methods in their colours and names.
  struct BroughtTrack {
    Method method = Method::ohd;
    TimedTrack track;
  };
  std::vector<BroughtTrack> brought;
  bool live = false;  ///< a live walk: its newest step at the right edge, which legends leave free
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

}  // namespace headway::widgets
