// SPDX-License-Identifier: GPL-3.0-or-later
// MPF in the desktop application: the MS ILC trace opened with its floor shows MPF, the
// parameter panel's MPF options recompute (undoably), and the teaching mode draws the particle
// cloud of the cursor's step and explains what the filter did there.
#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QSpinBox>
#include <QUndoStack>
#include <QtTest>

#include "headway/widgets/map_view.hpp"
#include "headway/widgets/metrics_table.hpp"
#include "headway/widgets/method_style.hpp"
#include "headway/widgets/parameter_panel.hpp"
#include "headway/widgets/particle_replay.hpp"
#include "headway/widgets/pipeline_panel.hpp"
#include "headway/widgets/playback_bar.hpp"
#include "main_window.hpp"
#include "sanitized_build.hpp"

using headway::Method;
using headway::gui::MainWindow;

namespace {
const QString kTrace = QStringLiteral(HEADWAY_SHARED_DATA_DIR "/msilc2020-site1-f1/5dda0214c5b77e0006b17406.txt");

#define REQUIRE_SHARED_DATA()                                                                              \
  if (!QFileInfo::exists(kTrace)) {                                                                        \
    if (qEnvironmentVariable("CI") == QLatin1String("true")) QFAIL("CI=true but the shared data is missing"); \
    QSKIP("shared recordings not found beside the checkout");                                              \
  }

void open_trace(MainWindow& w) {
  w.resize(1440, 900);
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  w.open_path(kTrace);
  QTRY_VERIFY_WITH_TIMEOUT(w.session().analysis() != nullptr && !w.session().busy(), 60000);
  QVERIFY(w.session().analysis()->has(Method::mpf));
}

bool wait_for_analysis(MainWindow& w, int timeout_ms = 60000) {
  QSignalSpy spy(&w.session(), &headway::gui::Session::analysisReady);
  return spy.wait(timeout_ms);
}

// The first step (from `from` on) that passes `test`; -1 when none.
template <class Test>
int find_step(const headway::Analysis& a, std::size_t from, Test test) {
  const auto& steps = a.map_matching->steps;
  for (std::size_t k = from; k < steps.size(); ++k) {
    if (a.pdr().steps[k].integrated && test(steps[k])) return static_cast<int>(k);
  }
  return -1;
}

int live(const headway::MapMatchingFilter& f) {
  int n = 0;
  for (const auto& p : f.particles()) n += p.weight > 0.0 ? 1 : 0;
  return n;
}
}  // namespace

class MpfGuiTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void the_ms_trace_shows_mpf_on_the_map_and_in_the_metrics() {
    REQUIRE_SHARED_DATA();
    MainWindow w(false);
    open_trace(w);
    bool curve = false;
    for (int k = 0; k < w.map()->plottableCount(); ++k) {
      curve |= w.map()->plottable(k)->name() == headway::widgets::method_label(Method::mpf);
    }
    QVERIFY(curve);
    const int column = static_cast<int>(Method::mpf);
    QVERIFY(!w.metrics_table()->isColumnHidden(column));
    QCOMPARE(w.metrics_table()->horizontalHeaderItem(column)->text(), QStringLiteral("MPF"));
    QVERIFY(!w.metrics_table()->item(1, column)->text().isEmpty());
  }

  void the_view_zooms_to_the_walk_and_back_to_the_whole_plan() {
    REQUIRE_SHARED_DATA();
    MainWindow w(false);
    w.resize(1400, 900);
    w.show();
    open_trace(w);
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const auto a = w.session().analysis();
    const double whole = w.map()->xAxis->range().size();
    w.zoom_walk_action()->trigger();
    const QCPRange xr = w.map()->xAxis->range(), yr = w.map()->yAxis->range();
    QVERIFY2(xr.size() < 0.7 * whole, qPrintable(QStringLiteral("%1 of %2 m").arg(xr.size()).arg(whole)));
    for (std::size_t i = 0; i < a->rkhd.track.x_m.size(); ++i) {  // every walker's path in view
      QVERIFY(xr.contains(a->rkhd.track.x_m[i]) && yr.contains(a->rkhd.track.y_m[i]));
    }
    w.zoom_all_action()->trigger();
    QCOMPARE(w.map()->xAxis->range().size(), whole);
  }

  void the_mpf_particle_count_recomputes_and_undoes() {
    REQUIRE_SHARED_DATA();
    MainWindow w(false);
    open_trace(w);
    QCOMPARE(w.parameters()->editor<QSpinBox>("mpf.particles")->value(), 1000);
    const int undo_steps = w.session().undo_stack()->count();
    w.parameters()->editor<QSpinBox>("mpf.particles")->setValue(300);
    QVERIFY(wait_for_analysis(w));
    auto a = w.session().analysis();
    QCOMPARE(a->mpf_options.filter.particle_count, std::size_t(300));
    QCOMPARE(a->map_matching->steps.front().alive_before, 300u);
    QCOMPARE(w.session().project().mpf.filter.particle_count, std::size_t(300));
    QCOMPARE(w.session().undo_stack()->count(), undo_steps + 1);
    // The other MPF options go through the panel as well.
    w.parameters()->editor<QComboBox>("mpf.heading_source")->setCurrentIndex(w.parameters()->editor<QComboBox>("mpf.heading_source")->findData(QStringLiteral("ghd")));
    QVERIFY(wait_for_analysis(w));
    QCOMPARE(w.session().analysis()->mpf_options.heading_source, Method::ghd);
    // The track reported: the mean by default; the filtered one is the forward estimate itself.
    QCOMPARE(w.parameters()->editor<QComboBox>("mpf.track")->currentData().toString(), QStringLiteral("mean"));
    w.parameters()->editor<QComboBox>("mpf.track")->setCurrentIndex(w.parameters()->editor<QComboBox>("mpf.track")->findData(QStringLiteral("filtered")));
    QVERIFY(wait_for_analysis(w));
    a = w.session().analysis();
    QVERIFY(!a->mpf_options.filter.smoother);
    QCOMPARE(a->mpf.track.x_m, a->map_matching->filtered_x_m);
    QCOMPARE(w.session().project().mpf.filter.smoother, false);
    w.parameters()->editor<QDoubleSpinBox>("mpf.length_scale_mean")->setValue(1.1);
    QVERIFY(wait_for_analysis(w));
    QCOMPARE(w.session().analysis()->mpf_options.filter.length_scale_mean, 1.1);
    QCOMPARE(w.parameters()->editor<QComboBox>("mpf.alternative_source")->currentData().toString(), QStringLiteral("ohd"));
    w.parameters()->editor<QComboBox>("mpf.alternative_source")->setCurrentIndex(w.parameters()->editor<QComboBox>("mpf.alternative_source")->findData(QStringLiteral("none")));
    QVERIFY(wait_for_analysis(w));
    QVERIFY(!w.session().analysis()->mpf_options.alternative_source);
    QVERIFY(w.session().analysis()->mpf_inputs().alternative_heading_deg.empty());
    for (int k = 0; k < 5; ++k) {
      w.undo_action()->trigger();
      QVERIFY(wait_for_analysis(w));
    }
    a = w.session().analysis();
    QCOMPARE(w.parameters()->editor<QComboBox>("mpf.track")->currentData().toString(), QStringLiteral("mean"));
    QCOMPARE(a->mpf_options.filter.length_scale_mean, 1.0);
    QCOMPARE(a->mpf_options.alternative_source, std::optional<Method>(Method::ohd));
    QCOMPARE(a->mpf_options.filter.particle_count, std::size_t(1000));
    QCOMPARE(a->mpf_options.heading_source, Method::rkhd);
    QCOMPARE(w.parameters()->editor<QSpinBox>("mpf.particles")->value(), 1000);
    // Off: MPF does not run, its column goes.
    w.parameters()->editor<QCheckBox>("mpf.enabled")->setChecked(false);
    QVERIFY(wait_for_analysis(w));
    QVERIFY(!w.session().analysis()->has(Method::mpf));
    QVERIFY(w.metrics_table()->isColumnHidden(static_cast<int>(Method::mpf)));
  }

  void the_replay_reproduces_the_analysis_step_by_step() {
    REQUIRE_SHARED_DATA();
    MainWindow w(false);
    open_trace(w);
    const auto a = w.session().analysis();
    headway::widgets::ParticleReplay replay;
    replay.reset(*a);
    QCOMPARE(replay.step_count(), a->map_matching->steps.size());
    for (std::size_t k = 0; k < replay.step_count(); ++k) {
      QVERIFY(replay.seek(k) != nullptr);
      const auto& got = replay.step_info();
      const auto& want = a->map_matching->steps[k];
      QCOMPARE(got.alive_before, want.alive_before);
      QCOMPARE(got.died, want.died);
      QCOMPARE(got.alive_after, want.alive_after);
      QCOMPARE(got.resampled, want.resampled);
      QCOMPARE(got.recovery, want.recovery);
      QCOMPARE(got.ess, want.ess);
    }
    QCOMPARE(replay.steps_advanced(), replay.step_count());  // forward: one advance a step
    // Back: from a checkpoint, not from the start, and the same filter.
    const std::size_t back = replay.step_count() / 2;
    const std::size_t before = replay.steps_advanced();
    replay.seek(back);
    QVERIFY(replay.steps_advanced() - before <= headway::widgets::ParticleReplay::kCheckpointEvery);
    QCOMPARE(replay.step_info().alive_after, a->map_matching->steps[back].alive_after);
    QCOMPARE(replay.step_info().ess, a->map_matching->steps[back].ess);
  }

  void teaching_mode_draws_the_particle_cloud_of_the_step() {
    REQUIRE_SHARED_DATA();
    MainWindow w(false);
    open_trace(w);
    const auto a = w.session().analysis();
    QVERIFY(w.particles_action()->isChecked());
    QCOMPARE(w.map()->cloud_shown().step, -1);  // only in teaching mode
    w.set_teaching(true);
    // A step where a wall killed some particles and the cloud was not resampled: its live particles
    // are the ones that survived the step.
    const int k = find_step(*a, 50, [](const headway::MapMatchingStepInfo& s) {
      return s.died > 0 && !s.resampled && s.recovery == 0;
    });
    QVERIFY(k >= 0);
    w.playback_to_step(k);
    QCOMPARE(w.map()->cursor_step(), k);
    auto shown = w.map()->cloud_shown();
    const auto& info = a->map_matching->steps[static_cast<std::size_t>(k)];
    QCOMPARE(shown.step, k);
    QCOMPARE(shown.live_points, static_cast<int>(info.alive_after));
    QCOMPARE(shown.killed_moves, static_cast<int>(info.died));
    QVERIFY2(shown.caption.contains(QStringLiteral("%1 died at a wall").arg(info.died)), qPrintable(shown.caption));
    {  // MPF's walker (the smoothed track: a weighted mean of that step's particles that have
       // descendants at the end) stands within the step's cloud
      headway::widgets::ParticleReplay own;
      own.reset(*a);
      const auto* f = own.seek(static_cast<std::size_t>(k));
      double lo_x = INFINITY, hi_x = -INFINITY, lo_y = INFINITY, hi_y = -INFINITY;
      for (const auto& p : f->particles()) {
        if (!(p.weight > 0.0)) continue;
        lo_x = std::min(lo_x, p.x_m), hi_x = std::max(hi_x, p.x_m);
        lo_y = std::min(lo_y, p.y_m), hi_y = std::max(hi_y, p.y_m);
      }
      const double x = a->mpf.track.x_m[k], y = a->mpf.track.y_m[k];
      QVERIFY2(x >= lo_x - 1e-3 && x <= hi_x + 1e-3 && y >= lo_y - 1e-3 && y <= hi_y + 1e-3,
               qPrintable(QStringLiteral("%1, %2 outside [%3, %4] x [%5, %6]").arg(x).arg(y).arg(lo_x).arg(hi_x).arg(lo_y).arg(hi_y)));
    }
    // The explanation has the step's numbers.
    const QString text = w.pipeline()->text();
    QVERIFY(text.contains(QStringLiteral("MPF (Headway's map-matched particle filter, not in the paper)")));
    QVERIFY2(text.contains(QStringLiteral("Entered the step: %1; died at a wall: %2; alive after it: %3 of 1000")
                               .arg(info.alive_before).arg(info.died).arg(info.alive_after)),
             qPrintable(text.right(900)));
    QVERIFY(text.contains(QStringLiteral("resampling below 0.50 × 1000 = 500")));
    QVERIFY(text.contains(QStringLiteral("no resampling")));
    // The step's acceleration plot counts seconds from the recording's start (the trace's own
    // clock is epoch seconds, which no tick label could tell apart).
    const QCPRange time_axis = w.pipeline()->acceleration_plot()->xAxis->range();
    QVERIFY2(time_axis.lower >= 0.0 && time_axis.upper < 1e5, qPrintable(QString::number(time_axis.lower)));
    // A resampled step: the cloud is the resampled one, every slot alive (as the filter has it).
    const int r = find_step(*a, static_cast<std::size_t>(k) + 1, [](const headway::MapMatchingStepInfo& s) { return s.resampled; });
    QVERIFY(r > k);
    w.playback_to_step(r);
    headway::widgets::ParticleReplay own;  // the filter replayed apart from the map's
    own.reset(*a);
    QCOMPARE(w.map()->cloud_shown().live_points, live(*own.seek(static_cast<std::size_t>(r))));
    QCOMPARE(w.map()->cloud_shown().live_points, 1000);
    QVERIFY(w.pipeline()->text().contains(QStringLiteral("the cloud was resampled")));
    // Back to the first step: the replay starts again and agrees.
    w.playback_to_step(k);
    QCOMPARE(w.map()->cloud_shown().live_points, static_cast<int>(info.alive_after));
    // The toggle, and teaching off, hide it.
    w.particles_action()->setChecked(false);
    QCOMPARE(w.map()->cloud_shown().step, -1);
    w.particles_action()->setChecked(true);
    QCOMPARE(w.map()->cloud_shown().step, k);
    w.set_teaching(false);
    QCOMPARE(w.map()->cloud_shown().step, -1);
  }

  void playback_near_the_end_stays_smooth() {
    REQUIRE_SHARED_DATA();
    MainWindow w(false);
    open_trace(w);
    w.set_teaching(true);
    const int n = static_cast<int>(w.session().analysis()->pdr().steps.size());
    const int from = n - 40;
    QElapsedTimer seek;
    seek.start();
    w.playback_to_step(from);  // a seek: replayed from the start (checkpoints made on the way)
    w.map()->replot(QCustomPlot::rpImmediateRefresh);
    const qint64 seek_ms = seek.elapsed();
    QElapsedTimer frames;
    frames.start();
    for (int k = from + 1; k < n; ++k) {  // playback: one step a frame
      w.playback_to_step(k);
      w.map()->replot(QCustomPlot::rpImmediateRefresh);
      QCOMPARE(w.map()->cloud_shown().step, k);
    }
    const double frame_ms = static_cast<double>(frames.elapsed()) / (n - 1 - from);
    QElapsedTimer back;
    back.start();
    w.playback_to_step(from);  // back: from a checkpoint
    w.map()->replot(QCustomPlot::rpImmediateRefresh);
    const qint64 back_ms = back.elapsed();
    w.particles_action()->setChecked(false);  // the same frames without the cloud
    frames.restart();
    for (int k = from + 1; k < n; ++k) {
      w.playback_to_step(k);
      w.map()->replot(QCustomPlot::rpImmediateRefresh);
    }
    const double bare_ms = static_cast<double>(frames.elapsed()) / (n - 1 - from);
    headway::widgets::ParticleReplay replay;  // the replay alone: one step advanced a frame
    replay.reset(*w.session().analysis());
    replay.seek(static_cast<std::size_t>(from));
    QElapsedTimer advance;
    advance.start();
    for (int k = from + 1; k < n; ++k) replay.seek(static_cast<std::size_t>(k));
    const double advance_ms = static_cast<double>(advance.nsecsElapsed()) / 1e6 / (n - 1 - from);
    qInfo("MPF cloud over %d steps: seek to step %d %lld ms; a playback frame %.1f ms with the cloud, %.1f ms "
          "without; the replay's step %.2f ms; back %lld ms",
          n, from + 1, seek_ms, frame_ms, bare_ms, advance_ms, back_ms);
    // The budget holds in the release suite; under ASan a frame took 119 ms on a loaded CI machine.
    if (!headway::test::kSanitizedBuild) QVERIFY2(frame_ms < 100.0, qPrintable(QString::number(frame_ms)));
  }
};

QTEST_MAIN(MpfGuiTest)
#include "test_mpf_gui.moc"
