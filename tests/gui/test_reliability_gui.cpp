// SPDX-License-Identifier: GPL-3.0-or-later
// No lost work in the desktop application QTest on the offscreen platform: the
// autosave after a crash is offered and restores the edit; a save that cannot be written says so
// and keeps the unsaved state; a malformed project, plan or GeoJSON leaves the window as it was.
#include <QAbstractButton>
#include <QFileDialog>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPointer>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <csignal>
#include <memory>
#include <sys/resource.h>

#include "headway/pipeline/project.hpp"
#include "main_window.hpp"
#include "read_only_folder.hpp"

using headway::gui::MainWindow;

namespace {

const QString kSampleDir = QStringLiteral(HEADWAY_SOURCE_DIR "/sample_data/sessi-4th-floor");

/// The sample project copied into `dir` (with its walk, plan and image), so that saves and
/// autosaves happen there; its path.
QString copy_sample(const QTemporaryDir& dir) {
  for (const char* name : {"project.headway", "walk.txt", "plan.json", "floor.png", "truth.csv"}) {
    QFile::copy(kSampleDir + QLatin1Char('/') + QLatin1String(name), dir.filePath(QLatin1String(name)));
  }
  return dir.filePath(QStringLiteral("project.headway"));
}

// A full disk, faked by a file size limit while it lives: a write past `bytes` fails (EFBIG, as
// ENOSPC would), SIGXFSZ ignored so the write returns the error instead of killing the test.
class FullDisk {
 public:
  explicit FullDisk(rlim_t bytes) : old_handler_(std::signal(SIGXFSZ, SIG_IGN)) {
    getrlimit(RLIMIT_FSIZE, &before_);
    const rlimit tiny{bytes, before_.rlim_max};
    setrlimit(RLIMIT_FSIZE, &tiny);
  }
  FullDisk(const FullDisk&) = delete;
  FullDisk& operator=(const FullDisk&) = delete;
  ~FullDisk() {
    setrlimit(RLIMIT_FSIZE, &before_);
    std::signal(SIGXFSZ, old_handler_);
  }

 private:
  rlimit before_{};
  void (*old_handler_)(int);
};

QByteArray read_bytes(const QString& path) {
  QFile f(path);
  f.open(QIODevice::ReadOnly);
  return f.readAll();
}

std::size_t corridor_count(MainWindow& w) {
  return w.session().project().plan ? w.session().project().plan->corridors.size() : 0;
}

void open_and_wait(MainWindow& w, const QString& path) {
  w.resize(1200, 800);
  w.show();
  QSignalSpy ready(&w.session(), &headway::gui::Session::analysisReady);
  w.open_path(path);
  QVERIFY(ready.wait(30000));
}

/// Answers the next modal dialog: a message box with `button`, a file dialog with `file`.
void answer_next_dialog(QMessageBox::StandardButton button, const QString& file = {}) {
  auto* timer = new QTimer(qApp);  // owned by the application: freed even if no tick follows the last dialog
  timer->setInterval(50);
  // A dialog is answered again at every tick until it has closed (a file dialog may not take the
  // file at the first try).
  struct Answered {
    bool seen = false;
    QPointer<QWidget> dialog;
  };
  auto answered = std::make_shared<Answered>();
  QObject::connect(timer, &QTimer::timeout, [timer, button, file, answered] {
    QWidget* modal = QApplication::activeModalWidget();
    if (answered->seen && (!answered->dialog || modal != answered->dialog.data())) {
      timer->stop();
      timer->deleteLater();
      return;
    }
    if (auto* box = qobject_cast<QMessageBox*>(modal)) {
      *answered = {true, box};
      box->button(button)->click();
    } else if (auto* dialog = qobject_cast<QFileDialog*>(modal)) {
      *answered = {true, dialog};
      // Its folder, then the name typed into its line edit: selectFile leaves the edit as it is
      // while the edit has the focus (Qt 6.4), and then nothing is selected.
      dialog->setDirectory(QFileInfo(file).absolutePath());
      dialog->selectFile(QFileInfo(file).fileName());
      if (auto* edit = dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"))) edit->setText(QFileInfo(file).fileName());
      QMetaObject::invokeMethod(dialog, "accept");
    }
  });
  timer->start();
}

/// Everything the user sees of the project: if this is unchanged, the window is as it was.
struct WindowState {
  std::string project;
  QString title, path;
  bool modified = false;
  const void* analysis = nullptr;
  bool operator==(const WindowState&) const = default;
};
WindowState state_of(MainWindow& w) {
  return {headway::project_to_json(w.session().project()), w.windowTitle(), w.session().project_path(),
          w.session().modified(), w.session().analysis().get()};
}

QAction* find_action(MainWindow& w, const QString& text) {
  for (QAction* menu : w.menuBar()->actions()) {
    if (!menu->menu()) continue;
    for (QAction* a : menu->menu()->actions()) {
      if (a->text() == text) return a;
    }
  }
  return nullptr;
}

}  // namespace

class ReliabilityGuiTest : public QObject {
  Q_OBJECT

 private slots:
  void the_autosave_after_a_crash_is_offered_and_restores_the_edit() {
    QTemporaryDir dir;
    const QString project = copy_sample(dir);
    QProcess helper;
    helper.setProcessChannelMode(QProcess::ForwardedChannels);
    helper.start(QStringLiteral(HEADWAY_GUI_CRASH_HELPER), {project});
    QVERIFY(helper.waitForFinished(120000));
    QCOMPARE(helper.exitStatus(), QProcess::CrashExit);  // killed, not a clean exit
    QVERIFY(QFileInfo::exists(project + QStringLiteral(".autosave")));
    QCOMPARE(headway::read_project(project.toStdString()).plan->corridors.size(), std::size_t(4));  // never saved

    MainWindow w(true);  // interactive: it asks
    answer_next_dialog(QMessageBox::Yes);
    open_and_wait(w, project);
    QCOMPARE(corridor_count(w), std::size_t(3));  // the edit is back
  }

  void declining_the_autosave_opens_the_saved_project() {
    QTemporaryDir dir;
    const QString project = copy_sample(dir);
    {
      MainWindow w(false);
      open_and_wait(w, project);
      w.session().delete_corridor(0);
      w.session().autosave();
      w.session().wait_for_autosave();
    }
    MainWindow again(true);
    answer_next_dialog(QMessageBox::No);
    open_and_wait(again, project);
    QCOMPARE(corridor_count(again), std::size_t(4));
  }

  void a_save_to_a_read_only_folder_says_so_and_keeps_the_edit() {
    QTemporaryDir dir;
    const QString project = copy_sample(dir);
    headway::test::ReadOnlyFolder locked(dir.filePath(QStringLiteral("locked")).toStdString());
    if (!locked.lock()) QSKIP("cannot make a read-only folder here");
    MainWindow w(false);
    open_and_wait(w, project);
    w.session().delete_corridor(0);
    const QString target = QString::fromStdString(locked.path()) + QStringLiteral("/p.headway");
    QVERIFY(!w.save_to(target));
    QVERIFY2(w.log_panel()->toPlainText().contains(target + QStringLiteral(": cannot save")),
             qPrintable(w.log_panel()->toPlainText().right(300)));
    QVERIFY(w.session().modified());          // still unsaved
    QCOMPARE(corridor_count(w), std::size_t(3));  // the edit is kept
    QVERIFY(w.save_to(dir.filePath(QStringLiteral("elsewhere.headway"))));  // and can be saved elsewhere
    QCOMPARE(headway::read_project(dir.filePath(QStringLiteral("elsewhere.headway")).toStdString()).plan->corridors.size(),
             std::size_t(3));
  }

  void a_save_to_a_full_disk_says_so_and_keeps_the_edit() {
    QTemporaryDir dir;
    const QString project = copy_sample(dir);
    MainWindow w(false);
    open_and_wait(w, project);
    w.session().delete_corridor(0);
    const QByteArray saved_before = read_bytes(project);
    bool saved = true;
    {
      const FullDisk full(256);
      saved = w.save_to(project);
    }
    QVERIFY(!saved);
    QVERIFY2(w.log_panel()->toPlainText().contains(project + QStringLiteral(": cannot save")),
             qPrintable(w.log_panel()->toPlainText().right(300)));
    QVERIFY(w.session().modified());
    QCOMPARE(corridor_count(w), std::size_t(3));
    QCOMPARE(read_bytes(project), saved_before);  // the file on disk is the old one, whole
    QVERIFY(w.save_to(project));  // with room again, the same save works
    QCOMPARE(headway::read_project(project.toStdString()).plan->corridors.size(), std::size_t(3));
  }

  // The autosave is written on a thread of its own; when it cannot be written the window says so
  // (on the GUI thread) and the edit stays in memory.
  void an_autosave_on_a_full_disk_says_so_and_keeps_the_edit() {
    QTemporaryDir dir;
    const QString project = copy_sample(dir);
    MainWindow w(false);
    open_and_wait(w, project);
    w.session().delete_corridor(0);
    {
      const FullDisk full(256);
      w.session().autosave();
      w.session().wait_for_autosave();
    }
    QTRY_VERIFY2(w.log_panel()->toPlainText().contains(QStringLiteral("autosave failed")),
                 qPrintable(w.log_panel()->toPlainText().right(300)));
    QVERIFY(!QFileInfo::exists(project + QStringLiteral(".autosave")));  // no partial file left
    QVERIFY(w.session().modified());
    QCOMPARE(corridor_count(w), std::size_t(3));
    w.session().autosave();  // with room again
    w.session().wait_for_autosave();
    QCOMPARE(headway::read_project((project + QStringLiteral(".autosave")).toStdString()).plan->corridors.size(), std::size_t(3));
  }

  void a_malformed_project_plan_or_geojson_leaves_the_window_as_it_was() {
    QTemporaryDir dir;
    const QString project = copy_sample(dir);
    MainWindow w(false);
    open_and_wait(w, project);
    w.session().delete_corridor(0);  // an unsaved edit, which must survive too
    const WindowState before = state_of(w);
    auto write = [&](const char* name, const QByteArray& content) {
      QFile f(dir.filePath(QLatin1String(name)));
      f.open(QIODevice::WriteOnly);
      f.write(content);
      return f.fileName();
    };
    struct Bad {
      QString path;
      QString message;
    };
    const Bad projects[] = {
        {write("truncated.headway", R"({"format": "headway-project", "recording": {"path": "walk.txt"}, "plan": {)"),
         QStringLiteral("not valid JSON")},
        {write("not-a-project.headway", R"({"format": "headway-plan"})"), QStringLiteral("not a Headway project")},
        {write("bad-option.headway", R"({"format": "headway-project", "recording": {"path": "walk.txt"}, "methods": {"train_steps": 0}})"),
         QStringLiteral("train_steps")},
        {write("utf16.headway", QByteArray("\xFF\xFE{\0}\0", 6)), QStringLiteral("UTF-16")},
    };
    for (const Bad& b : projects) {
      w.open_path(b.path);
      QVERIFY2(w.log_panel()->toPlainText().contains(b.message), qPrintable(b.path + QStringLiteral(": ") + w.log_panel()->toPlainText().right(300)));
      QVERIFY2(state_of(w) == before, qPrintable(b.path));
    }
    const QString plan = write("bad-plan.json", R"({"format": "headway-plan", "corridors": [{"from_m": [0, 0], "to_m": [0, 0]}]})");
    QAction* open_plan = find_action(w, QStringLiteral("Open &plan…"));
    QVERIFY(open_plan);
    answer_next_dialog(QMessageBox::NoButton, plan);
    open_plan->trigger();
    QVERIFY2(w.log_panel()->toPlainText().contains(QStringLiteral("zero length")), qPrintable(w.log_panel()->toPlainText().right(300)));
    QVERIFY(state_of(w) == before);
    for (const QByteArray& geojson : {QByteArray(R"({"type": "FeatureCollection", "features": [)"),
                                      QByteArray(R"({"type": "LineString", "coordinates": [[500, 91], [0, 0]]})"),
                                      QByteArray(R"({"type": "FeatureCollection", "features": []})")}) {
      QVERIFY(!w.import_geojson(write("bad.geojson", geojson)));
      QVERIFY(state_of(w) == before);
    }
    QVERIFY(w.log_panel()->toPlainText().contains(QStringLiteral("bad.geojson")));
  }
};

QTEST_MAIN(ReliabilityGuiTest)
#include "test_reliability_gui.moc"
