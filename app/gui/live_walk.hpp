// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A live walk from a phone: the CLI's link to phyphox (run_live_session) on a thread of its own,
// the stream written to a live recording as it comes and analysed step by step (LiveAnalysis);
// after every reply that brought steps, the walk so far as a frame for the window to draw.
#include <QObject>
#include <QString>
#include <QThread>
#include <array>
#include <atomic>
#include <memory>
#include <mutex>
#include <vector>

#include "headway/mapmatching/particle_filter.hpp"
#include "headway/pipeline/analysis.hpp"

namespace headway::gui {

/// What the window draws after a step: the walk so far and MPF's cloud now.
struct LiveFrame {
  std::shared_ptr<const Analysis> analysis;
  std::vector<Particle> cloud;
  std::vector<std::array<double, 4>> killed;
  MapMatchingStepInfo cloud_info;
  QString link;  ///< samples per second per sensor, delay, gaps
  double arrived_s = 0.0;  ///< when the reply that brought the frame's last step arrived (steady clock, s)
  double made_s = 0.0;     ///< when the frame was made, on the same clock
};

class LiveWalk : public QObject {
  Q_OBJECT
 public:
  /// Polls `address` every `poll_ms`; the recording goes to `folder`/recording.csv.
  LiveWalk(QString address, AnalysisOptions options, QString folder, int poll_ms = 100, QObject* parent = nullptr);
  ~LiveWalk() override;  ///< stops the walk and waits for the link's thread
  void start();
  /// Ends the walk: the link stops the phone's measurement, the last samples are analysed.
  void stop() { stop_ = true; }
  bool running() const { return thread_ && thread_->isRunning(); }
  const QString& address() const { return address_; }
  QString recording_path() const { return folder_ + QStringLiteral("/recording.csv"); }
  /// The newest frame (the window takes it when told; frames in between are skipped).
  std::shared_ptr<const LiveFrame> take_frame();

 Q_SIGNALS:
  void frameReady();
  void line(const QString& text);
  /// The walk ended (`ok`: the recording holds it) or could not start (`why`).
  void ended(const QString& recording_path, const QString& why, bool ok);

 private:
  void run();

  QString address_, folder_;
  AnalysisOptions options_;
  int poll_ms_;
  std::atomic<bool> stop_{false};
  std::unique_ptr<QThread> thread_;
  std::mutex frame_lock_;
  std::shared_ptr<const LiveFrame> frame_;
  bool frame_pending_ = false;
};

}  // namespace headway::gui
