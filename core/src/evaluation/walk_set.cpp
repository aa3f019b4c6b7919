// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/evaluation/walk_set.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "headway/evaluation/duplicate_walks.hpp"
#include "headway/io/read_recording.hpp"
#include "headway/metrics/walker_calibration.hpp"
#include "headway/plan/plan.hpp"
#include "headway/pipeline/method_registry.hpp"
#include "headway/plan/plan_beside.hpp"

namespace headway {

const WalkMethodScore& WalkScore::score(Method m) const {
  if (!is_brought(m)) return methods[static_cast<std::size_t>(m)];
  for (const auto& [method, score] : brought) {
    if (method == m) return score;
  }
  static const WalkMethodScore none;
  return none;
}

WalkMethodScore& WalkScore::score(Method m) {
  if (!is_brought(m)) return methods[static_cast<std::size_t>(m)];
  for (auto& [method, score] : brought) {
    if (method == m) return score;
  }
  return brought.emplace_back(m, WalkMethodScore{}).second;
}

double WalkScore::mean_m(Method m) const {
  const auto& p = score(m).position_m;
  return p ? p->mean : std::numeric_limits<double>::quiet_NaN();
}

std::optional<double> error_growth_m_per_100m(const WalkScore& s, Method m) {
  const WalkMethodScore& ms = s.score(m);
  if (!ms.ran || ms.position_errors_m.size() != s.truth_walked_m.size()) return std::nullopt;
  return error_growth_m_per_100m(ms.position_errors_m, s.truth_walked_m);
}

AnalysisOptions options_for_walk(const WalkEntry& walk, AnalysisOptions o) {
  if (walk.directions_deg) o.directions_deg = walk.directions_deg;
  if (walk.declination_deg) o.pdr.declination_deg = *walk.declination_deg;
  if (walk.plan) {
    o.plan = read_plan(*walk.plan);
    o.plan_file = *walk.plan;
  }
  if (walk.profile) o.pdr = apply_profile(o.pdr, read_profile(*walk.profile));
  if (walk.step_k) o.pdr.step_k = *walk.step_k;
  return o;
}

namespace {
WalkMethodScore score_method(const Analysis& a, Method m) {
  WalkMethodScore out;
  out.ran = a.has(m);
  if (!out.ran) return out;
  const MethodResult& r = a.result(m);
  out.position_m = r.position_error_m;
  out.position_errors_m = r.position_errors_m;
  out.heading_vs_truth_deg = r.heading_error_vs_truth_deg;
  return out;
}
}  // namespace

WalkScore score_analysis(const Analysis& a) {
  WalkScore s;
  s.ok = true;
  for (const Step& st : a.pdr().steps) {
    if (!st.integrated) continue;
    ++s.steps;
    s.distance_m += st.length_m;
  }
  s.has_methods = a.methods.has_value();
  if (!s.has_methods) return s;
  s.truth_walked_m = truth_walked_m(a.recording().truth, a.pdr().start_time_s);
  for (Method m : kMethods) {
    WalkMethodScore& out = s.methods[static_cast<std::size_t>(m)];
    out = score_method(a, m);
    s.truth_points = std::max(s.truth_points, out.position_errors_m.size());
  }
  return s;
}

WalkMethodScore mean_over_runs(const std::vector<WalkMethodScore>& runs) {
  if (runs.empty() || !runs.front().ran) throw std::invalid_argument("no run of the method to average");
  WalkMethodScore out = runs.front();
  const std::size_t points = out.position_errors_m.size();
  double heading = 0.0;
  std::size_t headings = 0;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const WalkMethodScore& run = runs[r];
    if (!run.ran || run.position_errors_m.size() != points) {
      throw std::invalid_argument("the runs to average differ in their truth points");
    }
    if (r > 0) {
      for (std::size_t k = 0; k < points; ++k) out.position_errors_m[k] += run.position_errors_m[k];
    }
    if (run.heading_vs_truth_deg) {
      heading += run.heading_vs_truth_deg->mean;
      ++headings;
    }
  }
  for (double& e : out.position_errors_m) e /= static_cast<double>(runs.size());
  if (points > 0) out.position_m = error_stats(out.position_errors_m);
  if (out.heading_vs_truth_deg && headings > 0) out.heading_vs_truth_deg->mean = heading / static_cast<double>(headings);
  return out;
}

namespace {

// The brought methods' scores on a walk (its analysis gives the truth and the start time).
std::vector<std::pair<Method, WalkMethodScore>> score_brought(const WalkEntry& walk, const Analysis& a,
                                                              const std::vector<BroughtTrajectory>& brought) {
  std::vector<std::pair<Method, WalkMethodScore>> out;
  if (a.recording().truth.empty()) return out;
  for (const BroughtTrajectory& b : brought) {
    WalkMethodScore& score = out.emplace_back(b.method, WalkMethodScore{}).second;
    try {
      const std::string path = brought_path(b, walk);
      score = score_brought_track(read_brought_track(path), a.recording().truth, a.pdr().start_time_s, path);
    } catch (const std::exception& e) {
      score = WalkMethodScore{};
      score.error = e.what();
    }
  }
  return out;
}

// One walk under every variant; the PDR result is reused between variants with the same PDR inputs.
std::vector<WalkScore> evaluate_walk(std::size_t index, const WalkEntry& walk, const std::vector<AnalysisOptions>& variants,
                                     const WalkSetProgress& progress, bool auto_plan, int mpf_seeds,
                                     const std::vector<BroughtTrajectory>& brought) {
  std::vector<WalkScore> out(variants.size());
  try {
    const Recording recording = read_recording(walk.recording);
    std::optional<Analysis> previous;
    AnalysisOptions previous_options;
    std::optional<PlanBeside> beside;  // looked for once, when a variant needs it
    for (std::size_t v = 0; v < variants.size(); ++v) {
      if (progress.cancel && progress.cancel->load()) break;
      AnalysisOptions o = options_for_walk(walk, variants[v]);
      std::string plan_source;
      bool walls_only = false;
      if (auto_plan && wants_plan_beside(o)) {
        if (!beside) beside = find_plan_beside(walk.recording, recording);
        if (beside->plan && takes_plan_beside(o, *beside->plan)) {
          walls_only = names_corridors(o);
          plan_source = walls_only ? "the walls of " + beside->source : beside->source;
          o.plan = beside->plan;
        }
      }
      Analysis a = previous && same_pdr_inputs(previous_options, o) ? reanalyse(*previous, o) : analyse(recording, o);
      out[v] = score_analysis(a);
      out[v].plan_source = plan_source;
      out[v].plan_walls_only = walls_only;
      out[v].brought = v == 0 ? score_brought(walk, a, brought) : out[0].brought;
      if (v == 0 && progress.first_variant) progress.first_variant(index, a, o);
      WalkMethodScore& mpf = out[v].methods[static_cast<std::size_t>(Method::mpf)];
      if (mpf_seeds > 1 && mpf.ran) {  // the other seeds, on the same PDR and heading methods
        std::vector<WalkMethodScore> runs{mpf};
        AnalysisOptions other = o;
        for (int k = 1; k < mpf_seeds; ++k) {
          other.mpf.filter.seed = o.mpf.filter.seed + static_cast<std::uint64_t>(k);
          rerun_mpf(a, other);
          // A run that gave nothing (every particle lost, its warning says why) is not averaged in.
          WalkMethodScore run = score_method(a, Method::mpf);
          if (run.ran) runs.push_back(std::move(run));
        }
        mpf = mean_over_runs(runs);
      }
      previous = std::move(a);
      previous_options = o;
    }
  } catch (const std::exception& e) {
    for (WalkScore& s : out) {
      s = WalkScore{};
      s.error = e.what();
    }
  }
  return out;
}

}  // namespace

WalkSetResult evaluate_walk_set(std::vector<WalkEntry> walks, const std::vector<AnalysisOptions>& variants, unsigned jobs,
                                const WalkSetProgress& progress, bool auto_plan, int mpf_seeds,
                                const std::vector<BroughtTrajectory>& brought) {
  if (mpf_seeds < 1) throw std::invalid_argument("MPF's seeds per walk must be at least 1");
  WalkSetResult r;
  r.mpf_seeds = mpf_seeds;
  r.mpf_first_seed = variants.empty() ? 1 : variants.front().mpf.filter.seed;
  r.walks = std::move(walks);
  r.scores.assign(variants.size(), std::vector<WalkScore>(r.walks.size()));
  const std::vector<std::optional<std::size_t>> repeats = find_repeated_walks(r.walks);
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex lock;
  auto worker = [&] {
    for (std::size_t i = next++; i < r.walks.size(); i = next++) {
      if (progress.cancel && progress.cancel->load()) return;
      std::vector<WalkScore> s = evaluate_walk(i, r.walks[i], variants, progress, auto_plan, mpf_seeds, brought);
      const std::lock_guard guard(lock);
      for (std::size_t v = 0; v < variants.size(); ++v) {
        r.scores[v][i] = std::move(s[v]);
        r.scores[v][i].repeats = repeats[i];
      }
      ++done;
      if (progress.walk_done) progress.walk_done(done, r.walks.size(), r.walks[i]);
    }
  };
  const std::size_t threads_n = std::clamp<std::size_t>(jobs, 1, std::max<std::size_t>(1, r.walks.size()));
  std::vector<std::thread> threads;
  for (std::size_t t = 1; t < threads_n; ++t) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  r.cancelled = progress.cancel && progress.cancel->load();
  return r;
}

}  // namespace headway
