// SPDX-License-Identifier: GPL-3.0-or-later
// `headway-cli evaluate` end to end on the 503 walks of ../shared/data/bench/walks-all.csv, with
// its report, as a user runs it: wall time per run, and as counters the child's peak memory
// (getrusage of the process), report.html's size, summary.md's longest line and stderr's lines.
// The targets (issue of evaluation at scale): at most 20 s on two cores, 400 MB, 5 MB, 2,000
// characters and 50 lines.
#include <benchmark/benchmark.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {
namespace fs = std::filesystem;

struct ChildRun {
  int status = -1;
  long max_rss_kb = 0;
};

ChildRun run_evaluate(const std::string& manifest, const std::string& out, const std::string& err_path) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::FILE* err = std::freopen(err_path.c_str(), "w", stderr);
    if (!err) std::_Exit(127);
    const std::string cli = HEADWAY_CLI;
    ::execl(cli.c_str(), cli.c_str(), "evaluate", manifest.c_str(), "--out", out.c_str(), static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  ChildRun r;
  rusage usage{};
  ::wait4(pid, &r.status, 0, &usage);
  r.max_rss_kb = usage.ru_maxrss;
  return r;
}

std::size_t longest_line(const std::string& path, std::size_t& lines) {
  std::ifstream in(path);
  std::string line;
  std::size_t longest = 0;
  lines = 0;
  while (std::getline(in, line)) {
    longest = std::max(longest, line.size());
    ++lines;
  }
  return longest;
}

void BM_EvaluateWalksAllWithReport(benchmark::State& state) {
  const std::string manifest = std::string(HEADWAY_SHARED_DATA_DIR) + "/bench/walks-all.csv";
  if (!fs::exists(manifest)) {
    state.SkipWithError("../shared/data/bench/walks-all.csv is missing");
    return;
  }
  const fs::path out = fs::temp_directory_path() / ("headway-bench-evaluate-" + std::to_string(::getpid()));
  const std::string err = out.string() + ".stderr";
  ChildRun last;
  for (auto _ : state) {
    fs::remove_all(out);
    last = run_evaluate(manifest, out.string(), err);
    if (!WIFEXITED(last.status) || WEXITSTATUS(last.status) != 0) {
      state.SkipWithError("headway-cli evaluate failed (see its stderr)");
      return;
    }
  }
  std::size_t stderr_lines = 0, summary_lines = 0;
  longest_line(err, stderr_lines);
  state.counters["peak_rss_MB"] = static_cast<double>(last.max_rss_kb) / 1024.0;
  state.counters["report_html_MB"] = static_cast<double>(fs::file_size(out / "report.html")) / 1e6;
  state.counters["summary_md_longest_line"] = static_cast<double>(longest_line((out / "summary.md").string(), summary_lines));
  state.counters["stderr_lines"] = static_cast<double>(stderr_lines);
  fs::remove_all(out);
  fs::remove(err);
}
BENCHMARK(BM_EvaluateWalksAllWithReport)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
