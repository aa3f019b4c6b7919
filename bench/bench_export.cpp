// SPDX-License-Identifier: GPL-3.0-or-later
// Rendering each figure of a one-hour recording (the simulator's one-hour loop) to PNG, offscreen.
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QDir>
#include <QTemporaryDir>

#include "headway/pipeline/analysis.hpp"
#include "headway/io/read_recording.hpp"
#include "headway/simulation/simulator.hpp"
#include "headway/widgets/figure_export.hpp"

namespace {

struct HourAnalysis {
  headway::Analysis analysis;
  headway::widgets::PlotContext context;
};

const HourAnalysis& hour() {
  static const HourAnalysis h = [] {
    const headway::SimResult sim = headway::simulate_walk(headway::scenario_by_name("one-hour-loop"));
    headway::AnalysisOptions o;
    o.plan = sim.plan;
    HourAnalysis r{headway::analyse(headway::read_ipin_log(sim.ipin_log, "hour.txt"), o), {}};
    r.context.title = QStringLiteral("one-hour loop");
    r.context.plan = sim.plan;
    return r;
  }();
  return h;
}

void BM_Figure(benchmark::State& state, int index) {
  const HourAnalysis& h = hour();
  QTemporaryDir dir;
  auto plots = headway::widgets::make_all_plots();
  auto& plot = *plots[static_cast<std::size_t>(index)];
  state.SetLabel(plot.figure_name().toStdString());
  for (auto _ : state) {
    plot.show_analysis(h.analysis, h.context);
    headway::widgets::save_plot(plot, dir.filePath(QStringLiteral("f.png")), 1200, 800);
  }
}

void BM_AnalyseHour(benchmark::State& state) {
  const headway::SimResult sim = headway::simulate_walk(headway::scenario_by_name("one-hour-loop"));
  const headway::Recording rec = headway::read_ipin_log(sim.ipin_log, "hour.txt");
  headway::AnalysisOptions o;
  o.plan = sim.plan;
  for (auto _ : state) {
    auto a = headway::analyse(rec, o);
    benchmark::DoNotOptimize(a.khd.track.x_m.data());
  }
}

}  // namespace

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RegisterBenchmark("BM_AnalyseHour", BM_AnalyseHour)->Unit(benchmark::kMillisecond);
  for (int i = 0; i < 7; ++i) {
    benchmark::RegisterBenchmark(("BM_Figure/" + std::to_string(i)).c_str(), BM_Figure, i)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
