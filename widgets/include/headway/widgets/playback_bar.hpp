// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Playback of a walk for teaching: a time slider with play/pause, step back and forward, back to
// the start, and a speed of ×0.5 … ×8. It keeps the playback time (seconds on the recording's
// clock) and reports the step being walked at that time; the owner moves every view to it.
#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>
#include <vector>

#include "headway/pdr/pdr.hpp"

class QAction;
class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace headway::widgets {

class PlaybackBar : public QWidget {
  Q_OBJECT
 public:
  explicit PlaybackBar(QWidget* parent = nullptr);

  /// The walk to play. The time is kept (clamped into the new walk) so that a recomputation
  /// during playback (a what-if change) continues where it was.
  void set_walk(const PdrResult& pdr);
  double time_s() const { return time_s_; }
  double start_s() const { return start_s_; }
  double end_s() const { return end_s_; }
  int step() const { return step_; }  ///< −1 when there is no walk
  bool playing() const { return timer_.isActive(); }
  double speed() const { return speed_; }
  static const std::vector<double>& speeds();  ///< ×0.5 … ×8

  void play();
  void pause();
  void toggle_play();
  void step_forward();  ///< to the end of the next step
  void step_back();     ///< to the end of the previous step
  void rewind();        ///< to the walk's start
  void seek(double t_s);
  void set_speed(double factor);  ///< one of speeds()
  /// Moves the time on as `wall_s` seconds of playing would (what the timer does; tests call it).
  void advance(double wall_s);

  // The actions, for menus and keyboard shortcuts (Space, period, comma, Ctrl+Home).
  QAction* play_action() const { return play_; }
  QAction* step_forward_action() const { return forward_; }
  QAction* step_back_action() const { return back_; }
  QAction* rewind_action() const { return rewind_; }

 Q_SIGNALS:
  void stepChanged(int step);
  /// Every change of the time; `fraction` is how far through its step the walker is (0…1).
  void timeChanged(double t_s, int step, double fraction);
  void playingChanged(bool playing);

 private:
  void set_time(double t_s);
  void update_controls();
  void tick();

  std::vector<double> step_end_s_, step_start_s_;
  double start_s_ = 0.0, end_s_ = 0.0, time_s_ = 0.0, speed_ = 1.0;
  int step_ = -1;
  QTimer timer_;
  QElapsedTimer wall_;
  QAction *play_ = nullptr, *forward_ = nullptr, *back_ = nullptr, *rewind_ = nullptr;
  QToolButton* play_button_ = nullptr;
  QSlider* slider_ = nullptr;
  QComboBox* speed_box_ = nullptr;
  QLabel* label_ = nullptr;
  bool updating_ = false;
};

}  // namespace headway::widgets
