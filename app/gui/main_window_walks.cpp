// SPDX-License-Identifier: GPL-3.0-or-later
// The main window's walk set: File › Open walk set, the Walks dock, re-evaluation when the
// parameters change, and opening a walk of the set with its row's options.
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QRegularExpression>
#include <QMenu>
#include <QMessageBox>
#include <QTimer>

#include "headway/evaluation/brought_trajectory.hpp"
#include "headway/pipeline/method_registry.hpp"
#include "headway/pipeline/parameter_table.hpp"
#include "headway/plan/plan.hpp"
#include "headway/widgets/walk_set_panel.hpp"
#include "main_window.hpp"

namespace headway::gui {
namespace {

// The options a walk set is evaluated with: the project's PDR and method options; the corridors
// and the plan are each walk's own (its row, or a plan beside it).
AnalysisOptions set_options(const Project& p) {
  AnalysisOptions o = analysis_options(p);
  o.plan.reset();
  o.directions_deg.reset();
  o.directions_from_walk = false;
  return o;
}

std::string options_key(const Project& p) {
  return parameters_to_json(p).dump();
}

}  // namespace

void MainWindow::build_walk_set(QMenu* file) {
  walk_set_ = new widgets::WalkSetPanel;
  walk_set_dock_ = new QDockWidget(tr("Walks"), this);
  walk_set_dock_->setObjectName(QStringLiteral("walks"));
  walk_set_dock_->setWidget(walk_set_);
  addDockWidget(Qt::BottomDockWidgetArea, walk_set_dock_);
  walk_set_dock_->hide();  // shown, beside the plots, when a set is opened
  file->addAction(tr("Open &walk set (manifest)…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open a walk set"), settings_.value(QStringLiteral("paths/last")).toString(),
                                                      tr("Walk manifests (*.csv);;All files (*)"));
    if (!path.isEmpty()) open_walk_set(path);
  });
  file->addAction(tr("Open walk set &folder…"), this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Open a folder of recordings as a walk set"));
    if (!dir.isEmpty()) open_walk_set(dir);
  });
  file->addAction(tr("Over&lay a trajectory (TUM, CSV)…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Draw a trajectory of your own method over the map"),
                                                      QFileInfo(session_.recording_path()).absolutePath(),
                                                      tr("Trajectories (*.tum *.txt *.csv);;All files (*)"));
    if (!path.isEmpty()) overlay_trajectory(path);
  });
  auto* debounce = new QTimer(this);
  debounce->setSingleShot(true);
  debounce->setInterval(300);
  connect(debounce, &QTimer::timeout, this, [this] {
    if (!walk_set_->has_set()) return;
    const std::string key = options_key(session_.project());
    if (key == walk_set_key_) return;
    walk_set_key_ = key;
    walk_set_->evaluate(set_options(session_.project()));
  });
  connect(&session_, &Session::projectChanged, debounce, qOverload<>(&QTimer::start));
  connect(walk_set_, &widgets::WalkSetPanel::openWalk, this, &MainWindow::open_walk);
  connect(walk_set_, &widgets::WalkSetPanel::opened, this, [this] {
    log(tr("Walk set %1: %2 walks, evaluating with the current parameters").arg(walk_set_->set_path()).arg(walk_set_->walks().size()),
        false);
    raise_walk_set();
  });
  connect(walk_set_, &widgets::WalkSetPanel::openFailed, this, [this](const QString& error) {
    log(error, true);
    if (interactive_) QMessageBox::warning(this, tr("Cannot open the walk set"), error);
  });
  connect(walk_set_, &widgets::WalkSetPanel::evaluated, this, [this] {
    log(tr("Walk set evaluated: %1 walks").arg(walk_set_->walks().size()), false);
  });
}

// The Walks dock shown (tabbed with the plots the first time) and made the current tab, now and
// once the window has laid its docks out (a set asked for on the command line is opened before the
// window shows). QWidget::raise does nothing for a widget that is already its parent's topmost
// child, so a dock raised before the window showed would stay under the plots: lowered first, the
// raise is always a change of order, which is what makes a tabbed dock the current tab.
void MainWindow::raise_walk_set() {
  if (walk_set_dock_->isHidden()) {
    if (auto* plots = findChild<QDockWidget*>(QStringLiteral("plots"))) tabifyDockWidget(plots, walk_set_dock_);
    walk_set_dock_->show();
  }
  auto raise = [dock = walk_set_dock_] {
    dock->lower();
    dock->raise();
  };
  raise();
  QTimer::singleShot(0, walk_set_dock_, raise);
}

void MainWindow::open_walk_set(const QString& path) {
  raise_walk_set();
  walk_set_->open_set(path);
  walk_set_key_ = options_key(session_.project());
  walk_set_->evaluate(set_options(session_.project()));
  log(tr("Walk set %1: finding its walks").arg(path), false);
}

void MainWindow::bring_trajectory(const std::string& spec) {
  brought_.push_back(parse_brought_trajectory(spec));
  walk_set_->set_brought(brought_);
}

bool MainWindow::overlay_trajectory(const QString& path) {
  if (session_.recording_path().isEmpty()) {
    log(tr("Open a recording first: a trajectory is drawn over its map"), true);
    return false;
  }
  try {
    QString name = QFileInfo(path).completeBaseName();
    name.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9_.-]")), QStringLiteral("_"));
    const Method m = brought_method(name.left(32).toStdString());
    if (overlay_for_ != session_.recording_path()) overlay_.clear();
    overlay_for_ = session_.recording_path();
    std::erase_if(overlay_, [m](const widgets::PlotContext::BroughtTrack& b) { return b.method == m; });
    overlay_.push_back({m, read_brought_track(path.toStdString())});
    log(tr("Drew %1 over the map (%2 poses)").arg(name).arg(overlay_.back().track.t_s.size()), false);
  } catch (const std::exception& e) {
    log(QString::fromStdString(e.what()), true);
    return false;
  }
  refresh_views(false);
  return true;
}

// The set's brought trajectories of a walk opened from it, drawn over its map; one that cannot be
// read is a message (its row in the panel says why too).
void MainWindow::overlay_walk_trajectories(const WalkEntry& walk) {
  overlay_.clear();
  overlay_for_ = session_.recording_path();
  for (const BroughtTrajectory& b : walk_set_->brought()) {
    try {
      overlay_.push_back({b.method, read_brought_track(brought_path(b, walk))});
    } catch (const std::exception& e) {
      log(QString::fromStdString(e.what()), true);
    }
  }
}

void MainWindow::open_walk(const WalkEntry& walk) {
  if (!maybe_save()) return;
  session_.open_recording(QString::fromStdString(walk.recording));
  overlay_walk_trajectories(walk);
  // The row's options, as `evaluate` applies them: its directions and declination, then its plan.
  Parameters parameters = session_.project();
  if (walk.declination_deg) parameters.pdr.declination_deg = *walk.declination_deg;
  if (walk.directions_deg || walk.declination_deg) {
    session_.set_parameters(parameters, walk.directions_deg ? walk.directions_deg : session_.project().directions_deg,
                            session_.project().directions_from_walk);
  }
  if (walk.plan) {
    try {
      session_.set_plan(read_plan(*walk.plan), tr("Plan of the walk set's row"));
    } catch (const std::exception& e) {
      log(QString::fromStdString(e.what()), true);
    }
  }
  walk_set_key_ = options_key(session_.project());  // opening a walk is not a parameter change of the set
  log(tr("Opened %1 from the walk set").arg(QString::fromStdString(walk.name)), false);
}

}  // namespace headway::gui
