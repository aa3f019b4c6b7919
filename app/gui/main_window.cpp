#include "main_window.hpp"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDialog>
#include <QDialogButtonBox>
#include <QListWidget>
#include <cstring>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <QTime>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include "headway/base/angles.hpp"
#include "headway/version.hpp"
#include "headway/widgets/analysis_plots.hpp"
#include "headway/widgets/corridor_table.hpp"
#include "headway/widgets/figure_export.hpp"
#include "headway/widgets/map_view.hpp"
#include "headway/widgets/method_style.hpp"
#include "headway/widgets/metrics_table.hpp"
#include "headway/widgets/parameter_panel.hpp"
#include "headway/widgets/pipeline_panel.hpp"
#include "headway/widgets/playback_bar.hpp"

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
    parameters_->set_options(session_.project().pdr, session_.project().methods, session_.project().robust,
                             session_.project().directions_deg, session_.project().directions_from_walk);
  });
  connect(&session_, &Session::busyChanged, this, [this](bool busy) {
    progress_->setVisible(busy);
    cancel_->setVisible(busy);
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
    session_.set_options(parameters_->pdr_options(), parameters_->method_options(), parameters_->robust_options(),
                         parameters_->typed_directions(), parameters_->directions_from_walk());
  });
  connect(map_, &widgets::AnalysisPlot::stepHovered, this, &MainWindow::share_cursor);
  for (widgets::AnalysisPlot* p : plots_) connect(p, &widgets::AnalysisPlot::stepHovered, this, &MainWindow::share_cursor);

  autosave_timer_.setInterval(30000);
  connect(&autosave_timer_, &QTimer::timeout, &session_, &Session::autosave);
  autosave_timer_.start();

  QSettings settings;
  resize(1440, 900);
  if (settings.contains(QStringLiteral("window/geometry"))) {
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
  }
  set_teaching(false);  // the layout is restored, teaching mode is not: it starts off (a lesson turns it on)
  pipeline_dock_->hide();
  lesson_dock_->hide();
  refresh_title();
  log(tr("Headway ready. Open a recording or a project (File › Open), or drop one on the window."), false);
}

void MainWindow::build_docks() {
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);
  auto dock = [this](const QString& title, const QString& name, QWidget* w, Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(w);
    addDockWidget(area, d);
    return d;
  };
  plot_tabs_ = new QTabWidget;
  const QStringList names = {tr("Headings"), tr("Kalman P"), tr("Kalman A…E"), tr("Corrections δ"), tr("Position error"), tr("Signals")};
  auto made = widgets::make_all_plots();
  for (std::size_t i = 1; i < made.size(); ++i) {  // the map is the central widget
    widgets::AnalysisPlot* p = made[i].release();
    plots_.push_back(p);
    plot_tabs_->addTab(p, names[static_cast<int>(i - 1)]);
    p->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(p, &QWidget::customContextMenuRequested, this, [this, p] { export_plot(p); });
  }
  made[0].reset();
  auto* plots_dock = dock(tr("Plots"), QStringLiteral("plots"), plot_tabs_, Qt::BottomDockWidgetArea);
  plots_dock->setMinimumHeight(300);

  auto* corridor_box = new QWidget;
  auto* cl = new QVBoxLayout(corridor_box);
  corridors_ = new widgets::CorridorTable;
  cl->addWidget(corridors_);
  auto* draw_button = new QPushButton(tr("Draw a corridor on the map"));
  draw_button->setCheckable(true);
  cl->addWidget(draw_button);
  auto* delete_button = new QPushButton(tr("Delete the selected corridor"));
  cl->addWidget(delete_button);
  dock(tr("Corridors"), QStringLiteral("corridors"), corridor_box, Qt::RightDockWidgetArea);

  parameters_ = new widgets::ParameterPanel;
  auto* parameter_scroll = new QScrollArea;  // the panel is long: it scrolls rather than squeezing the map
  parameter_scroll->setWidget(parameters_);
  parameter_scroll->setWidgetResizable(true);
  parameter_scroll->setFrameShape(QFrame::NoFrame);
  parameter_scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  parameter_scroll->setMinimumWidth(parameters_->sizeHint().width() +
                                    parameter_scroll->verticalScrollBar()->sizeHint().width());
  dock(tr("Parameters"), QStringLiteral("parameters"), parameter_scroll, Qt::RightDockWidgetArea);
  metrics_ = new widgets::MetricsTable;
  dock(tr("Metrics (position error at the reference points)"), QStringLiteral("metrics"), metrics_, Qt::RightDockWidgetArea);
  log_ = new QPlainTextEdit;
  log_->setReadOnly(true);
  log_->setMaximumBlockCount(5000);
  auto* log_dock = dock(tr("Log"), QStringLiteral("log"), log_, Qt::BottomDockWidgetArea);
  tabifyDockWidget(plots_dock, log_dock);
  plots_dock->raise();

  draw_ = new QAction(tr("&Draw corridor"), this);
  draw_->setCheckable(true);
  draw_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_D));
  connect(draw_, &QAction::toggled, map_, &widgets::MapView::set_draw_mode);
  connect(draw_, &QAction::toggled, draw_button, &QPushButton::setChecked);
  connect(draw_button, &QPushButton::toggled, draw_, &QAction::setChecked);
  delete_ = new QAction(tr("De&lete corridor"), this);
  delete_->setShortcut(QKeySequence::Delete);
  delete_->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  connect(delete_, &QAction::triggered, this, [this] {
    if (auto s = map_->selected_corridor()) session_.delete_corridor(*s);
  });
  connect(delete_button, &QPushButton::clicked, delete_, &QAction::trigger);
}

void MainWindow::build_menus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open recording or project…"), QKeySequence::Open, this, [this] {
    QSettings s;
    const QString path = QFileDialog::getOpenFileName(this, tr("Open a recording or a project"),
                                                      s.value(QStringLiteral("paths/last")).toString(),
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

  build_plan_menu();

  QMenu* view = menuBar()->addMenu(tr("&View"));
  for (Method m : kMethods) {
    QAction* a = view->addAction(widgets::method_label(m));
    a->setCheckable(true);
    a->setChecked(true);
    connect(a, &QAction::toggled, this, [this] { refresh_views(false); });
    method_visible_[static_cast<std::size_t>(m)] = a;
  }
  view->addSeparator();
  for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());

  QMenu* teach = menuBar()->addMenu(tr("&Teach"));
  teach->addAction(teaching_);
  teach->addSeparator();
  for (QAction* a : {playback_->play_action(), playback_->step_forward_action(), playback_->step_back_action(),
                     playback_->rewind_action()}) {
    teach->addAction(a);
  }
  teach->addSeparator();
  build_lessons_menu(teach->addMenu(tr("&Lessons")));

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About Headway"), this, [this] {
    QMessageBox::about(this, tr("About Headway"),
                       tr("<h3>Headway %1</h3><p>A studio for pedestrian dead reckoning with a phone's inertial sensors.</p>"
                          "<p>It implements the heading estimation of <i>A heading estimation method with real-time "
                          "compensation based on Kalman filter</i> (KHD; ISPRS Int. J. Geo-Inf. 2016, 5, 98): a Kalman "
                          "filter learns the five coefficients of the compass error model from the corridor directions "
                          "of a building, beside the raw (OHD), map-snapped (GHD) and least-squares (LHD) headings.</p>"
                          "<p><small>Built from git commit %2.</small></p>")
                           .arg(QApplication::applicationVersion(), QString::fromLatin1(kGitCommit)));
  });

  QToolBar* tb = addToolBar(tr("Main"));
  tb->setObjectName(QStringLiteral("main toolbar"));
  tb->addAction(undo_);
  tb->addAction(redo_);
  tb->addAction(draw_);
  tb->addAction(delete_);
  tb->addSeparator();
  tb->addAction(teaching_);
}

widgets::PlotContext MainWindow::plot_context() const {
  widgets::PlotContext ctx;
  ctx.title = QFileInfo(session_.recording_path()).fileName();
  ctx.plan = session_.project().plan;
  ctx.floor_image = session_.floor_image();
  for (std::size_t k = 0; k < kMethodCount; ++k) ctx.visible[k] = method_visible_[k] ? method_visible_[k]->isChecked() : true;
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
  for (std::size_t k = 0; k < kMethodCount; ++k) metrics_->setColumnHidden(static_cast<int>(k), !ctx.visible[k]);
  QString line = tr("%1 steps, %2 straight segments").arg(a->pdr().steps.size()).arg(a->methods ? a->methods->segments.size() : 0);
  if (a->methods && a->khd.position_error_m) {
    line += tr("; mean position error OHD %1 m, GHD %2 m, LHD %3 m, KHD %4 m, RKHD %5 m (%6)")
                .arg(a->ohd.position_error_m->mean, 0, 'f', 2)
                .arg(a->ghd.position_error_m->mean, 0, 'f', 2)
                .arg(a->lhd.position_error_m->mean, 0, 'f', 2)
                .arg(a->khd.position_error_m->mean, 0, 'f', 2)
                .arg(a->rkhd.position_error_m->mean, 0, 'f', 2)
                .arg(a->robust->updates > 0 ? tr("NIS %1").arg(a->robust->nis_mean, 0, 'f', 2) : tr("no RKHD updates"));
  } else if (!a->methods) {
    line += tr("; no corridor directions yet: draw corridors or type directions");
  }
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

void MainWindow::open_path(const QString& path) {
  if (!maybe_save()) return;
  QSettings().setValue(QStringLiteral("paths/last"), QFileInfo(path).absolutePath());
  if (path.endsWith(QStringLiteral(".headway"))) {
    const QString autosave = path + QStringLiteral(".autosave");
    QString to_open = path;
    if (interactive_ && QFileInfo::exists(autosave) &&
        QFileInfo(autosave).lastModified() > QFileInfo(path).lastModified() &&
        QMessageBox::question(this, tr("Restore autosaved changes?"),
                              tr("Headway found changes to %1 that were not saved (perhaps after a crash). Restore them?")
                                  .arg(QFileInfo(path).fileName())) == QMessageBox::Yes) {
      to_open = autosave;
    }
    lesson_just_opened_ = true;
    if (session_.open_project(to_open)) {
      add_recent(path);
      if (!QFileInfo::exists(session_.recording_path())) {  // the recording moved: ask where it is
        log(tr("The project's recording is not at %1").arg(session_.recording_path()), true);
        if (interactive_) {
          QMessageBox::information(this, tr("Recording not found"),
                                   tr("The recording of this project is not at\n%1\nPlease show where it is now.")
                                       .arg(session_.recording_path()));
          const QString moved = QFileDialog::getOpenFileName(this, tr("Where is the recording?"),
                                                             QFileInfo(path).absolutePath());
          if (!moved.isEmpty()) session_.relocate_recording(moved);
        }
      }
    }
  } else {
    session_.open_recording(path);
    add_recent(path);
  }
}

bool MainWindow::save_to(const QString& path) {
  QString p = path;
  if (!p.endsWith(QStringLiteral(".headway"))) p += QStringLiteral(".headway");
  const bool ok = session_.save(p);
  if (ok) add_recent(p);
  else if (interactive_) QMessageBox::warning(this, tr("Not saved"), tr("The project could not be saved to %1.").arg(p));
  return ok;
}

bool MainWindow::maybe_save() {
  if (!session_.modified() || !interactive_) return true;
  const auto answer = QMessageBox::question(this, tr("Unsaved changes"), tr("Save the changes to this project first?"),
                                            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) {
    QString path = session_.project_path();
    if (path.isEmpty()) path = QFileDialog::getSaveFileName(this, tr("Save the project"), QString(), tr("Headway projects (*.headway)"));
    return !path.isEmpty() && save_to(path);
  }
  return true;
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!maybe_save()) {
    e->ignore();
    return;
  }
  QSettings s;
  s.setValue(QStringLiteral("window/geometry"), saveGeometry());
  s.setValue(QStringLiteral("window/state"), saveState());
  e->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  if (e->mimeData()->hasUrls()) e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
  const auto urls = e->mimeData()->urls();
  if (!urls.isEmpty() && urls.front().isLocalFile()) open_path(urls.front().toLocalFile());
}

void MainWindow::add_recent(const QString& path) {
  QSettings s;
  QStringList recent = s.value(QStringLiteral("recent")).toStringList();
  recent.removeAll(QFileInfo(path).absoluteFilePath());
  recent.prepend(QFileInfo(path).absoluteFilePath());
  while (recent.size() > 10) recent.removeLast();
  s.setValue(QStringLiteral("recent"), recent);
  rebuild_recent_menu();
}

void MainWindow::rebuild_recent_menu() {
  recent_menu_->clear();
  const QStringList recent = QSettings().value(QStringLiteral("recent")).toStringList();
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

void MainWindow::open_plan() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open a Headway plan"), QString(), tr("Plans (*.json)"));
  if (path.isEmpty()) return;
  try {
    Plan p = read_plan(path.toStdString());
    if (p.image && !p.image->path.empty()) {
      p.image->path = resolve_project_path(path.toStdString(), p.image->path);  // absolute until saved
    }
    session_.set_plan(p, tr("Open plan"));
  } catch (const std::exception& e) {
    log(QString::fromStdString(e.what()), true);
  }
}

void MainWindow::build_plan_menu() {
  QMenu* plan = menuBar()->addMenu(tr("&Plan"));
  plan->addAction(tr("&Import a GeoJSON floor plan (lon/lat)…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Import a GeoJSON floor plan"), QString(),
                                                      tr("GeoJSON (*.json *.geojson)"));
    if (!path.isEmpty()) import_geojson(path);
  });
  plan->addAction(tr("Load floor &image…"), this, &MainWindow::load_floor_image_dialog);
  plan->addAction(tr("&Scale the floor image by two points…"), this, [this] {
    log(tr("Click two points of the floor image whose distance you know."), false);
    map_->pick_points(2);
  });
  plan->addAction(tr("Set the &origin by a click…"), this, [this] {
    log(tr("Click the point that becomes (0, 0): where the walk starts."), false);
    map_->pick_points(1);
  });
  plan->addAction(tr("Set the plan's &north…"), this, [this] {
    bool ok = false;
    const double v = QInputDialog::getDouble(this, tr("The plan's north"),
                                             tr("Azimuth of the plan's up, clockwise from north (°):"),
                                             session_.project().plan ? session_.project().plan->up_azimuth_deg : 0.0,
                                             -360.0, 360.0, 3, &ok);
    if (ok) set_plan_north(v);
  });
  plan->addAction(tr("Suggest corridor &directions…"), this, &MainWindow::suggest_directions_dialog);
  connect(map_, &widgets::MapView::pointsPicked, this, [this](const QVector<QPointF>& pts) {
    if (pts.size() == 1) {
      set_plan_origin(pts.front());
    } else if (pts.size() == 2 && interactive_) {
      bool ok = false;
      const double d = QInputDialog::getDouble(this, tr("Scale the floor image"), tr("Distance between the points (m):"),
                                               10.0, 0.01, 10000.0, 3, &ok);
      if (ok) scale_floor_image(pts[0], pts[1], d);
    }
  });
}

bool MainWindow::import_geojson(const QString& path) {
  try {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) throw std::runtime_error(path.toStdString() + ": cannot open the file");
    std::optional<std::pair<double, double>> origin;
    if (const auto rec = session_.recording(); rec && rec->origin_lat_deg) {
      origin = std::make_pair(*rec->origin_lat_deg, *rec->origin_lon_deg);  // aligned with the geodetic truth
    }
    const GeoJsonPlan g = import_geojson_plan(f.readAll().toStdString(), path.toStdString(), origin);
    Plan p = session_.project().plan.value_or(Plan{});
    p.outlines = g.plan.outlines;
    session_.set_plan(p, tr("Import GeoJSON plan"));
    log(tr("Imported %1 shapes from %2, about %3° N, %4° E").arg(g.plan.outlines.size()).arg(path)
            .arg(g.origin_lat_deg, 0, 'f', 6).arg(g.origin_lon_deg, 0, 'f', 6), false);
    return true;
  } catch (const std::exception& e) {
    log(QString::fromStdString(e.what()), true);
    return false;
  }
}

void MainWindow::scale_floor_image(QPointF a, QPointF b, double distance_m) {
  Plan p = session_.project().plan.value_or(Plan{});
  const double measured = std::hypot(b.x() - a.x(), b.y() - a.y());
  if (!p.image || !(measured > 0.0) || !(distance_m > 0.0)) {
    log(tr("Scaling needs a floor image and two distinct points."), true);
    return;
  }
  p.image->metres_per_pixel *= distance_m / measured;
  session_.set_plan(p, tr("Scale floor image"));
  log(tr("Floor image scale: %1 m per pixel").arg(p.image->metres_per_pixel, 0, 'g', 6), false);
}

void MainWindow::set_plan_origin(QPointF o) {
  Plan p = session_.project().plan.value_or(Plan{});
  if (p.image) {
    p.image->origin_x_px += o.x() / p.image->metres_per_pixel;
    p.image->origin_y_px -= o.y() / p.image->metres_per_pixel;
  }
  for (Corridor& c : p.corridors) {
    c.x0_m -= o.x();
    c.x1_m -= o.x();
    c.y0_m -= o.y();
    c.y1_m -= o.y();
  }
  for (PlanOutline& outline : p.outlines) {
    for (auto& [x, y] : outline.points_m) {
      x -= o.x();
      y -= o.y();
    }
  }
  session_.set_plan(p, tr("Set plan origin"));
}

void MainWindow::set_plan_north(double up_azimuth_deg) {
  Plan p = session_.project().plan.value_or(Plan{});
  p.up_azimuth_deg = up_azimuth_deg;
  session_.set_plan(p, tr("Set the plan's north"));
}

std::vector<SuggestedDirection> MainWindow::suggest_directions() const {
  const auto& plan = session_.project().plan;
  if (plan) {
    const auto segments = plan_segments(*plan);
    if (!segments.empty()) return headway::suggest_directions(segments);
  }
  const QImage& img = session_.floor_image();
  if (img.isNull()) return {};
  const QImage grey = img.convertToFormat(QImage::Format_Grayscale8);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(grey.width()) * static_cast<std::size_t>(grey.height()));
  for (int y = 0; y < grey.height(); ++y) {
    std::memcpy(bytes.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(grey.width()), grey.constScanLine(y),
                static_cast<std::size_t>(grey.width()));
  }
  return suggest_directions_from_image(bytes, grey.width(), grey.height());
}

void MainWindow::accept_directions(const std::vector<double>& axes_deg) {
  if (axes_deg.empty()) return;
  Plan p = session_.project().plan.value_or(Plan{});
  for (double a : axes_deg) {
    p.extra_directions_deg.push_back(wrap360(a));
    p.extra_directions_deg.push_back(wrap360(a + 180.0));
  }
  session_.set_plan(p, tr("Accept suggested directions"));
}

void MainWindow::suggest_directions_dialog() {
  const auto suggested = suggest_directions();
  if (suggested.empty()) {
    log(tr("Nothing to suggest from: the plan has no outlines or corridors and no floor image."), true);
    return;
  }
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Suggested corridor directions"));
  auto* layout = new QVBoxLayout(&dialog);
  layout->addWidget(new QLabel(tr("Dominant directions of the plan's geometry. Tick the ones the walk follows:")));
  auto* list = new QListWidget;
  for (const SuggestedDirection& s : suggested) {
    auto* item = new QListWidgetItem(tr("%1° and %2°  (strength %3)")
                                         .arg(s.direction_deg, 0, 'f', 1)
                                         .arg(wrap360(s.direction_deg + 180.0), 0, 'f', 1)
                                         .arg(s.strength, 0, 'f', 2));
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(s.strength > 0.5 ? Qt::Checked : Qt::Unchecked);
    item->setData(Qt::UserRole, s.direction_deg);
    list->addItem(item);
  }
  layout->addWidget(list);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  layout->addWidget(buttons);
  if (dialog.exec() != QDialog::Accepted) return;
  std::vector<double> chosen;
  for (int i = 0; i < list->count(); ++i) {
    if (list->item(i)->checkState() == Qt::Checked) chosen.push_back(list->item(i)->data(Qt::UserRole).toDouble());
  }
  accept_directions(chosen);
}

void MainWindow::load_floor_image_dialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Load a floor image"), QString(), tr("Images (*.png *.jpg *.jpeg)"));
  if (path.isEmpty()) return;
  bool ok = false;
  const double mpp = QInputDialog::getDouble(this, tr("Image scale"), tr("Metres per pixel:"), 0.05, 1e-4, 10.0, 4, &ok);
  if (!ok) return;
  Plan p = session_.project().plan.value_or(Plan{});
  p.image = FloorImage{path.toStdString(), mpp, 0.0, 0.0, 0.0};
  session_.set_plan(p, tr("Load floor image"));
  log(tr("Floor image placed with its top-left corner at (0, 0); edit the plan's origin_px to move it."), false);
}

}  // namespace headway::gui
