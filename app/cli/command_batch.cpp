// SPDX-License-Identifier: GPL-3.0-or-later
// headway-cli batch (LOG... | FOLDER) --out DIR [run options] [--jobs N]: many recordings with one
// set of options. Each recording's outputs go to DIR/NAME/; DIR/batch.csv and DIR/batch.md hold
// every method's metrics per recording and their mean. A failing recording is reported and
// skipped; the exit status is 0 when all succeeded, 1 when some failed.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <thread>

#include "arguments.hpp"
#include "commands.hpp"
#include "headway/io/file_output.hpp"
#include "headway/io/find_recordings.hpp"
#include "headway/plan/plan.hpp"
#include "headway/io/read_recording.hpp"
#include "method_options.hpp"
#include "run_outputs.hpp"
#include "run_request.hpp"

namespace headway::cli {
namespace fs = std::filesystem;
namespace {

struct Job {
  std::string path, name;
  bool ok = false;
  std::string error;
  std::vector<std::string> notes;  ///< the plan found beside it, files found but unusable
  std::size_t steps = 0;
  double distance_m = 0.0;
  std::array<std::optional<ErrorStats>, kMethodCount> errors;
};

std::string job_name(const std::string& path, const fs::path& base) {
  std::string rel = base.empty() ? fs::path(path).filename().string() : fs::relative(path, base).string();
  if (fs::path(rel).has_extension() && !fs::is_directory(path)) rel = fs::path(rel).replace_extension().string();
  for (char& c : rel) {
    if (c == '/' || c == '\\' || c == ' ') c = '_';
  }
  return rel.empty() ? std::string("recording") : rel;
}

std::string md_cell(const std::optional<ErrorStats>& e, double ErrorStats::*field) {
  return e ? format_fixed((*e).*field, 2) : std::string("–");
}

// Each argument is a recording, or a folder searched for recordings; every job an output folder of its own.
std::vector<Job> find_jobs(const std::vector<std::string>& args) {
  std::vector<Job> jobs;
  for (const std::string& arg : args) {
    std::vector<std::pair<std::string, std::string>> found;  // path, name
    if (fs::is_directory(arg) && !is_recording(arg)) {
      const std::vector<std::string> paths = find_recordings(arg);
      if (paths.empty()) throw InputError(arg, 0, "no recordings found in this folder");
      for (const auto& p : paths) found.emplace_back(p, job_name(p, fs::path(arg)));
    } else {
      found.emplace_back(arg, job_name(arg, {}));
    }
    for (const auto& [path, name] : found) {
      Job j;
      j.path = path;
      j.name = name;
      jobs.push_back(j);
    }
  }
  for (std::size_t i = 0; i < jobs.size(); ++i) {  // unique output folders
    for (std::size_t k = 0; k < i; ++k) {
      if (jobs[k].name == jobs[i].name) jobs[i].name += "_" + std::to_string(i);
    }
  }
  return jobs;
}

// One recording analysed and its outputs written to out/NAME/; a failure is the job's, not the batch's.
void run_job(const RunRequest& req, const std::string& out, Job& job) {
  try {
    AnalysisOptions o = req.options;
    std::string plan_path = req.plan_path.value_or(""), plan_source;
    Recording rec = read_recording(job.path, req.format);
    job.notes = take_plan_beside(req, job.path, rec, o, plan_path, plan_source);
    const Analysis an = analyse(std::move(rec), o);
    const auto summary = write_run_outputs(an, o, out + "/" + job.name, {req.tum, plan_path, plan_source});
    job.steps = an.pdr().steps.size();
    job.distance_m = summary["pdr"]["distance_m"].get<double>();
    if (an.methods) {
      for (Method m : kMethods) {
        // A walk without a truth point after the start has no error to average: a blank, not 0.
        const auto& e = an.result(m).position_error_m;
        if (e && e->count > 0) job.errors[static_cast<std::size_t>(m)] = e;
      }
    }
    job.ok = true;
  } catch (const std::exception& e) {
    job.error = e.what();
  }
}

// The jobs on `threads` workers, with a progress line (rewritten in place on a terminal).
void run_jobs(const RunRequest& req, const std::string& out, std::vector<Job>& jobs, unsigned threads_n) {
  const bool terminal = ::isatty(STDERR_FILENO);
  std::mutex io;
  std::atomic<std::size_t> next{0}, done{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < jobs.size(); i = next++) {
      Job& job = jobs[i];
      run_job(req, out, job);
      const std::lock_guard lock(io);
      ++done;
      for (const auto& n : job.notes) std::cerr << (terminal ? "\r\033[K" : "") << n << '\n';
      if (!job.ok) std::cerr << (terminal ? "\r\033[K" : "") << "failed: " << job.error << '\n';
      if (terminal) std::cerr << "\r\033[K[" << done << "/" << jobs.size() << "] " << job.name << std::flush;
      else std::cerr << "[" << done << "/" << jobs.size() << "] " << job.name << (job.ok ? "" : " (failed)") << '\n';
    }
  };
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < std::min<std::size_t>(threads_n, jobs.size()); ++t) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (terminal) std::cerr << '\n';
}

// batch.csv and batch.md: a row per recording, then the mean over those that have metrics.
struct BatchTables {
  std::string csv, md;
  std::size_t failed = 0;
};

BatchTables table_heads() {
  BatchTables t;
  t.csv = "recording,status,steps,distance_m";
  for (Method m : kMethods) {
    for (const char* f : {"mean", "p75", "max", "rmse", "std"}) t.csv += std::string(",") + to_string(m) + "_" + f + "_m";
  }
  t.csv += ",error\n";
  t.md = "| recording | steps | distance (m) |";
  for (Method m : kMethods) t.md += std::string(" ") + to_string(m) + " mean | " + to_string(m) + " RMSE |";
  t.md += "\n| --- | --- | --- |";
  for (std::size_t k = 0; k < kMethodCount; ++k) t.md += " --- | --- |";
  t.md += "\n";
  return t;
}

void add_job_row(BatchTables& t, const Job& j) {
  std::string err = j.error;
  std::replace(err.begin(), err.end(), '"', '\'');
  t.csv += j.name + ',' + (j.ok ? "ok" : "failed") + ',' + std::to_string(j.steps) + ',' + format_fixed(j.distance_m, 2);
  for (const auto& e : j.errors) {
    for (double ErrorStats::*f : {&ErrorStats::mean, &ErrorStats::p75, &ErrorStats::max, &ErrorStats::rmse, &ErrorStats::std}) {
      t.csv += ',' + (e ? format_fixed((*e).*f, 3) : std::string());
    }
  }
  t.csv += ",\"" + err + "\"\n";
  if (!j.ok) {
    ++t.failed;
    t.md += "| " + j.name + " | failed |";
    for (std::size_t k = 0; k < 2 * kMethodCount + 1; ++k) t.md += " |";
    t.md += "\n";
    return;
  }
  t.md += "| " + j.name + " | " + std::to_string(j.steps) + " | " + format_fixed(j.distance_m, 1) + " |";
  for (const auto& e : j.errors) t.md += " " + md_cell(e, &ErrorStats::mean) + " | " + md_cell(e, &ErrorStats::rmse) + " |";
  t.md += "\n";
}

// The mean row; MPF is scored only where the plan has walls, so each method's mean is over its own walks.
void add_mean_row(BatchTables& t, const std::vector<Job>& jobs) {
  std::array<double, kMethodCount> sum_mean{}, sum_rmse{};
  std::array<std::size_t, kMethodCount> with_method{};
  std::size_t with_metrics = 0;
  for (const Job& j : jobs) {
    if (!j.ok || !j.errors[0]) continue;
    ++with_metrics;
    for (std::size_t k = 0; k < kMethodCount; ++k) {
      if (!j.errors[k]) continue;
      ++with_method[k];
      sum_mean[k] += j.errors[k]->mean;
      sum_rmse[k] += j.errors[k]->rmse;
    }
  }
  if (with_metrics == 0) return;
  t.md += "| **mean of " + std::to_string(with_metrics) + "** | | |";
  t.csv += "mean,,,";
  for (std::size_t k = 0; k < kMethodCount; ++k) {
    if (with_method[k] == 0) {
      t.md += " | |";
      t.csv += ",,,,,";
      continue;
    }
    const auto n = static_cast<double>(with_method[k]);
    t.md += " " + format_fixed(sum_mean[k] / n, 2) + " | " + format_fixed(sum_rmse[k] / n, 2) + " |";
    t.csv += ',' + format_fixed(sum_mean[k] / n, 3) + ",,," + format_fixed(sum_rmse[k] / n, 3) + ',';
  }
  t.md += "\n";
  t.csv += ",\n";
  for (std::size_t k = 0; k < kMethodCount; ++k) {
    if (with_method[k] > 0 && with_method[k] < with_metrics) {
      t.md += "\n" + std::string(to_string(kMethods[k])) + ": the mean of the " + std::to_string(with_method[k]) +
              " recordings it ran on (a plan with walls)\n";
    }
  }
}

}  // namespace

int command_batch(const std::vector<std::string>& args) {
  std::set<std::string> value_options = run_value_options();
  value_options.insert({"out", "jobs"});
  const Arguments a(args, value_options, run_flags());
  const std::string usage = "usage: headway-cli batch (LOG... | FOLDER) --out DIR [run options] [--jobs N]\n"
                            "  without --plan or --directions, the plan beside each recording is used (see --no-auto-plan)\n";
  if (a.has("help") || a.has("help-all")) {
    std::cout << usage << run_options_help(a);
    return 0;
  }
  const auto out = a.get("out");
  if (!out || a.positional().empty()) throw UsageError("batch needs recordings and --out DIR\n" + usage);
  const RunRequest req = run_request(a);
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  if (auto j = a.number("jobs")) {
    if (*j < 1 || *j != std::floor(*j)) throw UsageError("--jobs must be a whole number >= 1");
    threads = static_cast<unsigned>(*j);
  }
  std::vector<Job> jobs = find_jobs(a.positional());
  run_jobs(req, *out, jobs, threads);
  fs::create_directories(*out);
  BatchTables t = table_heads();
  for (const Job& j : jobs) add_job_row(t, j);
  add_mean_row(t, jobs);
  write_file_atomically(*out + "/batch.csv", t.csv);
  write_file_atomically(*out + "/batch.md", t.md);
  std::cerr << jobs.size() - t.failed << " of " << jobs.size() << " recordings succeeded -> " << *out
            << "/batch.csv, batch.md\n";
  return t.failed == 0 ? 0 : 1;
}

}  // namespace headway::cli
