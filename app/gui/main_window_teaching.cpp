// SPDX-License-Identifier: GPL-3.0-or-later
// The main window's teaching mode: playback of the walk under the map, the pipeline explained at
// the cursor's step, the guided lessons (projects with a text beside them).
#include <QAction>
#include <QCoreApplication>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QTextBrowser>
#include <QVBoxLayout>

#include "headway/pipeline/project.hpp"
#include "headway/widgets/map_view.hpp"
#include "headway/widgets/method_style.hpp"
#include "headway/widgets/pipeline_panel.hpp"
#include "headway/widgets/playback_bar.hpp"
#include "data_paths.hpp"
#include "main_window.hpp"

namespace headway::gui {

void MainWindow::build_teaching() {
  // The map with the playback bar under it is the central widget.
  playback_ = new widgets::PlaybackBar;
  auto* centre = new QWidget;
  auto* layout = new QVBoxLayout(centre);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(map_, 1);
  layout->addWidget(playback_);
  setCentralWidget(centre);
  connect(playback_, &widgets::PlaybackBar::stepChanged, this, &MainWindow::share_cursor);
  connect(playback_, &widgets::PlaybackBar::timeChanged, this, [this](double, int step, double fraction) {
    if (map_->cursor_step() == step) map_->set_cursor_progress(step, fraction);  // the walkers move smoothly
  });
  connect(playback_, &widgets::PlaybackBar::playingChanged, this,
          [this](bool playing) { map_->set_trails(playing || (teaching_ && teaching_->isChecked())); });

  pipeline_ = new widgets::PipelinePanel;
  pipeline_dock_ = new QDockWidget(tr("Step explained"), this);
  pipeline_dock_->setObjectName(QStringLiteral("step explained"));
  pipeline_dock_->setWidget(pipeline_);
  addDockWidget(Qt::LeftDockWidgetArea, pipeline_dock_);
  lesson_ = new QTextBrowser;
  lesson_->setOpenExternalLinks(false);
  lesson_dock_ = new QDockWidget(tr("Lesson"), this);
  lesson_dock_->setObjectName(QStringLiteral("lesson"));
  lesson_dock_->setWidget(lesson_);
  addDockWidget(Qt::LeftDockWidgetArea, lesson_dock_);
  splitDockWidget(lesson_dock_, pipeline_dock_, Qt::Vertical);
  resizeDocks({lesson_dock_, pipeline_dock_}, {230, 600}, Qt::Vertical);
  resizeDocks({pipeline_dock_}, {400}, Qt::Horizontal);
  pipeline_dock_->hide();
  lesson_dock_->hide();

  teaching_ = new QAction(tr("&Teaching mode"), this);
  teaching_->setCheckable(true);
  teaching_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_T));
  teaching_->setToolTip(tr("Explain each step beside the map and draw the walkers' trails while playing"));
  connect(teaching_, &QAction::toggled, this, &MainWindow::set_teaching);
  particles_ = new QAction(tr("Show MPF &particles"), this);
  particles_->setCheckable(true);
  particles_->setChecked(true);
  particles_->setToolTip(tr("In teaching mode, where MPF ran: its particles at the cursor's step on the map, and the "
                            "moves a wall killed at that step"));
  connect(particles_, &QAction::toggled, this,
          [this](bool on) { map_->set_particle_cloud(on && teaching_->isChecked()); });

  connect(&session_, &Session::projectChanged, this, &MainWindow::show_lesson);
}

void MainWindow::set_teaching(bool on) {
  if (teaching_->isChecked() != on) {
    teaching_->setChecked(on);  // comes back here through toggled
    return;
  }
  pipeline_dock_->setVisible(on);
  lesson_dock_->setVisible(on && session_.project().lesson.has_value());
  map_->set_trails(on || playback_->playing());
  map_->set_particle_cloud(on && particles_->isChecked());
  if (on && map_->cursor_step() < 0 && playback_->step() >= 0) share_cursor(playback_->step());
  else if (on) share_cursor(map_->cursor_step());
}

void MainWindow::playback_to_step(int index) {
  const auto a = session_.analysis();
  if (!a || index < 0 || index >= static_cast<int>(a->pdr().steps.size())) return;
  playback_->seek(a->pdr().steps[static_cast<std::size_t>(index)].t_s);
}

bool MainWindow::method_shown(Method m) const {
  const QAction* a = method_visible_[static_cast<std::size_t>(m)];
  return !a || a->isChecked();
}

void MainWindow::show_lesson() {
  const auto& lesson = session_.project().lesson;
  if (!lesson) {
    lesson_->clear();
    lesson_dock_->hide();
    return;
  }
  QString html = QStringLiteral("<h3>%1</h3>").arg(QString::fromStdString(lesson->title).toHtmlEscaped());
  for (const QString& p : QString::fromStdString(lesson->text).split(QStringLiteral("\n\n"), Qt::SkipEmptyParts)) {
    html += QStringLiteral("<p>%1</p>").arg(p.trimmed().toHtmlEscaped().replace(QLatin1Char('\n'), QLatin1Char(' ')));
  }
  lesson_->setHtml(html);
  if (!lesson_just_opened_) return;  // a lesson's settings apply when it opens, not at every edit
  lesson_just_opened_ = false;
  for (Method m : kMethods) {
    const bool shown = lesson->methods_shown.empty() ||
                       std::find(lesson->methods_shown.begin(), lesson->methods_shown.end(), m) != lesson->methods_shown.end();
    method_visible_[static_cast<std::size_t>(m)]->setChecked(shown);
  }
  set_teaching(true);
  lesson_dock_->show();
}

QStringList MainWindow::lesson_paths() {
  return lesson_paths_in(data_dirs(QCoreApplication::applicationDirPath()));
}

void MainWindow::build_lessons_menu(QMenu* menu) {
  const QStringList paths = lesson_paths();
  for (const QString& p : paths) {
    QString title = QFileInfo(p).dir().dirName();
    try {
      const Project project = read_project(p.toStdString());
      if (project.lesson) title = QString::fromStdString(project.lesson->title);
    } catch (const std::exception&) {
      // listed by its folder's name; opening it reports what is wrong
    }
    menu->addAction(title, this, [this, p] { open_path(p); });
  }
  if (paths.isEmpty()) menu->addAction(tr("(no lessons found beside the application)"))->setEnabled(false);
}

}  // namespace headway::gui
