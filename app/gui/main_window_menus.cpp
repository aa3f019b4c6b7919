// SPDX-License-Identifier: GPL-3.0-or-later
// The main window's menus and toolbar (File, Edit, View, Teach, Help; the Plan menu is in
// main_window_plan.cpp), the recent files and the figure export.
#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QTabWidget>
#include <QToolBar>
#include <QUndoStack>

#include "headway/widgets/analysis_plots.hpp"
#include "headway/widgets/figure_export.hpp"
#include "headway/widgets/map_view.hpp"
#include "headway/widgets/method_style.hpp"
#include "headway/widgets/playback_bar.hpp"
#include "headway/version.hpp"
#include "main_window.hpp"

namespace headway::gui {

void MainWindow::build_menus() {
  build_file_menu();
  build_edit_menu();
  build_plan_menu();
  build_view_menu();
  build_teach_menu();
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About Headway"), this, &MainWindow::show_about);
  build_toolbar();
}

void MainWindow::build_file_menu() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open recording or project…"), QKeySequence::Open, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open a recording or a project"),
                                                      settings_.value(QStringLiteral("paths/last")).toString(),
                                                      tr("Recordings and projects (*.txt *.csv *.headway);;All files (*)"));
    if (!path.isEmpty()) open_path(path);
  });
  file->addAction(tr("Open recording &folder (phyphox, Sensor Logger)…"), this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Open a recording folder"));
    if (!dir.isEmpty()) open_path(dir);
  });
  recent_menu_ = file->addMenu(tr("Open &recent"));
  rebuild_recent_menu();
  file->addAction(tr("Open &plan…"), this, &MainWindow::open_plan);
  build_walk_set(file);
  build_live_menu(file);
  file->addSeparator();
  file->addAction(tr("&Save project"), QKeySequence::Save, this, [this] {
    if (session_.project_path().isEmpty()) {
      const QString path = QFileDialog::getSaveFileName(this, tr("Save the project"), QString(), tr("Headway projects (*.headway)"));
      if (!path.isEmpty()) save_to(path);
    } else {
      save_to(session_.project_path());
    }
  });
  file->addAction(tr("Save project &as…"), QKeySequence::SaveAs, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save the project as"), session_.project_path(),
                                                      tr("Headway projects (*.headway)"));
    if (!path.isEmpty()) save_to(path);
  });
  file->addSeparator();
  file->addAction(tr("&Export the current plot…"), QKeySequence(Qt::CTRL | Qt::Key_E), this,
                  [this] { export_plot(static_cast<widgets::AnalysisPlot*>(plot_tabs_->currentWidget())); });
  file->addAction(tr("Export the &map…"), this, [this] { export_plot(map_); });
  file->addAction(tr("Export &all figures…"), this, &MainWindow::export_all);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
}

void MainWindow::build_edit_menu() {
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  undo_ = session_.undo_stack()->createUndoAction(this, tr("&Undo"));
  undo_->setShortcut(QKeySequence::Undo);
  redo_ = session_.undo_stack()->createRedoAction(this, tr("&Redo"));
  redo_->setShortcut(QKeySequence::Redo);
  edit->addAction(undo_);
  edit->addAction(redo_);
  edit->addSeparator();
  edit->addAction(draw_);
  edit->addAction(delete_);
}

// The methods shown, the map's extent and the docks.
void MainWindow::build_view_menu() {
  QMenu* view = menuBar()->addMenu(tr("&View"));
  for (Method m : kMethods) {
    QAction* a = view->addAction(widgets::method_label(m));
    a->setCheckable(true);
    a->setChecked(true);
    connect(a, &QAction::toggled, this, [this] { refresh_views(false); });
    method_visible_[static_cast<std::size_t>(m)] = a;
  }
  view->addSeparator();
  // The map's extent, as a GIS's "zoom to layer" and "full extent": a walk is often a small part of
  // a mall's floor.
  zoom_walk_ = view->addAction(tr("Zoom to the &walk"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_W), this, [this] {
    map_->frame_walk();
  });
  zoom_all_ = view->addAction(tr("Zoom to the whole &plan"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_F), this, [this] {
    map_->prepare_for_size(map_->width(), map_->height());
    map_->replot(QCustomPlot::rpQueuedReplot);
  });
  view->addSeparator();
  for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());
}

// The teaching mode, the playback and the lessons.
void MainWindow::build_teach_menu() {
  QMenu* teach = menuBar()->addMenu(tr("&Teach"));
  teach->addAction(teaching_);
  teach->addAction(particles_);
  teach->addSeparator();
  for (QAction* a : {playback_->play_action(), playback_->step_forward_action(), playback_->step_back_action(),
                     playback_->rewind_action()}) {
    teach->addAction(a);
  }
  teach->addSeparator();
  build_lessons_menu(teach->addMenu(tr("&Lessons")));
}

void MainWindow::show_about() {
  QMessageBox::about(this, tr("About Headway"),
                     tr("<h3>Headway %1</h3><p>A studio for pedestrian dead reckoning with a phone's inertial sensors.</p>"
                        "<p>It implements the heading estimation of <i>A heading estimation method with real-time "
                        "compensation based on Kalman filter</i> (KHD; ISPRS Int. J. Geo-Inf. 2016, 5, 98): a Kalman "
                        "filter learns the five coefficients of the compass error model from the corridor directions "
                        "of a building, beside the raw (OHD), map-snapped (GHD) and least-squares (LHD) headings.</p>"
                        "<p><small>Built from git commit %2.</small></p>")
                         .arg(QApplication::applicationVersion(), QString::fromLatin1(kGitCommit)));
}

// Undo, redo, the corridor tools and the teaching mode.
void MainWindow::build_toolbar() {
  QToolBar* tb = addToolBar(tr("Main"));
  tb->setObjectName(QStringLiteral("main toolbar"));
  tb->addAction(undo_);
  tb->addAction(redo_);
  tb->addAction(draw_);
  tb->addAction(delete_);
  tb->addSeparator();
  tb->addAction(teaching_);
  add_walls_toolbar();
}

void MainWindow::add_recent(const QString& path) {
  QStringList recent = settings_.value(QStringLiteral("recent")).toStringList();
  recent.removeAll(QFileInfo(path).absoluteFilePath());
  recent.prepend(QFileInfo(path).absoluteFilePath());
  while (recent.size() > 10) recent.removeLast();
  settings_.set(QStringLiteral("recent"), recent);
  rebuild_recent_menu();
}

void MainWindow::rebuild_recent_menu() {
  recent_menu_->clear();
  const QStringList recent = settings_.value(QStringLiteral("recent")).toStringList();
  for (const QString& p : recent) recent_menu_->addAction(p, this, [this, p] { open_path(p); });
  recent_menu_->setEnabled(!recent.isEmpty());
}

void MainWindow::export_plot(widgets::AnalysisPlot* plot) {
  if (!plot) return;
  const QString path = QFileDialog::getSaveFileName(this, tr("Export the plot"), plot->figure_name() + QStringLiteral(".png"),
                                                    tr("PNG image (*.png);;PDF (*.pdf);;SVG (*.svg)"));
  if (path.isEmpty()) return;
  try {
    widgets::save_plot(*plot, path, std::max(plot->width(), 800), std::max(plot->height(), 500));
    log(tr("Exported %1").arg(path), false);
    if (auto a = session_.analysis()) plot->show_analysis(*a, plot_context());  // back to the window's size
  } catch (const std::exception& e) {
    log(QString::fromStdString(e.what()), true);
  }
}

void MainWindow::export_all() {
  const auto a = session_.analysis();
  if (!a) return;
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Export every figure to"));
  if (dir.isEmpty()) return;
  try {
    widgets::ExportOptions o;
    o.formats = {QStringLiteral("png"), QStringLiteral("pdf"), QStringLiteral("svg")};
    const auto figures = widgets::export_figures(*a, plot_context(), dir, o);
    log(tr("Exported %1 figures to %2").arg(figures.size()).arg(dir), false);
  } catch (const std::exception& e) {
    log(QString::fromStdString(e.what()), true);
  }
}

}  // namespace headway::gui
