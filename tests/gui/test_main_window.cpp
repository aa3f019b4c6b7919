// SPDX-License-Identifier: GPL-3.0-or-later
// The desktop application, driven as a user drives it (QTest, offscreen platform).
#include <QAction>
#include <QFile>
#include <QLineEdit>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QPlainTextEdit>
#include <QScopeGuard>
#include <QDockWidget>
#include <QSettings>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include "headway/widgets/corridor_table.hpp"
#include "headway/widgets/map_view.hpp"
#include "headway/widgets/metrics_table.hpp"
#include "headway/widgets/method_style.hpp"
#include "headway/widgets/parameter_panel.hpp"
#include "headway/widgets/pipeline_panel.hpp"
#include "headway/widgets/playback_bar.hpp"
#include "headway/widgets/walk_set_panel.hpp"
#include <QComboBox>
#include <QTableView>
#include <QTabWidget>
#include "headway/teaching/step_explanation.hpp"
#include <QTextBrowser>
#include "headway/base/angles.hpp"
#include "headway/pipeline/project.hpp"
#include "headway/metrics/walker_calibration.hpp"
#include "main_window.hpp"

using headway::gui::MainWindow;

namespace {
const QString kProject = QStringLiteral(HEADWAY_SOURCE_DIR "/sample_data/sessi-4th-floor/project.headway");

std::size_t corridor_count(MainWindow& w) {
  return w.session().project().plan ? w.session().project().plan->corridors.size() : 0;
}
double khd_mean(MainWindow& w) { return w.session().analysis()->khd.position_error_m->mean; }
double ghd_mean(MainWindow& w) { return w.session().analysis()->ghd.position_error_m->mean; }

// Waits for the analysis that follows an edit (debounced, computed off the GUI thread).
bool wait_for_analysis(MainWindow& w, int timeout_ms = 15000) {
  QSignalSpy spy(&w.session(), &headway::gui::Session::analysisReady);
  return spy.wait(timeout_ms);
}

QPoint pixel(headway::widgets::MapView* map, double x, double y) {
  return QPoint(static_cast<int>(std::lround(map->xAxis->coordToPixel(x))),
                static_cast<int>(std::lround(map->yAxis->coordToPixel(y))));
}

void open_sample(MainWindow& w) {
  w.resize(1400, 900);
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  w.open_path(kProject);
  QTRY_VERIFY_WITH_TIMEOUT(w.session().analysis() != nullptr, 20000);
  w.map()->replot(QCustomPlot::rpImmediateRefresh);
}
// Every view shows the same step: the playback, the map's walkers, every plot, the explanation.
void expect_one_step_everywhere(MainWindow& w, int step) {
  QCOMPARE(w.playback()->step(), step);
  QCOMPARE(w.map()->cursor_step(), step);
  for (auto* p : w.plots()) QCOMPARE(p->cursor_step(), step);
  QCOMPARE(w.pipeline()->shown_step(), step);
  QVERIFY2(w.pipeline()->text().contains(QStringLiteral("Step %1 of").arg(step + 1)), qPrintable(w.pipeline()->text().left(80)));
  const auto a = w.session().analysis();
  const auto marks = w.map()->walker_marks();
  QVERIFY(!marks.empty());
  for (const auto& m : marks) {  // each walker is at its method's position after that step
    bool found = false;
    for (headway::Method method : headway::kMethods) {
      const auto& t = a->result(method).track;
      if (m.name == headway::widgets::method_label(method)) {
        found = true;
        // between the position after the previous step and after this one (playback moves smoothly)
        const auto k = static_cast<std::size_t>(step);
        const double px = k == 0 ? a->pdr().start_x_m : t.x_m[k - 1], py = k == 0 ? a->pdr().start_y_m : t.y_m[k - 1];
        const double dx = t.x_m[k] - px, dy = t.y_m[k] - py, len2 = dx * dx + dy * dy;
        const double f = len2 > 0 ? ((m.x_m - px) * dx + (m.y_m - py) * dy) / len2 : 1.0;
        QVERIFY2(f > -1e-9 && f < 1.0 + 1e-9, qPrintable(QString::number(f)));
        QVERIFY(std::hypot(px + f * dx - m.x_m, py + f * dy - m.y_m) < 1e-9);
        QCOMPARE(m.trail_points, step + 2);  // the start and every step so far
        QCOMPARE(m.trail_tip_x_m, m.x_m);  // the trail ends at the walker
        QCOMPARE(m.trail_tip_y_m, m.y_m);
      }
    }
    QVERIFY2(found, qPrintable(m.name));
  }
}

const QString kLessons = QStringLiteral(HEADWAY_SOURCE_DIR "/sample_data/lessons");

// A manifest of the three sample walks, one group each; its path.
QString write_sample_manifest(const QTemporaryDir& dir) {
  const QString samples = QStringLiteral(HEADWAY_SOURCE_DIR "/sample_data");
  QFile manifest(dir.filePath(QStringLiteral("walks.csv")));
  if (!manifest.open(QIODevice::WriteOnly)) return {};
  manifest.write(QStringLiteral("recording,dataset,group,plan,directions_deg\n"
                                "%1/sessi-4th-floor/walk.txt,sim,4th,%1/sessi-4th-floor/plan.json,\n"
                                "%1/rectangle-3rd-floor/walk.txt,sim,3rd,,\"0 90 180 270\"\n"
                                "%1/b-to-c-5th-floor/walk.txt,sim,5th,%1/b-to-c-5th-floor/plan.json,\n")
                     .arg(samples)
                     .toUtf8());
  return manifest.fileName();
}

// The text of a cell of the Walks panel's table, as shown (sorted and filtered).
QString cell(const QAbstractItemModel* rows, int row, int column) { return rows->index(row, column).data().toString(); }
}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void opens_the_sample_project() {
    MainWindow w(false);
    open_sample(w);
    QCOMPARE(corridor_count(w), std::size_t(4));
    QCOMPARE(w.session().analysis()->pdr().steps.size(), std::size_t(314));
    QVERIFY(w.map()->plottableCount() > 5);
    QCOMPARE(w.corridor_table()->rowCount(), 4);
    QVERIFY(!w.session().modified());
  }

  // The recent files and the last folder are written off the GUI thread (SettingsWriter): the
  // menu shows the file at once, and the settings file has it once the window is gone.
  void an_opened_file_is_remembered_in_the_recent_files() {
    // A settings file of its own: the other GUI tests, run in parallel, open files too.
    const QString app_name = QCoreApplication::applicationName();
    QCoreApplication::setApplicationName(app_name + QStringLiteral("-recent-%1").arg(QCoreApplication::applicationPid()));
    const auto restore = qScopeGuard([&] {
      QFile::remove(QSettings().fileName());
      QCoreApplication::setApplicationName(app_name);
    });
    QSettings().remove(QStringLiteral("recent"));
    const QString project = QFileInfo(kProject).absoluteFilePath();
    {
      MainWindow w(false);
      open_sample(w);
      QMenu* recent = nullptr;
      for (QMenu* m : w.findChildren<QMenu*>()) {
        if (m->title() == QStringLiteral("Open &recent")) recent = m;
      }
      QVERIFY(recent != nullptr);
      QVERIFY(recent->isEnabled());
      QCOMPARE(recent->actions().front()->text(), project);
    }
    const QStringList saved = QSettings().value(QStringLiteral("recent")).toStringList();
    QVERIFY(!saved.isEmpty());
    QCOMPARE(saved.front(), project);
    QCOMPARE(QSettings().value(QStringLiteral("paths/last")).toString(), QFileInfo(kProject).absolutePath());
  }

  void draws_a_corridor_and_undoes_it() {
    MainWindow w(false);
    open_sample(w);
    const double ghd_before = ghd_mean(w);
    // A corridor along the walker's 97° heading on leg 2 (drawn from (50, −20) to (60, −21.2)).
    w.draw_action()->trigger();
    QVERIFY(w.map()->draw_mode());
    QTest::mousePress(w.map(), Qt::LeftButton, {}, pixel(w.map(), 50, -20));
    QTest::mouseMove(w.map(), pixel(w.map(), 55, -20.6));
    QTest::mouseRelease(w.map(), Qt::LeftButton, {}, pixel(w.map(), 60, -21.2));
    QCOMPARE(corridor_count(w), std::size_t(5));
    QVERIFY(wait_for_analysis(w));
    QVERIFY(ghd_mean(w) != ghd_before);  // GHD now snaps leg 2 to 97°
    w.draw_action()->trigger();
    w.undo_action()->trigger();
    QCOMPARE(corridor_count(w), std::size_t(4));
    QVERIFY(wait_for_analysis(w));
    QCOMPARE(ghd_mean(w), ghd_before);  // and back, exactly
    w.redo_action()->trigger();
    QCOMPARE(corridor_count(w), std::size_t(5));
    QVERIFY(w.session().modified());
  }

  void one_drag_is_one_undo_step() {
    MainWindow w(false);
    open_sample(w);
    const double khd_before = khd_mean(w);
    const auto& c = w.session().project().plan->corridors[1];  // leg 2, 90°
    const double x1 = c.x1_m, y1 = c.y1_m, x0 = c.x0_m;
    const int commands_before = w.session().undo_stack()->count();
    QTest::mousePress(w.map(), Qt::LeftButton, {}, pixel(w.map(), x1, y1));
    for (int k = 1; k <= 5; ++k) QTest::mouseMove(w.map(), pixel(w.map(), x1, y1 + 2.0 * k));
    QTest::mouseRelease(w.map(), Qt::LeftButton, {}, pixel(w.map(), x1, y1 + 10.0));
    QCOMPARE(w.session().undo_stack()->count(), commands_before + 1);
    const auto& moved = w.session().project().plan->corridors[1];
    // Leg 2's end is also leg 3's start: the junction moves as one, whichever end the mouse took.
    const auto& corridors = w.session().project().plan->corridors;
    QVERIFY(std::abs(moved.y1_m - (y1 + 10.0)) < 0.5);
    QCOMPARE(corridors[2].x0_m, moved.x1_m);
    QCOMPARE(corridors[2].y0_m, moved.y1_m);
    QVERIFY(moved.direction_deg() < 85.0);  // turned: leg 2 now points up and right
    QVERIFY(wait_for_analysis(w));
    QVERIFY(khd_mean(w) != khd_before);
    w.undo_action()->trigger();
    QCOMPARE(w.session().project().plan->corridors[1].x0_m, x0);
    QCOMPARE(w.session().project().plan->corridors[1].y1_m, y1);
    QCOMPARE(w.session().project().plan->corridors[2].y0_m, y1);
    QVERIFY(wait_for_analysis(w));
    QCOMPARE(khd_mean(w), khd_before);
  }

  void deletes_the_selected_corridor() {
    MainWindow w(false);
    open_sample(w);
    const auto& c = w.session().project().plan->corridors[3];  // leg 4, 270°
    QTest::mouseClick(w.map(), Qt::LeftButton, {}, pixel(w.map(), 0.5 * (c.x0_m + c.x1_m), 0.5 * (c.y0_m + c.y1_m)));
    QCOMPARE(w.map()->selected_corridor(), std::optional<int>(3));
    QTest::keyClick(w.map(), Qt::Key_Delete);
    QCOMPARE(corridor_count(w), std::size_t(3));
    QVERIFY(wait_for_analysis(w));
    w.undo_action()->trigger();
    QCOMPARE(corridor_count(w), std::size_t(4));
  }

  void a_parameter_change_recomputes_and_undoes() {
    MainWindow w(false);
    open_sample(w);
    const std::size_t segments = w.session().analysis()->methods->segments.size();
    w.parameters()->editor<QDoubleSpinBox>("methods.turn_threshold_deg")->setValue(60.0);  // turns of the walk stay under 60° a step
    QVERIFY(wait_for_analysis(w));
    QVERIFY(w.session().analysis()->methods->segments.size() < segments);
    QCOMPARE(w.session().project().methods.turn_threshold_deg, 60.0);
    w.undo_action()->trigger();
    QVERIFY(wait_for_analysis(w));
    QCOMPARE(w.session().analysis()->methods->segments.size(), segments);
    QCOMPARE(w.parameters()->editor<QDoubleSpinBox>("methods.turn_threshold_deg")->value(), 10.0);
  }

  void a_moved_recording_can_be_relocated() {
    QTemporaryDir dir;
    auto project = headway::read_project(kProject.toStdString());
    project.recording_path = "gone/walk.txt";  // the recording is not there any more
    const QString path = dir.filePath(QStringLiteral("moved.headway"));
    headway::write_project(path.toStdString(), project);
    MainWindow w(false);
    w.show();
    w.open_path(path);
    QTRY_VERIFY_WITH_TIMEOUT(w.log_panel()->toPlainText().contains(QStringLiteral("recording is not at")), 10000);
    QVERIFY(w.session().analysis() == nullptr);
    w.session().relocate_recording(QStringLiteral(HEADWAY_SOURCE_DIR "/sample_data/sessi-4th-floor/walk.txt"));
    QTRY_VERIFY_WITH_TIMEOUT(w.session().analysis() != nullptr, 20000);
    QCOMPARE(w.session().analysis()->pdr().steps.size(), std::size_t(314));
    QVERIFY(w.session().modified());  // the new place is saved with the project
  }

  void the_mouse_moves_one_cursor_through_every_plot() {
    MainWindow w(false);
    open_sample(w);
    auto* headings = w.plots().front();  // the visible tab
    // The views drawn from the finished analysis (a slow build, e.g. with sanitizers, is still
    // computing or drawing when the analysis first arrives).
    QTRY_VERIFY_WITH_TIMEOUT(!w.session().busy() && headings->xAxis->range().upper > 100.0, 30000);
    QTest::qWait(200);
    headings->replot(QCustomPlot::rpImmediateRefresh);
    const QPoint at(static_cast<int>(std::lround(headings->xAxis->coordToPixel(100.0))),
                    static_cast<int>(std::lround(headings->yAxis->coordToPixel(90.0))));
    QTest::mouseMove(headings, at);
    QTRY_COMPARE(headings->cursor_step(), 100);
    for (auto* p : w.plots()) QCOMPARE(p->cursor_step(), 100);  // the Kalman, δ, error and signal plots too
    QCOMPARE(w.map()->cursor_step(), 100);
  }

  void applies_a_walker_profile() {
    QTemporaryDir dir;
    headway::WalkerProfile p;
    p.step_k = 0.40;
    p.heading_offset_deg = -3.0;
    headway::write_profile(dir.filePath(QStringLiteral("walker.json")).toStdString(), p);
    MainWindow w(false);
    open_sample(w);
    const double distance = [&] {
      double d = 0;
      for (const auto& st : w.session().analysis()->pdr().steps) d += st.length_m;
      return d;
    }();
    w.parameters()->apply_walker_profile(dir.filePath(QStringLiteral("walker.json")).toStdString());
    QVERIFY(wait_for_analysis(w));
    QCOMPARE(w.session().project().pdr.step_k, 0.40);
    QCOMPARE(w.session().project().pdr.declination_deg, -3.0);
    double d2 = 0;
    for (const auto& st : w.session().analysis()->pdr().steps) d2 += st.length_m;
    QVERIFY(std::abs(d2 - distance * 0.40 / 0.45) < 1e-6 * distance);
  }

  void saves_and_reopens_the_project() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("edited.headway"));
    double khd = 0.0;
    {
      MainWindow w(false);
      open_sample(w);
      w.session().set_corridor_direction(1, 95.0);  // the table's edit
      QVERIFY(wait_for_analysis(w));
      khd = khd_mean(w);
      QVERIFY(w.save_to(path));
      QVERIFY(!w.session().modified());
    }
    MainWindow again(false);
    again.show();
    again.open_path(path);
    QTRY_VERIFY_WITH_TIMEOUT(again.session().analysis() != nullptr, 20000);
    QCOMPARE(corridor_count(again), std::size_t(4));
    QVERIFY(std::abs(again.session().project().plan->corridors[1].direction_deg() - 95.0) < 1e-6);
    QCOMPARE(khd_mean(again), khd);
    QVERIFY(!again.session().floor_image().isNull());  // the image path was rewritten relative to the new place
  }

  void rejects_a_malformed_recording_with_a_message() {
    QTemporaryDir dir;
    const QString bad = dir.filePath(QStringLiteral("bad.txt"));
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("ACCE;0.01;100;0;0;9.8;3\nACCE;0.02;100.02;oops;0;9.8;3\n");
    f.close();
    MainWindow w(false);
    w.show();
    w.open_path(bad);
    QTRY_VERIFY_WITH_TIMEOUT(w.log_panel()->toPlainText().contains(QStringLiteral("bad.txt:2: error")), 10000);
    QVERIFY(w.log_panel()->toPlainText().contains(QStringLiteral("not a number: 'oops'")));
    QVERIFY(w.session().analysis() == nullptr);
    // and the window still works: the sample opens
    w.open_path(kProject);
    QTRY_VERIFY_WITH_TIMEOUT(w.session().analysis() != nullptr, 20000);
  }

  void plan_tools_suggest_scale_move_and_turn() {
    MainWindow w(false);
    open_sample(w);
    // Suggestions from the plan's corridors (125°, 90°, 0°, 270°): the axes 125° and 0°/90°.
    const auto suggested = w.suggest_directions();
    QVERIFY(suggested.size() >= 2);
    bool has125 = false, has0 = false;
    for (const auto& d : suggested) {
      has125 |= std::abs(d.direction_deg - 125.0) < 0.5;
      has0 |= std::abs(d.direction_deg) < 0.5 || std::abs(d.direction_deg - 180.0) < 0.5;
    }
    QVERIFY(has125 && has0);
    const int commands = w.session().undo_stack()->count();
    w.accept_directions({125.0});
    QCOMPARE(w.session().undo_stack()->count(), commands + 1);
    QCOMPARE(w.session().project().plan->extra_directions_deg.size(), std::size_t(2));  // 125° and 305°

    // Two clicks on the map pick points (the mouse path), then the image is scaled by a distance.
    QSignalSpy picked(w.map(), &headway::widgets::MapView::pointsPicked);
    w.map()->pick_points(2);
    QTest::mouseClick(w.map(), Qt::LeftButton, {}, pixel(w.map(), 0, 0));
    QTest::mouseClick(w.map(), Qt::LeftButton, {}, pixel(w.map(), 50, 0));
    QCOMPARE(picked.count(), 1);
    const auto pts = picked.front().front().value<QVector<QPointF>>();
    QCOMPARE(pts.size(), 2);
    const double mpp = w.session().project().plan->image->metres_per_pixel;
    w.scale_floor_image(pts[0], pts[1], 2.0 * std::hypot(pts[1].x() - pts[0].x(), pts[1].y() - pts[0].y()));
    QVERIFY(std::abs(w.session().project().plan->image->metres_per_pixel - 2.0 * mpp) < 1e-9);

    // The origin by a click: corridors move with it.
    const double x0 = w.session().project().plan->corridors[0].x0_m;
    w.set_plan_origin(QPointF(10.0, 5.0));
    QVERIFY(std::abs(w.session().project().plan->corridors[0].x0_m - (x0 - 10.0)) < 1e-9);

    // The plan's north: headings are measured from the plan's up, so the PDR runs again.
    const double raw0 = w.session().analysis()->pdr().steps[20].heading_raw_deg;
    w.set_plan_north(30.0);
    QVERIFY(wait_for_analysis(w));
    QVERIFY(std::abs(headway::angle_diff(w.session().analysis()->pdr().steps[20].heading_raw_deg, raw0 - 30.0)) < 1e-9);
  }

  void imports_the_msilc_geojson_floor() {
    const QString data = QStringLiteral(HEADWAY_SHARED_DATA_DIR "/msilc2020-site1-f1");
    if (!QFileInfo::exists(data + QStringLiteral("/geojson_map.json"))) {
      if (qEnvironmentVariable("CI") == QLatin1String("true")) QFAIL("CI=true but the shared data is missing");
      QSKIP("shared recordings not found beside the checkout");
    }
    MainWindow w(false);
    w.show();
    w.open_path(data + QStringLiteral("/5dda0214c5b77e0006b17406.txt"));
    QTRY_VERIFY_WITH_TIMEOUT(w.session().analysis() != nullptr, 20000);
    QVERIFY(w.import_geojson(data + QStringLiteral("/geojson_map.json")));
    QVERIFY(w.session().project().plan->outlines.size() > 170);
    bool near11 = false;
    for (const auto& d : w.suggest_directions()) near11 |= std::abs(d.direction_deg - 11.4) < 2.0;
    QVERIFY(near11);
    QVERIFY(!w.import_geojson(data + QStringLiteral("/floor_info.json")));  // not a shape file: a message
    QVERIFY(w.log_panel()->toPlainText().contains(QStringLiteral("floor_info.json")));
  }

  void playback_steps_seeks_and_plays_every_view_together() {
    MainWindow w(false);
    open_sample(w);
    w.set_teaching(true);
    auto* bar = w.playback();
    QCOMPARE(bar->step(), 0);
    bar->step_forward();
    bar->step_forward();
    bar->step_forward();
    expect_one_step_everywhere(w, 3);
    bar->step_back();
    expect_one_step_everywhere(w, 2);
    for (const auto& m : w.map()->walker_marks()) {  // at a step's end, the walker is where the step ends
      for (headway::Method method : headway::kMethods) {
        if (m.name == headway::widgets::method_label(method)) QCOMPARE(m.x_m, w.session().analysis()->result(method).track.x_m[2]);
      }
    }
    const auto& steps = w.session().analysis()->pdr().steps;
    bar->seek(steps[150].t_s - 0.01);  // during step 150
    expect_one_step_everywhere(w, 150);
    bar->seek(steps[150].t_s - 0.2);  // elsewhere in the same step: the walkers and trail tips move
    expect_one_step_everywhere(w, 150);
    bar->set_speed(4.0);
    const double t = bar->time_s();
    bar->advance(1.0);  // one second of playing at ×4
    QCOMPARE(bar->time_s(), t + 4.0);
    QCOMPARE(bar->step(), headway::step_at_time(w.session().analysis()->pdr(), t + 4.0));
    expect_one_step_everywhere(w, bar->step());
    bar->rewind();
    expect_one_step_everywhere(w, 0);
    // The timer plays in real time: the walk moves on by itself.
    bar->set_speed(8.0);
    bar->play();
    QVERIFY(bar->playing());
    QTRY_VERIFY_WITH_TIMEOUT(bar->step() >= 5, 5000);
    bar->pause();
    QVERIFY(!bar->playing());
    expect_one_step_everywhere(w, bar->step());
  }

  void playback_keys_work_from_the_window() {
    MainWindow w(false);
    open_sample(w);
    w.set_teaching(true);
    w.map()->setFocus();
    QTest::keyClick(&w, Qt::Key_Period);
    QTest::keyClick(&w, Qt::Key_Period);
    QCOMPARE(w.playback()->step(), 2);
    QTest::keyClick(&w, Qt::Key_Comma);
    QCOMPARE(w.playback()->step(), 1);
    QTest::keyClick(&w, Qt::Key_Space);
    QVERIFY(w.playback()->playing());
    QTest::keyClick(&w, Qt::Key_Space);
    QVERIFY(!w.playback()->playing());
    QTest::keyClick(&w, Qt::Key_Home, Qt::ControlModifier);
    QCOMPARE(w.playback()->step(), 0);
  }

  void the_panel_explains_the_kalman_update_of_a_training_step() {
    MainWindow w(false);
    open_sample(w);
    w.set_teaching(true);
    const auto a = w.session().analysis();
    const auto& row = a->methods->kf_trace.at(3);  // the 4th update of the first fitted segment
    w.playback_to_step(static_cast<int>(row.step));
    expect_one_step_everywhere(w, static_cast<int>(row.step));
    const QString text = w.pipeline()->text();
    QVERIFY(text.contains(QStringLiteral("Kalman update")));
    QVERIFY(text.contains(QStringLiteral("eq. 14")));
    QVERIFY(text.contains(QStringLiteral("training step %1 of 10").arg(row.update)));
    QVERIFY(text.contains(QStringLiteral("diag P before")));
    // Past the training, the correction δ is explained instead.
    const auto& seg = a->methods->segments[row.segment];
    w.playback_to_step(static_cast<int>(seg.last_step));
    QVERIFY(!w.pipeline()->text().contains(QStringLiteral("Kalman update")));
    QVERIFY(w.pipeline()->text().contains(QStringLiteral("KHD's heading is ξ + δ")));
  }

  void a_parameter_change_during_playback_changes_what_is_shown() {
    MainWindow w(false);
    open_sample(w);
    w.set_teaching(true);
    w.playback_to_step(40);
    w.playback()->play();
    w.playback()->pause();
    const double t = w.playback()->time_s();
    const int step = w.playback()->step();
    QVERIFY(w.pipeline()->text().contains(QStringLiteral("0.450 ·")));
    const auto before = w.map()->walker_marks();
    w.parameters()->editor<QDoubleSpinBox>("pdr.step_k")->setValue(0.30);  // shorter steps: every walker falls behind
    QVERIFY(wait_for_analysis(w));
    QCOMPARE(w.playback()->time_s(), t);  // the playback stays where it was
    expect_one_step_everywhere(w, step);
    QVERIFY(w.pipeline()->text().contains(QStringLiteral("0.300 ·")));
    const auto after = w.map()->walker_marks();
    QCOMPARE(after.size(), before.size());
    for (std::size_t k = 0; k < after.size(); ++k) {
      QVERIFY(std::hypot(after[k].x_m - before[k].x_m, after[k].y_m - before[k].y_m) > 1.0);
    }
    // A narrower gate: the segment is no longer matched, the explanation says so.
    w.parameters()->editor<QDoubleSpinBox>("methods.gate_deg")->setValue(0.5);
    QVERIFY(wait_for_analysis(w));
    expect_one_step_everywhere(w, step);
    QVERIFY(w.pipeline()->text().contains(QStringLiteral("no corridor is close enough")));
  }

  void rkhd_options_change_rkhd_alone_and_are_saved() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("rkhd.headway"));
    MainWindow w(false);
    open_sample(w);
    const double rkhd = w.session().analysis()->rkhd.position_error_m->mean;
    const double khd = khd_mean(w);
    QVERIFY(w.parameters()->editor<QCheckBox>("rkhd.gyro_propagation")->isChecked());
    w.parameters()->editor<QCheckBox>("rkhd.gyro_propagation")->setChecked(false);  // RKHD on the compass alone
    QVERIFY(wait_for_analysis(w));
    QVERIFY(!w.session().project().robust.gyro_propagation);
    QVERIFY(w.session().analysis()->rkhd.position_error_m->mean != rkhd);
    QCOMPARE(khd_mean(w), khd);  // the paper's methods are untouched
    QVERIFY(w.save_to(path));
    QVERIFY(!headway::read_project(path.toStdString()).robust.gyro_propagation);
    w.undo_action()->trigger();
    QVERIFY(wait_for_analysis(w));
    QCOMPARE(w.session().analysis()->rkhd.position_error_m->mean, rkhd);
    QVERIFY(w.parameters()->editor<QCheckBox>("rkhd.gyro_propagation")->isChecked());
  }

  void the_stride_threshold_and_the_gyro_bias_are_parameters_saved_with_the_project() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("strides.headway"));
    MainWindow w(false);
    open_sample(w);
    const auto not_strides = [&w] {
      int n = 0;
      for (const auto& s : w.session().analysis()->pdr().steps) n += s.stride() ? 0 : 1;
      return n;
    };
    QCOMPARE(w.parameters()->editor<QDoubleSpinBox>("pdr.min_stride_amplitude_ratio")->value(), headway::kDefaultMinStrideAmplitudeRatio);
    w.parameters()->editor<QDoubleSpinBox>("pdr.min_stride_amplitude_ratio")->setValue(0.95);  // nearly every step below the median is no stride
    QVERIFY(wait_for_analysis(w));
    QVERIFY(not_strides() > 0);
    w.parameters()->editor<QDoubleSpinBox>("pdr.min_stride_amplitude_ratio")->setValue(0.0);  // every step a stride
    QVERIFY(wait_for_analysis(w));
    QCOMPARE(not_strides(), 0);
    QCOMPARE(w.session().project().pdr.min_stride_amplitude_ratio, 0.0);
    QVERIFY(w.parameters()->editor<QDoubleSpinBox>("rkhd.gyro_bias_prior_sd_dps")->value() > 0.0);
    w.parameters()->editor<QDoubleSpinBox>("rkhd.gyro_bias_prior_sd_dps")->setValue(0.0);  // no bias state
    QVERIFY(wait_for_analysis(w));
    for (double b : w.session().analysis()->robust->gyro_bias_dps) QCOMPARE(b, 0.0);
    // The step length model: Weinberg's walks the same steps by another length.
    QCOMPARE(w.parameters()->editor<QComboBox>("pdr.step_length_model")->currentData().toString(), QStringLiteral("excursion"));
    const double excursion_m = w.session().analysis()->pdr().steps[5].length_m;
    w.parameters()->editor<QComboBox>("pdr.step_length_model")->setCurrentIndex(w.parameters()->editor<QComboBox>("pdr.step_length_model")->findData(QStringLiteral("weinberg")));
    QVERIFY(wait_for_analysis(w));
    QCOMPARE(w.session().project().pdr.step_length_model, headway::StepLengthModel::weinberg);
    QVERIFY(w.session().analysis()->pdr().steps[5].length_m != excursion_m);
    QVERIFY(w.save_to(path));
    const headway::Project saved = headway::read_project(path.toStdString());
    QCOMPARE(saved.pdr.min_stride_amplitude_ratio, 0.0);
    QCOMPARE(saved.robust.gyro_bias_prior_sd_dps, 0.0);
    QCOMPARE(saved.pdr.step_length_model, headway::StepLengthModel::weinberg);
    w.undo_action()->trigger();  // the model
    QVERIFY(wait_for_analysis(w));
    QCOMPARE(w.parameters()->editor<QComboBox>("pdr.step_length_model")->currentData().toString(), QStringLiteral("excursion"));
    QCOMPARE(w.session().analysis()->pdr().steps[5].length_m, excursion_m);
    w.undo_action()->trigger();  // the gyro bias
    QVERIFY(wait_for_analysis(w));
    QVERIFY(w.parameters()->editor<QDoubleSpinBox>("rkhd.gyro_bias_prior_sd_dps")->value() > 0.0);
  }

  void rkhds_smoother_is_a_parameter_saved_with_the_project() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("rkhd.headway"));
    MainWindow w(false);
    open_sample(w);
    QVERIFY(w.parameters()->editor<QCheckBox>("rkhd.smoother")->isChecked());
    const std::vector<double> smoothed = w.session().analysis()->robust->heading_deg;
    w.parameters()->editor<QCheckBox>("rkhd.smoother")->setChecked(false);  // real time: each step from the steps before it
    QVERIFY(wait_for_analysis(w));
    QVERIFY(!w.session().project().robust.smoother);
    QVERIFY(w.session().analysis()->robust->heading_deg != smoothed);
    QVERIFY(w.save_to(path));
    QVERIFY(!headway::read_project(path.toStdString()).robust.smoother);
    w.undo_action()->trigger();
    QVERIFY(wait_for_analysis(w));
    QVERIFY(w.parameters()->editor<QCheckBox>("rkhd.smoother")->isChecked());
    QCOMPARE(w.session().analysis()->robust->heading_deg, smoothed);
  }

  // The stride ramp in the panel, saved, and explained at a step that walks part of its length.
  void the_stride_ramp_is_a_parameter_and_the_panel_explains_a_part_stride() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("ramp.headway"));
    MainWindow w(false);
    open_sample(w);
    QCOMPARE(w.parameters()->editor<QDoubleSpinBox>("pdr.stride_ramp")->value(), headway::kDefaultStrideRamp);
    w.parameters()->editor<QDoubleSpinBox>("pdr.min_stride_amplitude_ratio")->setValue(0.9);  // the threshold among the walk's strides: many on the ramp
    QVERIFY(wait_for_analysis(w));
    w.parameters()->editor<QDoubleSpinBox>("pdr.stride_ramp")->setValue(0.2);
    QVERIFY(wait_for_analysis(w));
    QCOMPARE(w.session().project().pdr.stride_ramp, 0.2);
    const auto& steps = w.session().analysis()->pdr().steps;
    int part = -1, none = -1;
    for (std::size_t i = 0; i < steps.size(); ++i) {
      if (steps[i].stride_weight > 0.05 && steps[i].stride_weight < 0.95 && part < 0) part = static_cast<int>(i);
      if (steps[i].stride_weight == 0.0 && steps[i].integrated && none < 0) none = static_cast<int>(i);
    }
    QVERIFY(part >= 0);
    QVERIFY(none >= 0);
    w.set_teaching(true);
    w.playback_to_step(part);
    QVERIFY2(w.pipeline()->text().contains(QStringLiteral("Perhaps a stride")), qPrintable(w.pipeline()->text().left(400)));
    QVERIFY(w.pipeline()->text().contains(QStringLiteral("%1 %").arg(std::lround(100.0 * steps[static_cast<std::size_t>(part)].stride_weight))));
    w.playback_to_step(none);
    QVERIFY(w.pipeline()->text().contains(QStringLiteral("No stride")));
    w.parameters()->editor<QDoubleSpinBox>("pdr.stride_ramp")->setValue(0.0);  // the hard threshold: every weight 0 or 1
    QVERIFY(wait_for_analysis(w));
    for (const auto& st : w.session().analysis()->pdr().steps) QVERIFY(st.stride_weight == 0.0 || st.stride_weight == 1.0);
    QVERIFY(w.save_to(path));
    QCOMPARE(headway::read_project(path.toStdString()).pdr.stride_ramp, 0.0);
    w.undo_action()->trigger();
    QVERIFY(wait_for_analysis(w));
    QCOMPARE(w.parameters()->editor<QDoubleSpinBox>("pdr.stride_ramp")->value(), 0.2);
  }

  // The period rule in the panel, saved, and explained at a hurried step.
  void the_least_stride_period_is_a_parameter_and_the_panel_explains_a_hurried_step() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("period.headway"));
    MainWindow w(false);
    open_sample(w);
    QCOMPARE(w.parameters()->editor<QDoubleSpinBox>("pdr.min_stride_period_ratio")->value(), headway::kDefaultMinStridePeriodRatio);
    w.parameters()->editor<QDoubleSpinBox>("pdr.min_stride_period_ratio")->setValue(0.95);  // among the walk's own strides: some are hurried
    QVERIFY(wait_for_analysis(w));
    QCOMPARE(w.session().project().pdr.min_stride_period_ratio, 0.95);
    const auto& steps = w.session().analysis()->pdr().steps;
    int hurried = -1;
    for (std::size_t i = 0; i < steps.size() && hurried < 0; ++i) {
      if (steps[i].hurried && steps[i].integrated) hurried = static_cast<int>(i);
    }
    QVERIFY(hurried >= 0);
    QCOMPARE(steps[static_cast<std::size_t>(hurried)].length_m, 0.0);
    w.set_teaching(true);
    w.playback_to_step(hurried);
    QVERIFY2(w.pipeline()->text().contains(QStringLiteral("feet hurried")), qPrintable(w.pipeline()->text().left(600)));
    w.parameters()->editor<QDoubleSpinBox>("pdr.min_stride_period_ratio")->setValue(0.0);  // off: no step is hurried
    QVERIFY(wait_for_analysis(w));
    for (const auto& st : w.session().analysis()->pdr().steps) QVERIFY(!st.hurried);
    QVERIFY(w.save_to(path));
    QCOMPARE(headway::read_project(path.toStdString()).pdr.min_stride_period_ratio, 0.0);
    w.undo_action()->trigger();
    QVERIFY(wait_for_analysis(w));
    QCOMPARE(w.parameters()->editor<QDoubleSpinBox>("pdr.min_stride_period_ratio")->value(), 0.95);
  }

  // The pause rule's two options in the panel, saved with the project, undone.
  void rkhds_pause_options_are_parameters_saved_with_the_project() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("pause.headway"));
    MainWindow w(false);
    open_sample(w);
    QCOMPARE(w.parameters()->editor<QDoubleSpinBox>("rkhd.pause_after_s")->value(), headway::RobustHeadingOptions{}.pause_after_s);
    QCOMPARE(w.parameters()->editor<QDoubleSpinBox>("rkhd.pause_sd_deg")->value(), headway::RobustHeadingOptions{}.pause_sd_deg);
    const std::vector<double> before = w.session().analysis()->robust->heading_deg;
    w.parameters()->editor<QDoubleSpinBox>("rkhd.pause_after_s")->setValue(0.2);  // every step interval is a pause now
    QVERIFY(wait_for_analysis(w));
    QCOMPARE(w.session().project().robust.pause_after_s, 0.2);
    w.parameters()->editor<QDoubleSpinBox>("rkhd.pause_sd_deg")->setValue(8.0);
    QVERIFY(wait_for_analysis(w));
    QCOMPARE(w.session().project().robust.pause_sd_deg, 8.0);
    QVERIFY(w.session().analysis()->robust->heading_deg != before);
    QVERIFY(w.save_to(path));
    const headway::Project saved = headway::read_project(path.toStdString());
    QCOMPARE(saved.robust.pause_after_s, 0.2);
    QCOMPARE(saved.robust.pause_sd_deg, 8.0);
    w.undo_action()->trigger();
    w.undo_action()->trigger();
    QVERIFY(wait_for_analysis(w));
    QCOMPARE(w.parameters()->editor<QDoubleSpinBox>("rkhd.pause_after_s")->value(), headway::RobustHeadingOptions{}.pause_after_s);
    QCOMPARE(w.session().analysis()->robust->heading_deg, before);
  }

  void a_walk_without_a_plan_takes_its_own_axes() {
    QTemporaryDir dir;  // the recording alone: no plan.json beside it
    QVERIFY(QFile::copy(QStringLiteral(HEADWAY_SOURCE_DIR "/sample_data/rectangle-3rd-floor/walk.txt"),
                        dir.filePath(QStringLiteral("walk.txt"))));
    MainWindow w(false);
    w.show();
    w.open_path(dir.filePath(QStringLiteral("walk.txt")));
    QTRY_VERIFY_WITH_TIMEOUT(w.session().analysis() != nullptr, 20000);
    QVERIFY(!w.session().analysis()->methods.has_value());  // no directions yet
    w.parameters()->directions()->setText(QStringLiteral("walk"));
    Q_EMIT w.parameters()->directions()->editingFinished();
    QVERIFY(wait_for_analysis(w));
    QVERIFY(w.session().project().directions_from_walk);
    QVERIFY(w.session().analysis()->methods.has_value());
    QCOMPARE(w.session().analysis()->directions_deg.size(), std::size_t(4));  // the rectangle's two axes
    w.undo_action()->trigger();
    QVERIFY(wait_for_analysis(w));
    QVERIFY(!w.session().analysis()->methods.has_value());
    QCOMPARE(w.parameters()->directions()->text(), QString());
  }

  void every_lesson_opens_with_its_text_and_methods() {
    const QStringList lessons = MainWindow::lesson_paths();
    QCOMPARE(lessons.size(), 4);
    for (const QString& path : lessons) {
      MainWindow w(false);
      w.resize(1400, 900);
      w.show();
      w.open_path(path);
      QTRY_VERIFY_WITH_TIMEOUT(w.session().analysis() != nullptr, 20000);
      const auto& lesson = w.session().project().lesson;
      QVERIFY2(lesson.has_value(), qPrintable(path));
      QVERIFY(w.teaching_action()->isChecked());
      QVERIFY(w.lesson_panel()->toPlainText().contains(QString::fromStdString(lesson->title)));
      for (headway::Method m : headway::kMethods) {
        const bool listed = std::find(lesson->methods_shown.begin(), lesson->methods_shown.end(), m) != lesson->methods_shown.end();
        QCOMPARE(w.method_shown(m), listed);
        QCOMPARE(w.metrics_table()->isColumnHidden(static_cast<int>(m)), !listed);  // the metrics follow
      }
      QVERIFY(w.session().analysis()->methods.has_value());
    }
  }

  void a_walk_set_evaluates_sorts_and_opens_a_walk() {
    QTemporaryDir dir;
    const QString manifest = write_sample_manifest(dir);
    MainWindow w(false);
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QSignalSpy evaluated(w.walk_set(), &headway::widgets::WalkSetPanel::evaluated);
    w.open_walk_set(manifest);
    QVERIFY(evaluated.wait(30000));
    QAbstractItemModel* rows = w.walk_set()->table()->model();
    QCOMPARE(rows->rowCount(), 3);
    const int khd_column = 4 + 3;  // dataset, group, walk, steps, then ohd, ghd, lhd, khd, rkhd
    for (int r = 0; r < 3; ++r) QVERIFY(cell(rows, r, khd_column).toDouble() > 0.0);
    w.walk_set()->table()->sortByColumn(khd_column, Qt::DescendingOrder);
    for (int r = 0; r + 1 < 3; ++r) QVERIFY(cell(rows, r, khd_column).toDouble() >= cell(rows, r + 1, khd_column).toDouble());
    // A malformed set leaves the panel as it was.
    QFile bad(dir.filePath(QStringLiteral("bad.csv")));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write("path,group\nx,y\n");
    bad.close();
    QSignalSpy failed(w.walk_set(), &headway::widgets::WalkSetPanel::openFailed);
    w.open_walk_set(bad.fileName());
    QVERIFY(failed.wait(10000));
    QVERIFY2(failed.front().front().toString().contains(QStringLiteral("bad.csv")), qPrintable(failed.front().front().toString()));
    QTRY_VERIFY(!w.walk_set()->busy());
    QCOMPARE(rows->rowCount(), 3);
    QCOMPARE(w.walk_set()->set_path(), manifest);
    // Double-clicking the rectangle's row opens it with the row's directions.
    int row = -1;
    for (int r = 0; r < 3; ++r) {
      if (rows->index(r, 2).data(Qt::ToolTipRole).toString().contains(QStringLiteral("rectangle-3rd-floor"))) row = r;
    }
    QVERIFY(row >= 0);
    QTableView* table = w.walk_set()->table();
    QTRY_VERIFY(table->isVisible());
    table->scrollTo(rows->index(row, 2));
    const QRect box = table->visualRect(rows->index(row, 2));
    QVERIFY2(table->viewport()->rect().contains(box.center()), qPrintable(QStringLiteral("%1 %2").arg(box.y()).arg(table->viewport()->height())));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, box.center());
    QTest::mouseDClick(table->viewport(), Qt::LeftButton, {}, box.center());
    QTRY_VERIFY2_WITH_TIMEOUT(w.session().analysis() != nullptr &&
                                 QString::fromStdString(w.session().project().recording_path).contains(QStringLiteral("rectangle-3rd-floor")) &&
                                 w.session().analysis()->methods.has_value(),
                             qPrintable(w.log_panel()->toPlainText().right(600)), 20000);
    QCOMPARE(w.session().project().directions_deg, std::optional<std::vector<double>>(std::vector<double>{0, 90, 180, 270}));
    // The set's report exports as evaluate writes it.
    w.walk_set()->export_report(dir.path());
    QVERIFY(QFileInfo::exists(dir.filePath(QStringLiteral("report.html"))));
    QVERIFY(QFileInfo::exists(dir.filePath(QStringLiteral("walks.csv"))));
    // The layout is saved with the Walks panel raised; the next window opens without it (it has no
    // set yet), the plots in its place.
    auto* walks = w.findChild<QDockWidget*>(QStringLiteral("walks"));
    QVERIFY(walks && walks->isVisible());
    QVERIFY(w.close());
    MainWindow next(false);
    next.resize(1400, 900);
    next.show();
    QVERIFY(QTest::qWaitForWindowExposed(&next));
    QVERIFY(!next.findChild<QDockWidget*>(QStringLiteral("walks"))->isVisible());
    QVERIFY(next.findChild<QDockWidget*>(QStringLiteral("plots"))->isVisible());
    QSettings().remove(QStringLiteral("window"));  // the next tests open the default layout
  }

  void the_walk_sets_mpf_is_scored_over_the_seeds_asked_for() {
    const QString data = QStringLiteral(HEADWAY_SHARED_DATA_DIR);
    const QString trace = data + QStringLiteral("/bench/msilc2020/site2-B1/5dd506b6d48f840006f1481a.txt");
    if (!QFileInfo::exists(trace)) {
      if (qEnvironmentVariable("CI") == QLatin1String("true")) QFAIL("CI=true but the shared data is missing");
      QSKIP("shared recordings not found beside the checkout");
    }
    QTemporaryDir dir;
    QFile manifest(dir.filePath(QStringLiteral("walks.csv")));
    QVERIFY(manifest.open(QIODevice::WriteOnly));
    manifest.write(QStringLiteral("recording,dataset,group,directions_deg\n%1,ms,b1,\"40 130 220 310\"\n").arg(trace).toUtf8());
    manifest.close();
    MainWindow w(false);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QSignalSpy evaluated(w.walk_set(), &headway::widgets::WalkSetPanel::evaluated);
    w.open_walk_set(manifest.fileName());
    QVERIFY(evaluated.wait(30000));
    const int mpf_column = 4 + 5;  // dataset, group, walk, steps, then ohd, ghd, lhd, khd, rkhd, mpf
    QAbstractItemModel* rows = w.walk_set()->table()->model();
    auto mpf_mean_m = [&w] { return w.walk_set()->result()->scores.front().front().mean_m(headway::Method::mpf); };
    const double one_seed = mpf_mean_m();
    const double rkhd = cell(rows, 0, mpf_column - 1).toDouble();
    QVERIFY(one_seed > 0.0);
    QCOMPARE(cell(rows, 0, mpf_column), QString::number(one_seed, 'f', 2));
    // Three seeds: the set is evaluated again, MPF's error moves (its mean over the runs, unrounded:
    // the seeds of a walk may agree to a centimetre), RKHD's does not.
    w.walk_set()->mpf_seeds()->setValue(3);
    QVERIFY(evaluated.wait(30000));
    QCOMPARE(w.walk_set()->result()->mpf_seeds, 3);
    QVERIFY(std::abs(mpf_mean_m() - one_seed) > 1e-6);
    QCOMPARE(cell(rows, 0, mpf_column), QString::number(mpf_mean_m(), 'f', 2));
    QCOMPARE(cell(rows, 0, mpf_column - 1).toDouble(), rkhd);
    QCOMPARE(w.walk_set()->result()->walks.size(), std::size_t{1});
    w.walk_set()->export_report(dir.path());
    QFile summary(dir.filePath(QStringLiteral("summary.md")));
    QVERIFY(summary.open(QIODevice::ReadOnly));
    QVERIFY(QString::fromUtf8(summary.readAll()).contains(QStringLiteral("over 3 runs")));
  }

  void autosaves_unsaved_changes() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("p.headway"));
    MainWindow w(false);
    open_sample(w);
    QVERIFY(w.save_to(path));
    w.session().delete_corridor(0);
    w.session().autosave();
    w.session().wait_for_autosave();
    QVERIFY(QFileInfo::exists(path + QStringLiteral(".autosave")));
    const auto restored = headway::read_project((path + QStringLiteral(".autosave")).toStdString());
    QCOMPARE(restored.plan->corridors.size(), std::size_t(3));
    QVERIFY(w.save_to(path));
    QVERIFY(!QFileInfo::exists(path + QStringLiteral(".autosave")));  // a clean save removes it
  }
};

QTEST_MAIN(MainWindowTest)
#include "test_main_window.moc"
