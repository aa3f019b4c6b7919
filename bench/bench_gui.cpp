// SPDX-License-Identifier: GPL-3.0-or-later
// The desktop application's speed on a one-hour recording (the simulator's one-hour loop):
// recomputation after a corridor edit, redrawing the plots, and opening the sample project; and
// the event loop's longest stall while the window opens and evaluates the 503-walk set.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <optional>
#include <string>
#include <utility>

#include <QApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "event_loop_stall_meter.hpp"

#include "headway/io/read_recording.hpp"
#include "headway/simulation/simulator.hpp"
#include "headway/widgets/analysis_plots.hpp"
#include "headway/widgets/map_view.hpp"
#include "headway/widgets/pipeline_panel.hpp"
#include "headway/widgets/walk_set_panel.hpp"
#include "main_window.hpp"

namespace {

struct Hour {
  headway::SimResult sim;
  std::shared_ptr<const headway::Analysis> analysis;
  headway::AnalysisOptions options;
};

// HEADWAY_BENCH_IPIN_LOG=PATH: a real IPIN log instead (e.g. trial 22 repeated to ten hours by
// headway_make_long_log), with trial 22's corridor directions and no plan.
const Hour& hour() {
  static const Hour h = [] {
    Hour r;
    if (const char* log = std::getenv("HEADWAY_BENCH_IPIN_LOG")) {
      r.options.directions_deg = std::vector<double>{339.264, 69.264, 159.264, 249.264};
      r.options.pdr.declination_deg = 4.0;
      r.analysis = std::make_shared<const headway::Analysis>(headway::analyse(headway::read_recording(log), r.options));
      return r;
    }
    r.sim = headway::simulate_walk(headway::scenario_by_name("one-hour-loop"));
    r.options.plan = r.sim.plan;
    r.analysis = std::make_shared<const headway::Analysis>(
        headway::analyse(headway::read_ipin_log(r.sim.ipin_log, "hour.txt"), r.options));
    return r;
  }();
  return h;
}

std::optional<headway::Plan> bench_plan() { return std::getenv("HEADWAY_BENCH_IPIN_LOG") ? std::nullopt : std::optional(hour().sim.plan); }

// What the GUI runs after a corridor edit: the heading methods and metrics, the PDR reused.
void BM_RecomputeAfterCorridorEdit(benchmark::State& state) {
  const Hour& h = hour();
  headway::AnalysisOptions edited = h.options;
  int k = 0;
  for (auto _ : state) {
    if (edited.plan) edited.plan->corridors[1].x1_m += (k++ % 2 ? 0.5 : -0.5);
    else (*edited.directions_deg)[1] += (k++ % 2 ? 0.5 : -0.5);
    auto a = headway::reanalyse(*h.analysis, edited);
    benchmark::DoNotOptimize(a.khd.track.x_m.data());
  }
  state.counters["steps"] = static_cast<double>(h.analysis->pdr().steps.size());
}

// Redrawing after a recomputation: the map and the visible plot take the new analysis and paint.
void BM_RedrawMapAndHeadings(benchmark::State& state) {
  const Hour& h = hour();
  headway::widgets::PlotContext ctx;
  ctx.plan = bench_plan();
  headway::widgets::MapView map;
  headway::widgets::HeadingPlot headings;
  map.resize(900, 560);
  headings.resize(1280, 260);
  for (auto _ : state) {
    map.show_analysis(*h.analysis, ctx);
    headings.show_analysis(*h.analysis, ctx);
    map.replot(QCustomPlot::rpImmediateRefresh);
    headings.replot(QCustomPlot::rpImmediateRefresh);
    benchmark::DoNotOptimize(map.toPixmap(900, 560));
    benchmark::DoNotOptimize(headings.toPixmap(1280, 260));
  }
}

void BM_RedrawOne(benchmark::State& state, bool map_plot) {
  const Hour& h = hour();
  headway::widgets::PlotContext ctx;
  ctx.plan = bench_plan();
  headway::widgets::MapView map;
  headway::widgets::HeadingPlot headings;
  headway::widgets::AnalysisPlot& p = map_plot ? static_cast<headway::widgets::AnalysisPlot&>(map) : headings;
  p.resize(1000, 500);
  for (auto _ : state) {
    p.show_analysis(*h.analysis, ctx);
    benchmark::DoNotOptimize(p.toPixmap(1000, 500));
  }
}

// One frame of playback in teaching mode: the cursor moves a step; the map redraws its walkers and
// trails (half the hour walked: about 3,300 points per method), the heading plot its cursor, and
// the panel explains the step.
void BM_PlaybackFrame(benchmark::State& state, int part) {  // part: 0 all, 1 map, 2 headings, 3 panel
  const Hour& h = hour();
  headway::widgets::PlotContext ctx;
  ctx.plan = bench_plan();
  headway::widgets::MapView map;
  headway::widgets::HeadingPlot headings;
  headway::widgets::PipelinePanel panel;
  map.resize(900, 560);
  headings.resize(1280, 260);
  panel.resize(400, 700);
  map.show_analysis(*h.analysis, ctx);
  headings.show_analysis(*h.analysis, ctx);
  map.set_trails(true);
  int step = static_cast<int>(h.analysis->pdr().steps.size()) / 2;
  for (auto _ : state) {
    ++step;
    if (part == 0 || part == 1) {
      map.set_cursor_step(step);
      map.replot(QCustomPlot::rpImmediateRefresh);
    }
    if (part == 0 || part == 2) {
      headings.set_cursor_step(step);
      headings.replot(QCustomPlot::rpImmediateRefresh);
    }
    if (part == 0 || part == 3) panel.show_step(*h.analysis, step);
  }
  // HEADWAY_BENCH_SAVE_DIR=DIR: the heading plot's last frame as exported (drawn afresh) and as on
  // the screen, and zoomed in to 400 steps around the cursor, to compare versions by eye.
  if (const char* dir = std::getenv("HEADWAY_BENCH_SAVE_DIR"); dir && part == 2) {
    headings.toPixmap(1280, 260).save(QString::fromUtf8(dir) + QStringLiteral("/headings_frame.png"));
    headings.replot(QCustomPlot::rpImmediateRefresh);  // on the screen: drawn alike twice, the kept image
    headings.grab().save(QString::fromUtf8(dir) + QStringLiteral("/headings_screen.png"));
    headings.xAxis->setRange(step - 200.0, step + 200.0);
    headings.toPixmap(1280, 260).save(QString::fromUtf8(dir) + QStringLiteral("/headings_zoomed.png"));
  }
}

// The GUI thread's part of a corridor or direction edit (MainWindow::refresh_views without the
// queued replots): the map and every plot take the new analysis. The analyses before and after
// the edit are made once; each iteration shows the other one, as an edit and its undo.
void BM_ShowAnalysisAfterEdit(benchmark::State& state) {
  const Hour& h = hour();
  headway::AnalysisOptions edited = h.options;
  if (edited.plan) edited.plan->corridors[1].x1_m += 0.5;
  else (*edited.directions_deg)[1] += 0.5;
  const headway::Analysis after = headway::reanalyse(*h.analysis, edited);
  headway::widgets::PlotContext ctx;
  ctx.plan = bench_plan();
  headway::widgets::MapView map;
  map.resize(900, 560);
  auto plots = headway::widgets::make_all_plots();
  plots.erase(plots.begin());  // the window's map is the MapView
  for (auto& p : plots) p->resize(1280, 260);
  map.show_analysis(*h.analysis, ctx);
  for (auto& p : plots) p->show_analysis(*h.analysis, ctx);
  int k = 0;
  for (auto _ : state) {
    const headway::Analysis& a = k++ % 2 ? *h.analysis : after;
    map.show_analysis(a, ctx);
    for (auto& p : plots) p->show_analysis(a, ctx);
  }
}

// From opening the sample project to a complete window (analysis shown and painted).
void BM_OpenSampleProject(benchmark::State& state) {
  for (auto _ : state) {
    headway::gui::MainWindow w(false);
    w.show();
    QElapsedTimer t;
    t.start();
    QSignalSpy ready(&w.session(), &headway::gui::Session::analysisReady);
    w.open_path(QStringLiteral(HEADWAY_SOURCE_DIR "/sample_data/sessi-4th-floor/project.headway"));
    if (!ready.wait(20000)) state.SkipWithError("no analysis");
    QApplication::processEvents();
    benchmark::DoNotOptimize(w.grab());
    state.SetIterationTime(static_cast<double>(t.nsecsElapsed()) * 1e-9);
  }
}

// Opening a walk set in the window, from the File menu's call to the set shown (its table, figures
// and tables): the time reported is the event loop's longest stall (the window unable to repaint),
// with the whole evaluation's wall time and the walks beside it. `set` is relative to the shared
// data: the 503 walks' manifest, or the 466 MS ILC traces as a plain dataset folder.
void BM_OpenWalkSet(benchmark::State& state, const char* set) {
  const QString path = QStringLiteral(HEADWAY_SHARED_DATA_DIR "/") + QString::fromLatin1(set);
  if (!QFileInfo::exists(path)) {
    state.SkipWithError("the shared data is not beside the checkout");
    return;
  }
  for (auto _ : state) {
    headway::gui::MainWindow w(false);
    w.resize(1440, 900);
    w.show();
    if (!QTest::qWaitForWindowExposed(&w)) state.SkipWithError("the window was not shown");
    QTest::qWait(200);  // the window's own first paint is not the opening's
    QSignalSpy evaluated(w.walk_set(), &headway::widgets::WalkSetPanel::evaluated);
    QElapsedTimer clock;
    clock.start();
    const headway::bench::EventLoopStallMeter stalls;
    w.open_walk_set(path);
    const double returned_ms = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
    if (!evaluated.wait(600000)) state.SkipWithError("the set was not evaluated within 10 minutes");
    const double evaluated_s = static_cast<double>(clock.elapsed()) * 1e-3;
    QTest::qWait(300);  // whatever is drawn after the result arrived
    state.SetIterationTime(static_cast<double>(stalls.longest_ms()) * 1e-3);
    state.counters["evaluated_s"] = evaluated_s;
    state.counters["stall_at_s"] = static_cast<double>(stalls.longest_at_ms()) * 1e-3;
    state.counters["open_returned_ms"] = returned_ms;
    state.counters["walks"] = static_cast<double>(w.walk_set()->walks().size());
  }
}

}  // namespace

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RegisterBenchmark("BM_RecomputeAfterCorridorEdit", BM_RecomputeAfterCorridorEdit)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_RedrawMapAndHeadings", BM_RedrawMapAndHeadings)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_RedrawMap", BM_RedrawOne, true)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_RedrawHeadings", BM_RedrawOne, false)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_PlaybackFrame", BM_PlaybackFrame, 0)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_PlaybackFrame/map", BM_PlaybackFrame, 1)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_PlaybackFrame/headings", BM_PlaybackFrame, 2)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_PlaybackFrame/panel", BM_PlaybackFrame, 3)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_ShowAnalysisAfterEdit", BM_ShowAnalysisAfterEdit)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_OpenSampleProject", BM_OpenSampleProject)
      ->Unit(benchmark::kMillisecond)
      ->UseManualTime()
      ->Iterations(5);
  const std::pair<const char*, const char*> walk_sets[] = {{"manifest", "bench/walks-all.csv"}, {"folder", "bench/more/msilc2020"}};
  for (const auto& [name, set] : walk_sets) {
    benchmark::RegisterBenchmark((std::string("BM_OpenWalkSet/") + name).c_str(), BM_OpenWalkSet, set)
        ->Unit(benchmark::kMillisecond)
        ->UseManualTime()
        ->Iterations(1);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
