// SPDX-License-Identifier: GPL-3.0-or-later
#include "live_walk.hpp"

#include <QDir>
#include <chrono>

#include "headway/base/diagnostics.hpp"
#include "headway/live/live_analysis.hpp"
#include "headway/live/live_recording.hpp"
#include "live_session.hpp"

namespace headway::gui {
namespace {
double steady_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

LiveWalk::LiveWalk(QString address, AnalysisOptions options, QString folder, int poll_ms, QObject* parent)
    : QObject(parent), address_(std::move(address)), folder_(std::move(folder)), options_(std::move(options)),
      poll_ms_(poll_ms) {}

LiveWalk::~LiveWalk() {
  stop_ = true;
  if (thread_) thread_->wait();
}

void LiveWalk::start() {
  thread_.reset(QThread::create([this] { run(); }));
  thread_->start();
}

std::shared_ptr<const LiveFrame> LiveWalk::take_frame() {
  const std::lock_guard guard(frame_lock_);
  frame_pending_ = false;
  return frame_;
}

void LiveWalk::run() {
  QString why;
  bool ok = false;
  try {
    QDir().mkpath(folder_);
    LiveRecording rec(recording_path().toStdString(), address_.toStdString());
    LiveAnalysis live(options_, address_.toStdString());
    std::string link_line;
    bool analysing = true;
    double arrived_s = 0.0;
    // A frame for the window: only the newest is kept, and the window told once until it takes it.
    auto publish = [&] {
      auto f = std::make_shared<LiveFrame>();
      f->analysis = std::make_shared<const Analysis>(live.snapshot());
      if (const MapMatchingFilter* m = live.mpf_filter()) {
        f->cloud = m->particles();
        f->killed = m->killed_moves();
        if (!live.mpf_steps().empty()) f->cloud_info = live.mpf_steps().back();
      }
      f->link = QString::fromStdString(link_line);
      f->arrived_s = arrived_s;
      f->made_s = steady_s();
      bool notify = false;
      {
        const std::lock_guard guard(frame_lock_);
        frame_ = std::move(f);
        notify = !frame_pending_;
        frame_pending_ = true;
      }
      if (notify) Q_EMIT frameReady();
    };
    auto analyse = [&](bool final) {
      if (!analysing) return;
      try {
        if (live.advance(final) > 0 || final) publish();
      } catch (const std::exception& e) {  // the recording goes on: nothing the phone sent is lost
        analysing = false;
        Q_EMIT line(tr("The live analysis stopped (%1); the walk is still recorded").arg(QString::fromUtf8(e.what())));
      }
    };
    phone::LiveSessionOptions o;
    o.address = address_.toStdString();
    o.poll_ms = poll_ms_;
    phone::LiveSessionHooks h;
    h.stop = &stop_;
    h.samples = [&](const SampleChunk& c) {
      live.add(c);
      arrived_s = steady_s();
    };
    h.after_poll = [&](double) { analyse(false); };
    h.say = [&](const std::string& s) {
      if (s.rfind("live: t ", 0) == 0) link_line = s.substr(6);  // the figures: drawn in the status line
      else Q_EMIT line(QString::fromStdString(s));
    };
    const nlohmann::json link = phone::run_live_session(o, rec, h);
    rec.close();
    analyse(true);
    for (const Diagnostic& d : rec.warnings()) Q_EMIT line(QString::fromStdString(d.to_string()));
    for (const Diagnostic& d : live.warnings()) Q_EMIT line(QString::fromStdString(d.to_string()));
    why = QString::fromStdString(link.value("ended", std::string()));
    ok = true;
  } catch (const std::exception& e) {
    why = QString::fromUtf8(e.what());
  }
  Q_EMIT ended(recording_path(), why, ok);
}

}  // namespace headway::gui
