// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/evaluation/set_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <random>
#include <stdexcept>

namespace headway {

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

Cdf empirical_cdf(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  Cdf c;
  c.value = values;
  c.fraction.resize(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    c.fraction[i] = static_cast<double>(i + 1) / static_cast<double>(values.size());
  }
  return c;
}

MeanInterval bootstrap_group_mean(std::span<const double> values, std::span<const std::string> groups,
                                  std::size_t resamples, std::uint64_t seed) {
  if (values.size() != groups.size()) throw std::invalid_argument("bootstrap: values and groups differ in length");
  if (values.empty()) throw std::invalid_argument("bootstrap: no values");
  // Per group: the sum of its values and their count.
  std::vector<std::string> names;
  std::vector<double> sum;
  std::vector<double> count;
  for (std::size_t i = 0; i < values.size(); ++i) {
    auto it = std::find(names.begin(), names.end(), groups[i]);
    std::size_t g = static_cast<std::size_t>(it - names.begin());
    if (it == names.end()) {
      names.push_back(groups[i]);
      sum.push_back(0.0);
      count.push_back(0.0);
    }
    sum[g] += values[i];
    count[g] += 1.0;
  }
  MeanInterval r;
  r.groups = names.size();
  double total = 0.0;
  for (double v : values) total += v;
  r.mean = total / static_cast<double>(values.size());
  r.resamples = resamples;
  if (resamples == 0) {
    r.low = r.high = r.mean;
    return r;
  }
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, names.size() - 1);
  std::vector<double> means(resamples);
  for (std::size_t b = 0; b < resamples; ++b) {
    double s = 0.0, n = 0.0;
    for (std::size_t k = 0; k < names.size(); ++k) {
      const std::size_t g = pick(rng);
      s += sum[g];
      n += count[g];
    }
    means[b] = s / n;
  }
  std::sort(means.begin(), means.end());
  auto quantile = [&](double q) {
    const double pos = q * static_cast<double>(resamples - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const std::size_t hi = std::min(lo + 1, resamples - 1);
    return means[lo] + (pos - static_cast<double>(lo)) * (means[hi] - means[lo]);
  };
  r.low = quantile(0.025);
  r.high = quantile(0.975);
  return r;
}

MeanInterval bootstrap_mean(std::span<const double> values, std::span<const std::string> groups, std::size_t resamples,
                            std::uint64_t seed) {
  const std::size_t distinct = std::set<std::string>(groups.begin(), groups.end()).size();
  if (distinct >= kLeastBootstrapGroups) return bootstrap_group_mean(values, groups, resamples, seed);
  std::vector<std::string> each(values.size());
  for (std::size_t i = 0; i < each.size(); ++i) each[i] = std::to_string(i);
  MeanInterval r = bootstrap_group_mean(values, each, resamples, seed);
  r.groups = distinct;
  r.walks_resampled = true;
  return r;
}

double balanced_mean(std::span<const double> score, std::span<const std::string> datasets, const std::vector<bool>& use) {
  std::map<std::string, std::pair<double, double>> per;  // dataset -> sum, count
  for (std::size_t w = 0; w < score.size(); ++w) {
    if (!use[w] || std::isnan(score[w])) continue;
    auto& [s, n] = per[datasets[w]];
    s += score[w];
    n += 1.0;
  }
  if (per.empty()) return std::numeric_limits<double>::quiet_NaN();
  double total = 0.0;
  for (const auto& [name, sn] : per) total += sn.first / sn.second;
  return total / static_cast<double>(per.size());
}

CrossValidation leave_one_group_out(const std::vector<std::vector<double>>& score, std::span<const std::string> groups,
                                    std::span<const std::string> datasets) {
  if (score.empty()) throw std::invalid_argument("cross-validation: no candidates");
  const std::size_t walks = groups.size();
  if (datasets.size() != walks) throw std::invalid_argument("cross-validation: groups and datasets differ in length");
  for (const auto& s : score) {
    if (s.size() != walks) throw std::invalid_argument("cross-validation: a candidate's scores differ in length");
  }
  auto best_over = [&](const std::vector<bool>& use, std::vector<double>* criterion) {
    std::size_t best = 0;
    double best_value = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < score.size(); ++c) {
      const double v = balanced_mean(score[c], datasets, use);
      if (criterion) criterion->push_back(v);
      if (!std::isnan(v) && v < best_value) {
        best_value = v;
        best = c;
      }
    }
    return best;
  };
  CrossValidation cv;
  cv.in_sample_best = best_over(std::vector<bool>(walks, true), &cv.criterion);
  cv.in_sample_walk_score = score[cv.in_sample_best];
  cv.walk_score.assign(walks, std::numeric_limits<double>::quiet_NaN());
  std::vector<std::string> order;
  for (const std::string& g : groups) {
    if (std::find(order.begin(), order.end(), g) == order.end()) order.push_back(g);
  }
  for (const std::string& g : order) {
    std::vector<bool> train(walks);
    for (std::size_t w = 0; w < walks; ++w) train[w] = groups[w] != g;
    const std::size_t chosen = best_over(train, nullptr);
    cv.folds.push_back({g, chosen});
    for (std::size_t w = 0; w < walks; ++w) {
      if (!train[w]) cv.walk_score[w] = score[chosen][w];
    }
  }
  return cv;
}

}  // namespace headway
