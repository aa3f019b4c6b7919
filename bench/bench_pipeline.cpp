// SPDX-License-Identifier: GPL-3.0-or-later
// The PDR chain and the four heading methods on a one-hour synthetic recording; the whole
// analysis and the recomputation after a corridor edit on IPIN 2023 trial 22 repeated to one and
// to ten hours (how they grow with the log's length).
#include <benchmark/benchmark.h>

#include <map>

#include "headway/heading/heading_methods.hpp"
#include "headway/pdr/pdr.hpp"
#include "headway/pipeline/analysis.hpp"
#include "headway/io/read_recording.hpp"
#include "synthetic_logs.hpp"

namespace {

const headway::Recording& hour_recording() {
  static const headway::Recording rec = headway::read_ipin_log(headway::bench::synthetic_ipin_log(3600.0), "s.txt");
  return rec;
}

void BM_PdrOneHour(benchmark::State& state) {
  const auto& rec = hour_recording();
  std::size_t steps = 0;
  for (auto _ : state) {
    auto r = headway::run_pdr(rec);
    steps = r.steps.size();
    benchmark::DoNotOptimize(r.steps.data());
  }
  state.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_PdrOneHour)->Unit(benchmark::kMillisecond);

void BM_HeadingMethodsOneHour(benchmark::State& state) {
  const auto pdr = headway::run_pdr(hour_recording());
  std::vector<double> xi, s;
  for (const auto& st : pdr.steps) {
    xi.push_back(st.heading_raw_deg);
    s.push_back(st.gyro_z_sum_deg);
  }
  const std::vector<double> d{0.0, 90.0, 180.0, 270.0};
  for (auto _ : state) {
    auto r = headway::run_heading_methods(xi, s, d);
    benchmark::DoNotOptimize(r.khd_deg.data());
  }
  state.counters["steps"] = static_cast<double>(xi.size());
}
BENCHMARK(BM_HeadingMethodsOneHour)->Unit(benchmark::kMillisecond);

// The building's corridor directions (calib_mapa_Nuremberg.cal, +4° declination: docs of ../shared/data).
headway::AnalysisOptions trial22_options() {
  headway::AnalysisOptions o;
  o.directions_deg = std::vector<double>{343.264, 73.264, 163.264, 253.264};
  return o;
}

const headway::Recording& trial22_recording(int hours) {
  static std::map<int, headway::Recording> cache;
  auto it = cache.find(hours);
  if (it == cache.end()) {
    const std::string trial = headway::bench::read_trial22(HEADWAY_SOURCE_DIR);
    it = cache.emplace(hours, headway::read_ipin_log(headway::bench::repeated_ipin_log(trial, hours * 3600.0), "t22.txt")).first;
  }
  return it->second;
}

// PDR, the five methods and the metrics: what `run` computes between reading and writing.
void BM_AnalyseTrial22(benchmark::State& state) {
  const auto& rec = trial22_recording(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    auto a = headway::analyse(rec, trial22_options());
    benchmark::DoNotOptimize(a.khd.track.x_m.data());
  }
}
BENCHMARK(BM_AnalyseTrial22)->Arg(1)->Arg(10)->Unit(benchmark::kMillisecond);

// What the GUI runs after a corridor edit (the PDR result reused): one direction moved by 0.5°.
void BM_RecomputeAfterCorridorEditTrial22(benchmark::State& state) {
  const auto& rec = trial22_recording(static_cast<int>(state.range(0)));
  const headway::Analysis first = headway::analyse(rec, trial22_options());
  headway::AnalysisOptions edited = trial22_options();
  int k = 0;
  for (auto _ : state) {
    (*edited.directions_deg)[1] = 73.264 + (k++ % 2 ? 0.5 : -0.5);
    auto a = headway::reanalyse(first, edited);
    benchmark::DoNotOptimize(a.khd.track.x_m.data());
  }
  state.counters["steps"] = static_cast<double>(first.pdr().steps.size());
}
BENCHMARK(BM_RecomputeAfterCorridorEditTrial22)->Arg(1)->Arg(10)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
