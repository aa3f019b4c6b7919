// SPDX-License-Identifier: GPL-3.0-or-later
// The desktop application on a long log: an hour of IPIN trial 22 repeated opens with
// the window responsive throughout (the event loop never stalls), the status bar's bar shows the
// reader's progress, Cancel stops the load and leaves the window usable, and a corridor edit on the
// hour recomputes within its budget; in teaching mode the map draws its trails decimated.
#include <QElapsedTimer>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <algorithm>
#include <fstream>

#include "event_loop_stall_meter.hpp"
#include "headway/io/text_scan.hpp"
#include "headway/widgets/map_view.hpp"
#include "main_window.hpp"
#include "sanitized_build.hpp"
#include "synthetic_logs.hpp"

using headway::gui::MainWindow;

namespace {
const QString kData = QStringLiteral(HEADWAY_SHARED_DATA_DIR);
const QString kTrial = kData + QStringLiteral("/ipin2023-t3/IPIN2023_T3_TrainingTrial22_repetition01.txt");

constexpr bool kSanitized = headway::test::kSanitizedBuild;  // the timing budgets are not checked there

#define REQUIRE_SHARED_DATA()                                                                              \
  if (!QFileInfo::exists(kTrial)) {                                                                        \
    if (qEnvironmentVariable("CI") == QLatin1String("true")) QFAIL("CI=true but the shared data is missing"); \
    QSKIP("shared recordings not found beside the checkout");                                              \
  }

using StallMeter = headway::bench::EventLoopStallMeter;
}  // namespace

class LongLogGuiTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString hour_;

 private Q_SLOTS:
  void initTestCase() {
    if (!QFileInfo::exists(kTrial)) return;
    // HEADWAY_LONG_LOG_HOURS=10 measures the ten-hour log the same way (docs/speed.md); CI runs one hour.
    const double hours = qEnvironmentVariableIsSet("HEADWAY_LONG_LOG_HOURS") ? qEnvironmentVariable("HEADWAY_LONG_LOG_HOURS").toDouble() : 1.0;
    hour_ = dir_.filePath(QStringLiteral("trial22-long.txt"));
    std::ofstream(hour_.toStdString(), std::ios::binary)
        << headway::bench::repeated_ipin_log(headway::read_text_file(kTrial.toStdString()), 3600.0 * std::max(hours, 0.1));
  }

  void an_hour_opens_with_progress_and_the_window_responsive() {
    REQUIRE_SHARED_DATA();
    MainWindow w(false);
    w.resize(1440, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QList<int> progress;
    connect(&w.session(), &headway::gui::Session::loadProgress, this, [&](int p) { progress << p; });
    QSignalSpy ready(&w.session(), &headway::gui::Session::analysisReady);
    QElapsedTimer clock;
    clock.start();
    StallMeter stalls;
    w.open_path(hour_);
    const qint64 returned_ms = clock.elapsed();  // the reading runs in the background
    QVERIFY(ready.wait(120000));
    const qint64 opened_ms = clock.elapsed();
    QTest::qWait(200);  // the views drawn after the analysis arrived
    const qint64 longest_ms = stalls.longest_ms();
    qInfo("the log (%lld MB): open returned in %lld ms, opened in %lld ms, the longest stall of the event loop %lld ms (from %lld ms), %lld progress reports",
          QFileInfo(hour_).size() / 1000000, returned_ms, opened_ms, longest_ms, stalls.longest_at_ms(),
          static_cast<long long>(progress.size()));
    QVERIFY(w.session().analysis()->pdr().steps.size() > 3000);
    // The reader reports every 4 MB: more than ten steps, rising, below 100 until it is done.
    QList<int> read;
    for (int p : progress) {
      if (p >= 0) read << p;
    }
    QVERIFY2(read.size() >= 10, qPrintable(QString::number(read.size())));
    QVERIFY(std::is_sorted(read.begin(), read.end()));
    QVERIFY(read.front() < 50);
    if (!kSanitized) QVERIFY2(longest_ms < 250, qPrintable(QString::number(longest_ms)));
  }

  void a_corridor_edit_on_the_hour_recomputes_within_its_budget() {
    REQUIRE_SHARED_DATA();
    MainWindow w(false);
    w.show();
    w.open_path(hour_);
    QTRY_VERIFY_WITH_TIMEOUT(w.session().analysis() != nullptr && !w.session().busy(), 120000);
    auto set_directions = [&w](const std::vector<double>& d) {  // as the parameter panel types them
      const headway::Project& p = w.session().project();
      w.session().set_parameters(p, d);
    };
    set_directions({339.264, 69.264, 159.264, 249.264});
    QTRY_VERIFY_WITH_TIMEOUT(!w.session().busy(), 60000);
    const auto before = w.session().analysis();
    QSignalSpy ready(&w.session(), &headway::gui::Session::analysisReady);
    QElapsedTimer clock;
    clock.start();
    set_directions({340.264, 70.264, 160.264, 250.264});
    QVERIFY(ready.wait(60000));
    const qint64 ms = clock.elapsed();
    qInfo("a direction edit on the log: the new analysis in %lld ms (the debounce included)", ms);
    QVERIFY(w.session().analysis() != before);
    QVERIFY(w.session().analysis()->methods.has_value());
    QCOMPARE(w.session().analysis()->pdr_data, before->pdr_data);  // the PDR reused, not rerun
    // The budget: 50 ms per ~6 minutes of walk scaled to the length, at most 0.5 s for ten
    // hours; an hour's recomputation plus the edit's debounce stays well inside it.
    if (!kSanitized) QVERIFY2(ms < 500, qPrintable(QString::number(ms)));
  }

  // Playback on the hour: each trail covers every step so far but draws the few points the screen
  // can tell apart, grows by the frame's steps, and a step back cuts it to what it was.
  void teaching_on_the_hour_draws_the_trails_decimated() {
    REQUIRE_SHARED_DATA();
    MainWindow w(false);
    w.resize(1440, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.open_path(hour_);
    QTRY_VERIFY_WITH_TIMEOUT(w.session().analysis() != nullptr && !w.session().busy(), 120000);
    const headway::Project& p = w.session().project();
    w.session().set_parameters(p, std::vector<double>{339.264, 69.264, 159.264, 249.264});
    QTRY_VERIFY_WITH_TIMEOUT(w.session().analysis()->methods.has_value() && !w.session().busy(), 60000);
    w.set_teaching(true);
    const int half = static_cast<int>(w.session().analysis()->pdr().steps.size()) / 2;
    auto marks_at = [&w](int step) {
      w.playback_to_step(step);
      w.map()->replot(QCustomPlot::rpImmediateRefresh);
      return w.map()->walker_marks();
    };
    const auto at_half = marks_at(half);
    QVERIFY(at_half.size() >= 5);  // the methods that run without a plan
    for (const auto& m : at_half) {
      QCOMPARE(m.trail_points, half + 2);  // the start, every step so far, the walker
      QCOMPARE(m.trail_tip_x_m, m.x_m);
      QVERIFY2(m.trail_points_drawn >= 3 && m.trail_points_drawn < m.trail_points / 4,
               qPrintable(QStringLiteral("%1: %2 of %3").arg(m.name).arg(m.trail_points_drawn).arg(m.trail_points)));
    }
    for (int k = 1; k <= 30; ++k) marks_at(half + k);  // thirty frames on
    const auto later = marks_at(half + 30);
    for (std::size_t k = 0; k < later.size(); ++k) {
      QCOMPARE(later[k].trail_points, half + 32);
      QVERIFY(later[k].trail_points_drawn >= at_half[k].trail_points_drawn);
      QVERIFY(later[k].trail_points_drawn <= at_half[k].trail_points_drawn + 31);
    }
    const auto back = marks_at(half);  // and back
    for (std::size_t k = 0; k < back.size(); ++k) {
      QCOMPARE(back[k].trail_points, at_half[k].trail_points);
      QCOMPARE(back[k].trail_points_drawn, at_half[k].trail_points_drawn);
      QCOMPARE(back[k].x_m, at_half[k].x_m);
    }
  }

  void cancel_stops_the_load_and_leaves_the_window_usable() {
    REQUIRE_SHARED_DATA();
    MainWindow w(false);
    w.show();
    bool reading = false;
    connect(&w.session(), &headway::gui::Session::loadProgress, this, [&](int p) { reading |= p > 0; });
    QSignalSpy ready(&w.session(), &headway::gui::Session::analysisReady);
    w.open_path(hour_);
    QTRY_VERIFY_WITH_TIMEOUT(reading || !ready.isEmpty(), 60000);
    if (!ready.isEmpty()) QSKIP("the hour was read before Cancel could be pressed");
    w.session().cancel();
    QVERIFY(!w.session().busy());
    QTest::qWait(kSanitized ? 3000 : 1000);
    QVERIFY(ready.isEmpty());                 // the cancelled load's result is never shown
    QVERIFY(w.session().analysis() == nullptr);
    w.open_path(kTrial);                      // and the window goes on working
    QVERIFY(ready.wait(60000));
    QVERIFY(w.session().analysis()->pdr().steps.size() > 100);
  }
};

QTEST_MAIN(LongLogGuiTest)
#include "test_long_log_gui.moc"
