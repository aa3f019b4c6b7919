// SPDX-License-Identifier: GPL-3.0-or-later
// File › Connect to a phone: the live walk's wiring (the link and its analysis are LiveWalk's).
#include <QAction>
#include <QDateTime>
#include <QDir>
#include <QMenu>
#include <QStandardPaths>
#include <chrono>

#include "headway/widgets/map_view.hpp"
#include "headway/widgets/playback_bar.hpp"
#include "connect_dialog.hpp"
#include "experiment_server.hpp"
#include "live_walk.hpp"
#include "main_window.hpp"

namespace headway::gui {

namespace {
double steady_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

MainWindow::~MainWindow() = default;

void MainWindow::build_live_menu(QMenu* file) {
  file->addSeparator();
  connect_ = file->addAction(tr("&Connect to a phone…"), this, &MainWindow::connect_dialog);
  connect_->setStatusTip(tr("Walk live with phyphox's remote access: the steps, headings, the Kalman filter and "
                            "MPF's cloud drawn as the samples come"));
  stop_live_ = file->addAction(tr("S&top the live walk"), this, &MainWindow::stop_live);
  stop_live_->setEnabled(false);
}

void MainWindow::connect_dialog() {
  // The experiment for the phone to load, served from this computer once asked for.
  if (!experiment_server_) {
    experiment_server_ = std::make_unique<phone::ExperimentServer>(phone::headway_phyphox_experiment());
    const QHostAddress here = phone::local_network_address();
    if (here.isNull() || !experiment_server_->listen(here)) experiment_server_.reset();
  }
  ConnectDialog d(settings_.value(QStringLiteral("live/address"), QStringLiteral("192.168.1.10:8080")).toString(),
                  experiment_server_.get(), this);
  if (d.exec() != QDialog::Accepted || d.address().isEmpty()) return;
  settings_.set(QStringLiteral("live/address"), d.address());
  start_live(d.address());
}

bool MainWindow::start_live(const QString& address, int poll_ms) {
  if (live_ && live_->running()) return false;
  const QString folder = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/live/") +
                         QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss-zzz"));
  live_ = std::make_unique<LiveWalk>(address, session_.live_options(), folder, poll_ms);
  live_latency_ms_.clear();
  connect(live_.get(), &LiveWalk::frameReady, this, &MainWindow::draw_live_frame);
  connect(live_.get(), &LiveWalk::line, this, [this](const QString& s) { log(s, false); });
  connect(live_.get(), &LiveWalk::ended, this, &MainWindow::live_ended);
  log(tr("Live: connecting to %1; the walk is recorded to %2").arg(address, live_->recording_path()), false);
  status_->setText(tr("Live: connecting to %1…").arg(address));
  connect_->setEnabled(false);
  stop_live_->setEnabled(true);
  live_->start();
  return true;
}

void MainWindow::stop_live() {
  if (live_) live_->stop();
}

void MainWindow::draw_live_frame() {
  if (!live_) return;
  const std::shared_ptr<const LiveFrame> f = live_->take_frame();
  if (!f || !f->analysis) return;
  session_.show_live(f->analysis);  // refresh_views draws it: the map, the plots, the Kalman tabs
  const Analysis& a = *f->analysis;
  const int last = static_cast<int>(a.pdr().steps.size()) - 1;
  if (last >= 0) {
    playback_to_step(last);
    if (a.has(Method::mpf)) map_->set_live_cloud(last, f->cloud, f->killed, f->cloud_info);
    const Track& walker = a.has(Method::mpf) ? a.mpf.track : a.methods ? a.rkhd.track : a.raw_track;
    // The first frame zooms to the walker: a classroom sees the corridor, not the whole floor.
    constexpr double kLiveViewHeight_m = 40.0;
    if (!walker.x_m.empty()) {
      map_->follow(walker.x_m.back(), walker.y_m.back(),
                   live_latency_ms_.empty() ? std::optional(kLiveViewHeight_m) : std::nullopt);
    }
  }
  status_->setText(tr("Live: %1 steps | %2").arg(last + 1).arg(f->link));
  map_->replot(QCustomPlot::rpImmediateRefresh);  // drawn now, so that the latency is to the drawn step
  live_latency_ms_.push_back(1000.0 * (steady_s() - f->arrived_s));
}

void MainWindow::live_ended(const QString& recording_path, const QString& why, bool ok) {
  connect_->setEnabled(true);
  stop_live_->setEnabled(false);
  map_->clear_live_cloud();
  if (!ok) {
    log(tr("Live: %1").arg(why), true);
    status_->setText(tr("Live: %1").arg(why));
    return;
  }
  log(tr("Live: the walk ended (%1); opening its recording %2 for the recorded analysis").arg(why, recording_path), false);
  session_.open_live_recording(recording_path);
}

}  // namespace headway::gui
