// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The longest gap between the ticks of a 10 ms timer on the GUI thread while the meter lives: how
// long the window was unable to repaint or take a click. A call made outside the event loop after
// the meter started (an open, say) counts in the gap it makes. The GUI benchmarks and the GUI tests
// measure with it.
#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace headway::bench {

class EventLoopStallMeter {
 public:
  EventLoopStallMeter() {
    timer_.setInterval(10);
    timer_.setTimerType(Qt::PreciseTimer);
    QObject::connect(&timer_, &QTimer::timeout, [this] {
      const qint64 now_ms = clock_.elapsed();
      if (now_ms - last_tick_ms_ > longest_ms_) {
        longest_ms_ = now_ms - last_tick_ms_;
        longest_at_ms_ = last_tick_ms_;
      }
      last_tick_ms_ = now_ms;
    });
    clock_.start();
    timer_.start();
  }
  /// The longest gap between two ticks (or between the start and the first tick), in ms.
  qint64 longest_ms() const { return longest_ms_; }
  /// When the longest stall began, in ms from the meter's start.
  qint64 longest_at_ms() const { return longest_at_ms_; }

 private:
  QTimer timer_;
  QElapsedTimer clock_;
  qint64 last_tick_ms_ = 0, longest_ms_ = 0, longest_at_ms_ = 0;
};

}  // namespace headway::bench
