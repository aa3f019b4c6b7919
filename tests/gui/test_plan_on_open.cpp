// SPDX-License-Identifier: GPL-3.0-or-later
// Opening a recording as a dataset ships it: the plan found beside it is applied as one undoable
// step and named in the status line; with nothing beside it, the walk's own axes are proposed.
#include <QDir>
#include <algorithm>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include "headway/base/angles.hpp"
#include "headway/widgets/parameter_panel.hpp"
#include "headway/widgets/walk_set_panel.hpp"
#include "main_window.hpp"

using headway::gui::MainWindow;

namespace {
const QString kData = QStringLiteral(HEADWAY_SHARED_DATA_DIR);

bool have_shared_data() { return QFileInfo::exists(kData + QStringLiteral("/README.md")); }

#define REQUIRE_SHARED_DATA()                                                                              \
  if (!have_shared_data()) {                                                                               \
    if (qEnvironmentVariable("CI") == QLatin1String("true")) QFAIL("CI=true but the shared data is missing"); \
    QSKIP("shared recordings not found beside the checkout");                                              \
  }

QString status_line(MainWindow& w) {
  QString all;
  for (const QLabel* l : w.statusBar()->findChildren<QLabel*>()) all += l->text() + QLatin1Char('\n');
  return all;
}

// The plan's directions contain `axis` and its right angles, within 0.5°.
bool has_axes(const headway::Plan& p, double axis) {
  const auto d = headway::plan_directions_deg(p);
  if (d.size() != 4) return false;
  for (int k = 0; k < 4; ++k) {
    bool found = false;
    for (double v : d) found |= std::abs(headway::angle_diff(v, axis + 90.0 * k)) < 0.5;
    if (!found) return false;
  }
  return true;
}

void open_and_wait(MainWindow& w, const QString& path) {
  w.resize(1400, 900);
  w.show();
  w.open_path(path);
  QTRY_VERIFY_WITH_TIMEOUT(w.session().analysis() != nullptr && !w.session().busy(), 30000);
}
}  // namespace

class PlanOnOpenTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void a_bench_ms_trace_opens_with_its_floor_plan() {
    REQUIRE_SHARED_DATA();
    MainWindow w(false);
    open_and_wait(w, kData + QStringLiteral("/bench/msilc2020/site1-F1/5dd9e7c29191710006b57061.txt"));
    const auto& plan = w.session().project().plan;
    QVERIFY(plan.has_value());
    QVERIFY(plan->outlines.size() > 150);
    QVERIFY(plan->image.has_value());
    QVERIFY(!w.session().floor_image().isNull());
    QCOMPARE(w.session().floor_image().width(), 800);
    QVERIFY2(has_axes(*plan, 11.7), qPrintable(QString::number(plan->extra_directions_deg.front())));
    QVERIFY(w.session().analysis()->methods.has_value());
    QVERIFY(w.session().analysis()->khd.position_error_m.has_value());
    QVERIFY2(status_line(w).contains(QStringLiteral("MS ILC floor files")), qPrintable(status_line(w)));
    // One undoable step: undo leaves the raw walk, and proposes its own axes instead.
    QCOMPARE(w.session().undo_stack()->count(), 1);
    w.session().undo_stack()->undo();
    QTRY_VERIFY_WITH_TIMEOUT(!w.session().busy() && w.session().analysis() && !w.session().analysis()->methods, 20000);
    QVERIFY(!w.session().project().plan.has_value());
    QVERIFY(!status_line(w).contains(QStringLiteral("MS ILC floor files")));
    QVERIFY(status_line(w).contains(QStringLiteral("walk's own axes")));
    w.session().undo_stack()->redo();
    QTRY_VERIFY_WITH_TIMEOUT(!w.session().busy() && w.session().analysis() && w.session().analysis()->methods, 20000);
  }

  void the_datasets_own_layout_finds_the_floor_above_the_trace() {
    REQUIRE_SHARED_DATA();
    QTemporaryDir dir;
    const QString floor = dir.filePath(QStringLiteral("site2/B1"));
    QVERIFY(QDir().mkpath(floor + QStringLiteral("/path_data_files")));
    const QString src = kData + QStringLiteral("/bench/msilc2020/site2-B1/");
    for (const char* f : {"geojson_map.json", "floor_image.png", "floor_info.json"}) {
      QVERIFY(QFile::copy(src + QLatin1String(f), floor + QLatin1Char('/') + QLatin1String(f)));
    }
    const QString trace = floor + QStringLiteral("/path_data_files/5dd506b6d48f840006f1481a.txt");
    QVERIFY(QFile::copy(src + QStringLiteral("5dd506b6d48f840006f1481a.txt"), trace));
    MainWindow w(false);
    open_and_wait(w, trace);
    const auto& plan = w.session().project().plan;
    QVERIFY(plan.has_value() && plan->image.has_value());
    QVERIFY(QString::fromStdString(plan->image->path).startsWith(QFileInfo(floor).canonicalFilePath()) ||
            QString::fromStdString(plan->image->path).startsWith(floor));
    QVERIFY(!w.session().floor_image().isNull());
    QVERIFY(has_axes(*plan, 40.0));
    QVERIFY(status_line(w).contains(QStringLiteral("site2/B1")));
  }

  void opening_a_floor_folder_opens_its_traces_as_a_walk_set_with_the_floor() {
    REQUIRE_SHARED_DATA();
    QTemporaryDir dir;  // the dataset's own layout: SITE/FLOOR/{floor files, path_data_files/ID.txt}
    const QString floor = dir.filePath(QStringLiteral("site2/B1"));
    QVERIFY(QDir().mkpath(floor + QStringLiteral("/path_data_files")));
    const QString src = kData + QStringLiteral("/bench/msilc2020/site2-B1/");
    for (const char* f : {"geojson_map.json", "floor_image.png", "floor_info.json"}) {
      QVERIFY(QFile::copy(src + QLatin1String(f), floor + QLatin1Char('/') + QLatin1String(f)));
    }
    for (const char* id : {"5dd506b6d48f840006f1481a.txt", "5dd506b750e04e0006f56297.txt"}) {
      QVERIFY(QFile::copy(src + QLatin1String(id), floor + QStringLiteral("/path_data_files/") + QLatin1String(id)));
    }
    MainWindow w(false);
    w.resize(1400, 900);
    w.show();
    w.open_path(floor);
    QTRY_COMPARE(w.walk_set()->walks().size(), std::size_t(2));  // found off the GUI thread
    QTRY_VERIFY_WITH_TIMEOUT(!w.walk_set()->busy() && w.walk_set()->result().has_value(), 60000);
    const auto& scores = w.walk_set()->result()->scores.front();
    for (const auto& s : scores) {
      QVERIFY2(s.ok, s.error.c_str());
      QVERIFY(s.has_methods);  // the floor beside the traces gave them corridors
      QVERIFY2(QString::fromStdString(s.plan_source).contains(QStringLiteral("MS ILC floor files")), s.plan_source.c_str());
    }
  }

  void an_ipin_cal_sets_the_plans_north() {
    REQUIRE_SHARED_DATA();
    MainWindow w(false);
    open_and_wait(w, kData + QStringLiteral("/ipin2023-t3/IPIN2023_T3_TrainingTrial22_repetition01.txt"));
    const auto& plan = w.session().project().plan;
    QVERIFY(plan.has_value());
    QCOMPARE(plan->up_azimuth_deg, 339.264);
    QVERIFY(has_axes(*plan, 0.0));
    QVERIFY(w.session().analysis()->methods.has_value());
    QCOMPARE(w.session().analysis()->up_azimuth_deg, 339.264);
    QVERIFY(status_line(w).contains(QStringLiteral("calib_mapa_Nuremberg.cal")));
  }

  void nothing_beside_a_recording_proposes_the_walks_axes_applied_by_one_click() {
    QTemporaryDir dir;
    QVERIFY(QFile::copy(QStringLiteral(HEADWAY_SOURCE_DIR "/sample_data/rectangle-3rd-floor/walk.txt"),
                        dir.filePath(QStringLiteral("walk.txt"))));
    MainWindow w(false);
    open_and_wait(w, dir.filePath(QStringLiteral("walk.txt")));
    QVERIFY(!w.session().project().plan.has_value());
    QVERIFY(!w.session().analysis()->methods.has_value());
    QCOMPARE(w.session().undo_stack()->count(), 0);
    QCOMPARE(w.session().proposed_directions().size(), std::size_t(4));  // the rectangle's two axes
    QVERIFY(status_line(w).contains(QStringLiteral("walk's own axes")));
    QVERIFY(w.parameters()->directions()->placeholderText().contains(QStringLiteral("proposed")));
    QVERIFY(w.parameters()->use_walk_axes()->isVisibleTo(w.parameters()));
    auto proposed = w.session().proposed_directions();
    QTest::mouseClick(w.parameters()->use_walk_axes(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!w.session().busy() && w.session().analysis()->methods.has_value(), 20000);
    QVERIFY(w.session().project().directions_from_walk);
    auto used = w.session().analysis()->directions_deg;
    std::sort(proposed.begin(), proposed.end());
    std::sort(used.begin(), used.end());
    QCOMPARE(used, proposed);  // what was proposed is what runs
    QVERIFY(!w.parameters()->use_walk_axes()->isVisibleTo(w.parameters()));
    QVERIFY(!status_line(w).contains(QStringLiteral("walk's own axes")));
  }
};

QTEST_MAIN(PlanOnOpenTest)
#include "test_plan_on_open.moc"
