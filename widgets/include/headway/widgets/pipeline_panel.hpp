// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The teaching panel: the pipeline explained at the cursor's step. A small plot of the step's
// acceleration window (valleys and peak marked, a_max and a_min drawn) above the step's story:
// detection, Weinberg length, eq. 7, the segment and its corridor, the Kalman update, the
// correction δ and the positions, with the paper's equations and the step's numbers.
#include <QWidget>

#include "headway/pipeline/analysis.hpp"

class QCustomPlot;
class QTextBrowser;

namespace headway::widgets {

class PipelinePanel : public QWidget {
  Q_OBJECT
 public:
  explicit PipelinePanel(QWidget* parent = nullptr);
  /// Explains `step` of `a` (−1 or out of range: an invitation to play the walk).
  void show_step(const Analysis& a, int step);
  void clear();
  int shown_step() const { return step_; }
  QString text() const;  ///< the explanation as plain text (tests read it)
  QCustomPlot* acceleration_plot() const { return plot_; }
  /// Keeps a section in view from step to step ("detection", "turn", "segment", "kalman",
  /// "correction", "position", "rkhd"; empty: the scroll position is kept instead). The links at
  /// the top of the explanation set it; scrolling by hand clears it.
  void follow_section(const QString& anchor);

 private:
  QCustomPlot* plot_ = nullptr;
  QTextBrowser* text_ = nullptr;
  int step_ = -1;
  QString section_;
  bool scrolling_ = false;  // the panel, not the user, moves the scroll bar
};

}  // namespace headway::widgets
