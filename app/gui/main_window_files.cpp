// SPDX-License-Identifier: GPL-3.0-or-later
// The main window's files: opening a recording or a project (restoring an autosave, finding a moved
// recording), saving, asking before unsaved changes are lost, and files dropped on the window.
#include <QCloseEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QMimeData>

#include "headway/io/find_recordings.hpp"
#include "main_window.hpp"

namespace headway::gui {

void MainWindow::open_path(const QString& path) {
  if (!maybe_save()) return;
  settings_.set(QStringLiteral("paths/last"), QFileInfo(path).absolutePath());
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
  } else if (QFileInfo(path).isDir() && !is_recording(path.toStdString())) {
    // A folder that is no recording itself (not phyphox, not Sensor Logger): a dataset's folder,
    // e.g. an MS ILC SITE/FLOOR with its traces. Its recordings open as a walk set.
    open_walk_set(path);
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
  settings_.set(QStringLiteral("window/geometry"), saveGeometry());
  settings_.set(QStringLiteral("window/state"), saveState());
  e->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  if (e->mimeData()->hasUrls()) e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
  const auto urls = e->mimeData()->urls();
  if (!urls.isEmpty() && urls.front().isLocalFile()) open_path(urls.front().toLocalFile());
}

}  // namespace headway::gui
