// SPDX-License-Identifier: GPL-3.0-or-later
// The main window: the constructor wires the session to the panels; the views are redrawn from
// each new analysis. Docks, menus, files, the plan tools and teaching mode are in main_window_*.cpp.
#include "main_window.hpp"

#include <QFileInfo>
#include <QLabel>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QStatusBar>
#include <QTabWidget>
#include <QTime>
#include <QToolButton>

#include "headway/widgets/analysis_plots.hpp"
#include "headway/widgets/corridor_table.hpp"
#include "headway/widgets/map_view.hpp"
#include "headway/widgets/metrics_table.hpp"
#include "headway/widgets/parameter_panel.hpp"
#include "headway/widgets/pipeline_panel.hpp"
#include "headway/widgets/playback_bar.hpp"
#include "experiment_server.hpp"  // complete types for the members the constructor may destroy
#include "live_walk.hpp"

namespace headway::gui {

MainWindow::MainWindow(bool interactive, QWidget* parent) : QMainWindow(parent), interactive_(interactive) {
  setWindowIcon(QIcon(QStringLiteral(":/headway/headway.svg")));
  setAcceptDrops(true);
  map_ = new widgets::MapView;
  build_teaching();  // the map and the playback bar become the central widget
  build_docks();
  build_menus();

  progress_ = new QProgressBar;
  progress_->setRange(0, 0);
  progress_->setMaximumWidth(140);
  progress_->setVisible(false);
  cancel_ = new QToolButton;
  cancel_->setText(tr("Cancel"));
  cancel_->setVisible(false);
  status_ = new QLabel;
  statusBar()->addWidget(status_, 1);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancel_);
  connect(cancel_, &QToolButton::clicked, &session_, &Session::cancel);

  connect(&session_, &Session::message, this, &MainWindow::log);
  connect(&session_, &Session::analysisReady, this, [this] { refresh_views(true); });
  connect(&session_, &Session::projectChanged, this, [this] {
    refresh_title();
    corridors_->show_plan(session_.project().plan);
    const Project& p = session_.project();
    parameters_->set_parameters(p, p.directions_deg, p.directions_from_walk);
    refresh_walls();
  });
  connect(&session_, &Session::busyChanged, this, [this](bool busy) {
    progress_->setVisible(busy);
    cancel_->setVisible(busy);
  });
  connect(&session_, &Session::loadProgress, this, [this](int percent) {
    progress_->setRange(0, percent < 0 ? 0 : 100);  // 0, 0: busy without a known end
    progress_->setValue(std::max(percent, 0));
  });
  connect(map_, &widgets::MapView::corridorDrawn, this, [this](double x0, double y0, double x1, double y1) {
    Corridor c;
    c.name = "corridor " + std::to_string((session_.project().plan ? session_.project().plan->corridors.size() : 0) + 1);
    c.x0_m = x0;
    c.y0_m = y0;
    c.x1_m = x1;
    c.y1_m = y1;
    session_.add_corridor(c);
  });
  connect(map_, &widgets::MapView::corridorEndMoved, &session_, &Session::move_corridor_end);
  connect(map_, &widgets::MapView::corridorDeleteRequested, &session_, &Session::delete_corridor);
  connect(map_, &widgets::MapView::corridorSelected, corridors_, &widgets::CorridorTable::select_corridor);
  connect(corridors_, &widgets::CorridorTable::corridorSelected, this,
          [this](int i) { map_->set_selected_corridor(i < 0 ? std::nullopt : std::optional<int>(i)); });
  connect(corridors_, &widgets::CorridorTable::directionEdited, &session_, &Session::set_corridor_direction);
  connect(parameters_, &widgets::ParameterPanel::optionsEdited, this, [this] {
    session_.set_parameters(parameters_->parameters(), parameters_->typed_directions(), parameters_->directions_from_walk());
  });
  connect(map_, &widgets::AnalysisPlot::stepHovered, this, &MainWindow::share_cursor);
  for (widgets::AnalysisPlot* p : plots_) connect(p, &widgets::AnalysisPlot::stepHovered, this, &MainWindow::share_cursor);

  autosave_timer_.setInterval(30000);
  connect(&autosave_timer_, &QTimer::timeout, &session_, &Session::autosave);
  autosave_timer_.start();

  resize(1440, 900);
  if (settings_.contains(QStringLiteral("window/geometry"))) {
    restoreGeometry(settings_.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(settings_.value(QStringLiteral("window/state")).toByteArray());
  }
  set_teaching(false);  // the layout is restored, teaching mode is not: it starts off (a lesson turns it on)
  pipeline_dock_->hide();
  lesson_dock_->hide();
  // The Walks panel is shown when a set is opened; a layout saved with it raised would open on an
  // empty panel over the plots.
  walk_set_dock_->hide();
  if (auto* plots = findChild<QDockWidget*>(QStringLiteral("plots"))) plots->raise();
  refresh_title();
  log(tr("Headway ready. Open a recording or a project (File › Open), or drop one on the window."), false);
}

widgets::PlotContext MainWindow::plot_context() const {
  widgets::PlotContext ctx;
  const bool live = live_ && live_->running();  // the walk drawn is the phone's, not the recording's
  ctx.title = live ? tr("live from %1").arg(live_->address()) : QFileInfo(session_.recording_path()).fileName();
  ctx.live = live;
  ctx.plan = session_.project().plan;
  ctx.floor_image = session_.floor_image();
  for (std::size_t k = 0; k < kMethodCount; ++k) ctx.visible[k] = method_visible_[k] ? method_visible_[k]->isChecked() : true;
  if (!overlay_for_.isEmpty() && overlay_for_ == session_.recording_path()) ctx.brought = overlay_;
  return ctx;
}

void MainWindow::refresh_views(bool new_analysis) {
  const auto a = session_.analysis();
  if (!a) return;
  const widgets::PlotContext ctx = plot_context();
  map_->show_analysis(*a, ctx);
  for (widgets::AnalysisPlot* p : plots_) {
    p->show_analysis(*a, ctx);
    p->replot(QCustomPlot::rpQueuedReplot);
  }
  metrics_->show_analysis(*a);
  for (std::size_t k = 0; k < kMethodCount; ++k) {
    metrics_->setColumnHidden(static_cast<int>(k), !ctx.visible[k] || (kMethods[k] == Method::mpf && !a->has(Method::mpf)));
  }
  QString line = tr("%1 steps, %2 straight segments").arg(a->pdr().steps.size()).arg(a->methods ? a->methods->segments.size() : 0);
  if (a->methods && a->khd.position_error_m) {
    line += tr("; mean position error OHD %1 m, GHD %2 m, LHD %3 m, KHD %4 m, RKHD %5 m (%6)")
                .arg(a->ohd.position_error_m->mean, 0, 'f', 2)
                .arg(a->ghd.position_error_m->mean, 0, 'f', 2)
                .arg(a->lhd.position_error_m->mean, 0, 'f', 2)
                .arg(a->khd.position_error_m->mean, 0, 'f', 2)
                .arg(a->rkhd.position_error_m->mean, 0, 'f', 2)
                .arg(a->robust->updates > 0 ? tr("NIS %1").arg(a->robust->nis_mean, 0, 'f', 2) : tr("no RKHD updates"));
    if (a->has(Method::mpf) && a->mpf.position_error_m) line += tr(", MPF %1 m").arg(a->mpf.position_error_m->mean, 0, 'f', 2);
  } else if (!a->methods && session_.plan_status().isEmpty()) {
    line += tr("; no corridor directions yet: draw corridors or type directions");
  }
  if (!session_.plan_status().isEmpty()) line += QStringLiteral("; ") + session_.plan_status();
  parameters_->propose_walk_axes(session_.proposed_directions());
  status_->setText(line);
  // The views were drawn anew: the cursor (and the explanation) too. A new analysis goes to the
  // playback, which keeps its time (a what-if continues where it was) and puts the cursor on its step.
  if (new_analysis) playback_->set_walk(a->pdr());
  else share_cursor(map_->cursor_step());
}

void MainWindow::share_cursor(int step) {
  map_->set_cursor_step(step);
  for (widgets::AnalysisPlot* p : plots_) p->set_cursor_step(step);
  if (!pipeline_dock_->isHidden()) {  // teaching mode, or the panel opened from the View menu
    if (const auto a = session_.analysis()) pipeline_->show_step(*a, step);
  }
}

void MainWindow::show_plot_tab(const QString& name) {
  for (int i = 0; i < plot_tabs_->count(); ++i) {
    if (plot_tabs_->tabText(i).compare(name, Qt::CaseInsensitive) == 0) plot_tabs_->setCurrentIndex(i);
  }
}

void MainWindow::refresh_title() {
  QString name = session_.project_path().isEmpty() ? tr("untitled") : QFileInfo(session_.project_path()).fileName();
  setWindowTitle(QStringLiteral("%1[*] — Headway").arg(name));
  setWindowModified(session_.modified());
}

void MainWindow::log(const QString& text, bool error) {
  const QString stamp = QTime::currentTime().toString(QStringLiteral("HH:mm:ss"));
  log_->appendHtml(QStringLiteral("<span style=\"color:%1\">%2 %3</span>")
                       .arg(error ? QStringLiteral("#b00020") : QStringLiteral("#444"), stamp, text.toHtmlEscaped()));
  if (error) statusBar()->showMessage(text, 8000);
}

}  // namespace headway::gui
