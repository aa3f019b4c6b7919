// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/evaluation/set_summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace headway {
namespace {

DatasetFigures summarise(const std::string& name, const std::vector<std::size_t>& members,
                         const std::vector<WalkEntry>& walks, const std::vector<WalkScore>& scores,
                         const std::vector<Method>& methods, Method baseline, std::size_t resamples) {
  DatasetFigures d;
  d.dataset = name;
  d.walks = members.size();
  std::vector<std::size_t> scored;  // walks with every method scored
  for (std::size_t w : members) {
    const WalkScore& s = scores[w];
    if (s.repeats) ++d.repeated;
    if (!s.ok) ++d.failed;
    else if (!s.has_methods || std::isnan(s.mean_m(Method::ohd))) ++d.without_truth;
    else scored.push_back(w);
  }
  for (Method m : methods) {
    MethodSetFigures f;
    f.method = m;
    std::vector<double> means;
    std::vector<std::size_t> with_m;  // MPF has no score on walks without walls
    for (std::size_t w : scored) {
      const WalkScore& s = scores[w];
      if (std::isnan(s.mean_m(m))) continue;
      with_m.push_back(w);
      means.push_back(s.mean_m(m));
      const auto& e = s.score(m).position_errors_m;
      f.pooled_errors_m.insert(f.pooled_errors_m.end(), e.begin(), e.end());
      double best = std::numeric_limits<double>::infinity();
      for (Method o : methods) best = std::min(best, s.mean_m(o));
      if (s.mean_m(m) <= best) ++f.best_on;
      const double mine = s.mean_m(m), ohd = s.mean_m(Method::ohd);
      if (mine > kHarmRatio * ohd && mine - ohd > kHarmMetres) {
        ++f.harms;
        f.harmed_walks.push_back({walks[w].name, mine, ohd});
      }
      if (ohd > kHarmRatio * mine && ohd - mine > kHarmMetres) ++f.helps;
    }
    f.walks = means.size();
    if (!means.empty()) {
      double sum = 0.0;
      for (double v : means) sum += v;
      f.mean_of_means_m = sum / static_cast<double>(means.size());
      f.median_of_means_m = median(means);
      std::vector<double> pooled = f.pooled_errors_m;
      std::sort(pooled.begin(), pooled.end());
      f.pooled_p50_m = quantile_of_sorted(pooled, 0.50);
      f.pooled_p75_m = quantile_of_sorted(pooled, 0.75);
      f.pooled_p90_m = quantile_of_sorted(pooled, 0.90);
      f.pooled_p95_m = quantile_of_sorted(pooled, 0.95);
      std::vector<double> growth;
      for (std::size_t w : with_m) {
        if (const auto g = error_growth_m_per_100m(scores[w], m)) growth.push_back(*g);
      }
      f.growth_walks = growth.size();
      if (!growth.empty()) f.median_growth_m_per_100m = median(growth);
      if (m != baseline) {
        std::vector<double> diff;
        std::vector<std::string> groups;
        for (std::size_t w : with_m) {
          if (std::isnan(scores[w].mean_m(baseline))) continue;
          diff.push_back(scores[w].mean_m(m) - scores[w].mean_m(baseline));
          groups.push_back(walks[w].group);
        }
        if (!diff.empty()) f.minus_baseline_m = bootstrap_mean(diff, groups, resamples);
      }
    }
    d.methods.push_back(std::move(f));
  }
  return d;
}

}  // namespace

std::vector<DatasetFigures> summarise_walk_set(const std::vector<WalkEntry>& walks, const std::vector<WalkScore>& scores,
                                               const std::vector<Method>& methods, Method baseline,
                                               std::size_t resamples) {
  std::vector<std::string> names;
  for (const WalkEntry& w : walks) {
    if (std::find(names.begin(), names.end(), w.dataset) == names.end()) names.push_back(w.dataset);
  }
  std::vector<DatasetFigures> out;
  std::vector<std::size_t> all;
  for (const std::string& n : names) {
    std::vector<std::size_t> members;
    for (std::size_t w = 0; w < walks.size(); ++w) {
      if (walks[w].dataset == n) members.push_back(w);
    }
    all.insert(all.end(), members.begin(), members.end());
    out.push_back(summarise(n, members, walks, scores, methods, baseline, resamples));
  }
  if (names.size() > 1) {
    std::sort(all.begin(), all.end());
    out.push_back(summarise("all", all, walks, scores, methods, baseline, resamples));
  }
  return out;
}

}  // namespace headway
