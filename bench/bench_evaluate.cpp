// SPDX-License-Identifier: GPL-3.0-or-later
// The walk-set evaluation on the benchmark set (../shared/data/bench/walks.csv, 30 real walks,
// 59 MB): every walk read and stepped once, every method run; and a five-value sweep of K (the
// PDR rerun per value) and of the gate (only the methods rerun).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "headway/evaluation/walk_set.hpp"

namespace {

std::optional<std::vector<headway::WalkEntry>> bench_walks() {
  const std::string path = std::string(HEADWAY_SHARED_DATA_DIR) + "/bench/walks.csv";
  if (!std::filesystem::exists(path)) return std::nullopt;
  return headway::read_walk_manifest(path);
}

void run(benchmark::State& state, const std::vector<headway::AnalysisOptions>& variants) {
  const auto walks = bench_walks();
  if (!walks) {
    state.SkipWithError("../shared/data/bench/walks.csv is missing");
    return;
  }
  for (auto _ : state) {
    auto r = headway::evaluate_walk_set(*walks, variants, static_cast<unsigned>(state.range(0)));
    benchmark::DoNotOptimize(r.scores.data());
  }
  state.counters["walks"] = static_cast<double>(walks->size());
  state.counters["variants"] = static_cast<double>(variants.size());
}

void BM_EvaluateBenchSet(benchmark::State& state) { run(state, {headway::AnalysisOptions{}}); }
BENCHMARK(BM_EvaluateBenchSet)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_EvaluateSweepStepK5(benchmark::State& state) {
  std::vector<headway::AnalysisOptions> v(6);
  for (int k = 1; k < 6; ++k) v[static_cast<std::size_t>(k)].pdr.step_k = 0.33 + 0.02 * k;
  run(state, v);
}
BENCHMARK(BM_EvaluateSweepStepK5)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_EvaluateSweepGate5(benchmark::State& state) {
  std::vector<headway::AnalysisOptions> v(6);
  for (int k = 1; k < 6; ++k) v[static_cast<std::size_t>(k)].methods.gate_deg = 5.0 * k;
  run(state, v);
}
BENCHMARK(BM_EvaluateSweepGate5)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
