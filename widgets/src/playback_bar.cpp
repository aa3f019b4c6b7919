// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/playback_bar.hpp"

#include <QAction>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QStyle>
#include <QToolButton>
#include <algorithm>
#include <cmath>

namespace headway::widgets {
namespace {
constexpr int kSliderUnitsPerSecond = 10;  // the slider moves in tenths of a second
constexpr int kTickMs = 40;                // 25 frames a second
}  // namespace

const std::vector<double>& PlaybackBar::speeds() {
  static const std::vector<double> s{0.5, 1.0, 2.0, 4.0, 8.0};
  return s;
}

PlaybackBar::PlaybackBar(QWidget* parent) : QWidget(parent) {
  auto make = [this](const QString& text, QStyle::StandardPixmap icon, const QKeySequence& key) {
    auto* a = new QAction(style()->standardIcon(icon), text, this);
    a->setShortcut(key);
    a->setToolTip(QStringLiteral("%1 (%2)").arg(text, key.toString(QKeySequence::NativeText)));
    return a;
  };
  rewind_ = make(tr("Back to the start"), QStyle::SP_MediaSkipBackward, QKeySequence(Qt::CTRL | Qt::Key_Home));
  back_ = make(tr("Previous step"), QStyle::SP_MediaSeekBackward, QKeySequence(Qt::Key_Comma));
  play_ = make(tr("Play / pause"), QStyle::SP_MediaPlay, QKeySequence(Qt::Key_Space));
  forward_ = make(tr("Next step"), QStyle::SP_MediaSeekForward, QKeySequence(Qt::Key_Period));
  connect(rewind_, &QAction::triggered, this, &PlaybackBar::rewind);
  connect(back_, &QAction::triggered, this, &PlaybackBar::step_back);
  connect(play_, &QAction::triggered, this, &PlaybackBar::toggle_play);
  connect(forward_, &QAction::triggered, this, &PlaybackBar::step_forward);

  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  for (QAction* a : {rewind_, back_, play_, forward_}) {
    auto* b = new QToolButton;
    b->setDefaultAction(a);
    b->setAutoRaise(true);
    layout->addWidget(b);
    if (a == play_) play_button_ = b;
  }
  slider_ = new QSlider(Qt::Horizontal);
  slider_->setToolTip(tr("Playback time: drag to seek"));
  layout->addWidget(slider_, 1);
  speed_box_ = new QComboBox;
  for (double s : speeds()) speed_box_->addItem(QStringLiteral("×%1").arg(s), s);
  speed_box_->setCurrentIndex(1);
  speed_box_->setToolTip(tr("Playback speed"));
  layout->addWidget(speed_box_);
  label_ = new QLabel;
  label_->setMinimumWidth(210);
  layout->addWidget(label_);

  connect(slider_, &QSlider::valueChanged, this, [this](int v) {
    if (!updating_) seek(start_s_ + static_cast<double>(v) / kSliderUnitsPerSecond);
  });
  connect(speed_box_, &QComboBox::currentIndexChanged, this, [this](int i) { speed_ = speeds()[static_cast<std::size_t>(i)]; });
  timer_.setInterval(kTickMs);
  connect(&timer_, &QTimer::timeout, this, &PlaybackBar::tick);
  update_controls();
}

void PlaybackBar::set_walk(const PdrResult& pdr) {
  step_end_s_.clear();
  step_start_s_.clear();
  for (const Step& s : pdr.steps) {
    step_end_s_.push_back(s.t_s);
    step_start_s_.push_back(s.t_start_s);
  }
  const bool first = end_s_ <= start_s_;
  if (pdr.steps.empty()) {
    start_s_ = end_s_ = 0.0;
  } else {
    start_s_ = pdr.steps.front().t_start_s;
    end_s_ = pdr.steps.back().t_s;
  }
  updating_ = true;
  slider_->setRange(0, static_cast<int>(std::ceil((end_s_ - start_s_) * kSliderUnitsPerSecond)));
  updating_ = false;
  step_ = -2;  // the walk changed: report the step again even if its index is the same
  set_time(first ? start_s_ : time_s_);
}

void PlaybackBar::play() {
  if (step_end_s_.empty() || playing()) return;
  if (time_s_ >= end_s_) set_time(start_s_);
  wall_.start();
  timer_.start();
  update_controls();
  Q_EMIT playingChanged(true);
}

void PlaybackBar::pause() {
  if (!playing()) return;
  timer_.stop();
  update_controls();
  Q_EMIT playingChanged(false);
}

void PlaybackBar::toggle_play() { playing() ? pause() : play(); }

void PlaybackBar::step_forward() {
  if (step_end_s_.empty()) return;
  const auto next = static_cast<std::size_t>(std::max(step_, 0) + 1);
  set_time(next < step_end_s_.size() ? step_end_s_[next] : end_s_);
}

void PlaybackBar::step_back() {
  if (step_end_s_.empty()) return;
  set_time(step_ <= 0 ? start_s_ : step_end_s_[static_cast<std::size_t>(step_ - 1)]);
}

void PlaybackBar::rewind() { set_time(start_s_); }

void PlaybackBar::seek(double t_s) { set_time(t_s); }

void PlaybackBar::set_speed(double factor) {
  const auto& s = speeds();
  const auto it = std::find(s.begin(), s.end(), factor);
  if (it != s.end()) speed_box_->setCurrentIndex(static_cast<int>(it - s.begin()));
}

void PlaybackBar::advance(double wall_s) {
  set_time(time_s_ + wall_s * speed_);
  if (time_s_ >= end_s_) pause();
}

void PlaybackBar::tick() {
  const double wall_s = static_cast<double>(wall_.restart()) / 1000.0;
  advance(wall_s);
}

void PlaybackBar::set_time(double t_s) {
  time_s_ = std::clamp(std::isfinite(t_s) ? t_s : start_s_, start_s_, end_s_);
  int step = -1;
  if (!step_end_s_.empty()) {
    const auto it = std::lower_bound(step_end_s_.begin(), step_end_s_.end(), time_s_ - 1e-9);
    step = it == step_end_s_.end() ? static_cast<int>(step_end_s_.size()) - 1 : static_cast<int>(it - step_end_s_.begin());
  }
  const bool changed = step != step_;
  step_ = step;
  update_controls();
  if (changed) Q_EMIT stepChanged(step_);
  if (step_ >= 0) {
    const auto k = static_cast<std::size_t>(step_);
    const double span = step_end_s_[k] - step_start_s_[k];
    const double fraction = span > 0.0 ? std::clamp((time_s_ - step_start_s_[k]) / span, 0.0, 1.0) : 1.0;
    Q_EMIT timeChanged(time_s_, step_, fraction);
  }
}

void PlaybackBar::update_controls() {
  updating_ = true;
  slider_->setValue(static_cast<int>(std::lround((time_s_ - start_s_) * kSliderUnitsPerSecond)));
  updating_ = false;
  const bool has_walk = !step_end_s_.empty();
  for (QAction* a : {play_, forward_, back_, rewind_}) a->setEnabled(has_walk);
  slider_->setEnabled(has_walk);
  play_->setIcon(style()->standardIcon(playing() ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  const int step = has_walk ? std::max(step_, 0) : -1;
  label_->setText(has_walk ? tr("t = %1 s   step %2 of %3")
                                 .arg(time_s_ - start_s_, 0, 'f', 1)
                                 .arg(step + 1)
                                 .arg(step_end_s_.size())
                           : tr("no walk loaded"));
}

}  // namespace headway::widgets
