// SPDX-License-Identifier: GPL-3.0-or-later
// Reader throughput in MB/s on one-hour logs (goal: at least 400 MB/s for IPIN on one core): the
// synthetic ones, and IPIN 2023 trial 22 repeated to one hour, from memory and from a file.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>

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

const std::string& trial22_hour() {
  static const std::string log = headway::bench::repeated_ipin_log(headway::bench::read_trial22(HEADWAY_SOURCE_DIR), 3600.0);
  return log;
}

void BM_ReadIpinTrial22Hour(benchmark::State& state) {
  const std::string& log = trial22_hour();
  if (log.empty()) state.SkipWithError("../shared/data/ipin2023-t3 not found");
  for (auto _ : state) {
    auto rec = headway::read_ipin_log(log, "trial22-1h.txt");
    benchmark::DoNotOptimize(rec.accel.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(log.size()));
  state.counters["MB"] = static_cast<double>(log.size()) / 1e6;
}
BENCHMARK(BM_ReadIpinTrial22Hour)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The same hour from a file (read_recording: detection, mapping, parsing in place), page cache warm.
void BM_ReadRecordingTrial22HourFile(benchmark::State& state) {
  const std::string& log = trial22_hour();
  if (log.empty()) state.SkipWithError("../shared/data/ipin2023-t3 not found");
  const std::string path = (std::filesystem::temp_directory_path() / "headway-bench-trial22-1h.txt").string();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f) {
    std::fwrite(log.data(), 1, log.size(), f);
    std::fclose(f);
  }
  for (auto _ : state) {
    auto rec = headway::read_recording(path);
    benchmark::DoNotOptimize(rec.accel.data());
  }
  std::filesystem::remove(path);
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(log.size()));
}
BENCHMARK(BM_ReadRecordingTrial22HourFile)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
