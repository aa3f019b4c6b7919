// Reader throughput in MB/s on one-hour synthetic logs (goal: at least 200 MB/s on one core).
#include <benchmark/benchmark.h>

#include "headway/io/read_recording.hpp"
#include "synthetic_logs.hpp"

namespace {

void BM_ReadIpinLog(benchmark::State& state) {
  static const std::string log = headway::bench::synthetic_ipin_log(3600.0);
  for (auto _ : state) {
    auto rec = headway::read_ipin_log(log, "synthetic.txt");
    benchmark::DoNotOptimize(rec.accel.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(log.size()));
  state.counters["MB"] = static_cast<double>(log.size()) / 1e6;
}
BENCHMARK(BM_ReadIpinLog)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_ReadMsilcTrace(benchmark::State& state) {
  static const std::string log = headway::bench::synthetic_msilc_trace(3600.0);
  for (auto _ : state) {
    auto rec = headway::read_msilc_trace(log, "synthetic.txt");
    benchmark::DoNotOptimize(rec.accel.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(log.size()));
  state.counters["MB"] = static_cast<double>(log.size()) / 1e6;
}
BENCHMARK(BM_ReadMsilcTrace)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
