// The PDR chain and the four heading methods on a one-hour synthetic recording.
#include <benchmark/benchmark.h>

#include "headway/heading/heading_methods.hpp"
#include "headway/pdr/pdr.hpp"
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

}  // namespace

BENCHMARK_MAIN();
