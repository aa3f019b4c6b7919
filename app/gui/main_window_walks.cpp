// SPDX-License-Identifier: GPL-3.0-or-later
// The main window's walk set: File › Open walk set, the Walks dock, re-evaluation when the
// parameters change, and opening a walk of the set with its row's options.
#include <QDockWidget>
#include <QFileDialog>
#include <QMenu>
#include <QMessageBox>
#include <QTimer>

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

void MainWindow::open_walk(const WalkEntry& walk) {
  if (!maybe_save()) return;
  session_.open_recording(QString::fromStdString(walk.recording));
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
