// SPDX-License-Identifier: GPL-3.0-or-later
// The main window's docks: the plots in tabs, the corridors with their draw and delete actions,
// the parameters, the metrics and the log.
#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QTabWidget>
#include <QVBoxLayout>

#include "headway/widgets/analysis_plots.hpp"
#include "headway/widgets/corridor_table.hpp"
#include "headway/widgets/map_view.hpp"
#include "headway/widgets/metrics_table.hpp"
#include "headway/widgets/parameter_panel.hpp"
#include "main_window.hpp"

namespace headway::gui {

void MainWindow::build_docks() {
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);
  auto* plots_dock = add_dock(tr("Plots"), QStringLiteral("plots"), build_plot_tabs(), Qt::BottomDockWidgetArea);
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
  auto* corridors_dock = add_dock(tr("Corridors"), QStringLiteral("corridors"), corridor_box, Qt::RightDockWidgetArea);

  auto* parameters_dock =
      add_dock(tr("Parameters"), QStringLiteral("parameters"), build_parameter_scroll(), Qt::RightDockWidgetArea);
  // Corridors and parameters share one place as tabs: stacked with the metrics, the long parameter
  // form had two rows' height at the default window size. The corridors are drawn and picked on the
  // map, their table is for exact values; the parameters are what a user changes to watch the
  // metrics and plots follow, so theirs is the tab raised.
  tabifyDockWidget(corridors_dock, parameters_dock);
  parameters_dock->raise();
  metrics_ = new widgets::MetricsTable;
  add_dock(tr("Metrics (position error at the reference points)"), QStringLiteral("metrics"), metrics_,
           Qt::RightDockWidgetArea);
  log_ = new QPlainTextEdit;
  log_->setReadOnly(true);
  log_->setMaximumBlockCount(5000);
  auto* log_dock = add_dock(tr("Log"), QStringLiteral("log"), log_, Qt::BottomDockWidgetArea);
  tabifyDockWidget(plots_dock, log_dock);
  plots_dock->raise();
  build_corridor_actions(draw_button, delete_button);
}

QDockWidget* MainWindow::add_dock(const QString& title, const QString& name, QWidget* w, Qt::DockWidgetArea area) {
  auto* d = new QDockWidget(title, this);
  d->setObjectName(name);
  d->setWidget(w);
  addDockWidget(area, d);
  return d;
}

// Every plot but the map (the central widget) in a tab, each exporting itself from its context menu.
QWidget* MainWindow::build_plot_tabs() {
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
  build_kalman_source();
  return plot_tabs_;
}

// Whose Kalman filter the two Kalman tabs draw: KHD's (the paper's) or RKHD's single filter.
void MainWindow::build_kalman_source() {
  kalman_source_ = new QComboBox;
  kalman_source_->addItem(tr("KHD (paper)"));
  kalman_source_->addItem(tr("RKHD filter"));
  kalman_source_->setToolTip(tr("Whose Kalman filter the Kalman tabs show: KHD's over its updates, or RKHD's over every step"));
  plot_tabs_->setCornerWidget(kalman_source_, Qt::TopRightCorner);
  auto kalman_tab = [this](int index) { return dynamic_cast<widgets::KalmanPlot*>(plot_tabs_->widget(index)) != nullptr; };
  kalman_source_->setVisible(kalman_tab(plot_tabs_->currentIndex()));
  connect(plot_tabs_, &QTabWidget::currentChanged, this, [this, kalman_tab](int i) { kalman_source_->setVisible(kalman_tab(i)); });
  connect(kalman_source_, &QComboBox::currentIndexChanged, this, [this](int i) {
    const auto source = i == 1 ? widgets::KalmanFilterSource::rkhd : widgets::KalmanFilterSource::khd;
    const auto a = session_.analysis();
    for (widgets::AnalysisPlot* p : plots_) {
      auto* k = dynamic_cast<widgets::KalmanPlot*>(p);
      if (!k) continue;
      k->set_source(source);
      if (a) {
        k->show_analysis(*a, plot_context());
        k->set_cursor_step(k->cursor_step());
        k->replot(QCustomPlot::rpQueuedReplot);
      }
    }
  });
}

// The parameter panel in a scroll area: the panel is long, it scrolls rather than squeezing the map.
QWidget* MainWindow::build_parameter_scroll() {
  parameters_ = new widgets::ParameterPanel;
  auto* parameter_scroll = new QScrollArea;
  parameter_scroll->setWidget(parameters_);
  parameter_scroll->setWidgetResizable(true);
  parameter_scroll->setFrameShape(QFrame::NoFrame);
  parameter_scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  parameter_scroll->setMinimumWidth(parameters_->sizeHint().width() +
                                    parameter_scroll->verticalScrollBar()->sizeHint().width());
  return parameter_scroll;
}

// Draw and delete a corridor: the actions, kept in step with the corridor dock's buttons.
void MainWindow::build_corridor_actions(QPushButton* draw_button, QPushButton* delete_button) {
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
}  // namespace headway::gui
