// SPDX-License-Identifier: GPL-3.0-or-later
// MPF's smoother: each step's positions and parent slots, settled where the lineages meet, and the
// track traced back through them.
#include "headway/mapmatching/particle_filter.hpp"

#include <algorithm>
#include <cmath>

namespace headway {

void MapMatchingFilter::record() {
  if (!o_.smoother) return;
  History h;
  if (!spare_.empty()) {
    h = std::move(spare_.back());
    spare_.pop_back();
  }
  const std::size_t n = particles_.size();
  h.x.resize(n);
  h.y.resize(n);
  h.parent.assign(parent_.begin(), parent_.end());
  for (std::size_t i = 0; i < n; ++i) {
    h.x[i] = static_cast<float>(particles_[i].x_m);
    h.y[i] = static_cast<float>(particles_[i].y_m);
  }
  hist_.push_back(std::move(h));
  if (hist_.size() >= next_prune_) {
    // Tried again 64 steps after a prune that settled something, else when the history has doubled:
    // a stretch without resampling (no lineage meets another) costs a whole trace back each time.
    next_prune_ = prune() ? hist_.size() + 64 : 2 * hist_.size();
  }
}

bool MapMatchingFilter::prune() {
  // Trace the live slots' lineages back; once they meet in one slot, every step before is settled.
  const std::size_t n = particles_.size();
  std::vector<std::uint32_t> set, next;
  std::vector<char> mark(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (particles_[i].weight > 0.0) set.push_back(static_cast<std::uint32_t>(i));
  std::size_t k = hist_.size();  // set: slots of record k − 1
  while (k > 1 && set.size() > 1) {
    const History& h = hist_[k - 1];
    next.clear();
    for (std::uint32_t i : set) {
      const std::uint32_t p = h.parent[i];
      if (!mark[p]) {
        mark[p] = 1;
        next.push_back(p);
      }
    }
    for (std::uint32_t p : next) mark[p] = 0;
    set.swap(next);
    --k;
  }
  if (set.size() != 1 || k < 2) return false;
  // Records [0, k − 1) are settled by the single slot set[0] of record k − 1 (the last one kept).
  std::vector<double> x(k - 1), y(k - 1);
  std::uint32_t s = hist_[k - 1].parent[set[0]];
  for (std::size_t r = k - 1; r-- > 0;) {
    x[r] = hist_[r].x[s];
    y[r] = hist_[r].y[s];
    s = hist_[r].parent[s];
  }
  settled_x_.insert(settled_x_.end(), x.begin(), x.end());
  settled_y_.insert(settled_y_.end(), y.begin(), y.end());
  for (std::size_t r = 0; r + 1 < k; ++r) {
    spare_.push_back(std::move(hist_.front()));
    hist_.pop_front();
  }
  if (spare_.size() > 8) spare_.resize(8);
  return true;
}

void MapMatchingFilter::smoothed_track(std::vector<double>& x_m, std::vector<double>& y_m) const {
  x_m.clear();
  y_m.clear();
  if (!o_.smoother) return;
  const std::size_t n = particles_.size();
  x_m = settled_x_;
  y_m = settled_y_;
  const std::size_t first = x_m.size();
  x_m.resize(first + hist_.size());
  y_m.resize(first + hist_.size());
  if (!o_.smoother_mean) {
    std::size_t best = n;
    double best_d = INFINITY;
    for (std::size_t i = 0; i < n; ++i) {
      if (!(particles_[i].weight > 0.0) || !in_estimate_[i]) continue;
      const double d = std::hypot(particles_[i].x_m - est_x_, particles_[i].y_m - est_y_);
      if (d < best_d) best_d = d, best = i;
    }
    if (best == n) best = 0;
    std::uint32_t s = static_cast<std::uint32_t>(best);
    for (std::size_t r = hist_.size(); r-- > 0;) {
      x_m[first + r] = hist_[r].x[s];
      y_m[first + r] = hist_[r].y[s];
      s = hist_[r].parent[s];
    }
  } else {
    std::vector<double> w(n, 0.0), prev(n, 0.0);
    for (std::size_t i = 0; i < n; ++i)
      if (particles_[i].weight > 0.0 && in_estimate_[i]) w[i] = particles_[i].weight;
    for (std::size_t r = hist_.size(); r-- > 0;) {
      double sx = 0.0, sy = 0.0, sw = 0.0;
      std::fill(prev.begin(), prev.end(), 0.0);
      for (std::size_t i = 0; i < n; ++i) {
        if (!(w[i] > 0.0)) continue;
        sx += w[i] * hist_[r].x[i];
        sy += w[i] * hist_[r].y[i];
        sw += w[i];
        prev[hist_[r].parent[i]] += w[i];
      }
      x_m[first + r] = sw > 0.0 ? sx / sw : est_x_;
      y_m[first + r] = sw > 0.0 ? sy / sw : est_y_;
      w.swap(prev);
    }
  }
  for (std::size_t i = 0; i < x_m.size() && i < integrated_.size(); ++i) {
    if (!integrated_[i]) {
      x_m[i] = start_x_;
      y_m[i] = start_y_;
    }
  }
}

}  // namespace headway
