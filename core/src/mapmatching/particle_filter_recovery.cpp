// SPDX-License-Identifier: GPL-3.0-or-later
// MPF's recovery when every particle died: a cloud drawn again around the previous step's survivors.
#include "headway/mapmatching/particle_filter.hpp"

namespace headway {

void MapMatchingFilter::reseed(double spread_m, double offset_sd_deg) {
  // Survivors drawn by weight (systematically), each moved by the spread unless that crosses a wall.
  const std::size_t n = survivors_.size();
  double total = 0.0;
  for (const Particle& p : survivors_) total += p.weight > 0.0 ? p.weight : 0.0;
  const double step = total / static_cast<double>(n);
  double u = rng_.uniform() * step, cumulative = 0.0;
  std::size_t j = 0;
  for (std::size_t i = 0; i < n && j < n; ++i) {
    if (!(survivors_[i].weight > 0.0)) continue;
    cumulative += survivors_[i].weight;
    while (j < n && u < cumulative) {
      Particle p = survivors_[i];
      // Every way: a cloud that overshot (a stride longer than the walker's) is drawn back too. A wall
      // the walk goes through (a door missing from the plan) is left to recovery_patience.
      const double x = p.x_m + spread_m * rng_.normal(), y = p.y_m + spread_m * rng_.normal();
      anchor_[j] = {p.x_m, p.y_m};
      if (!walls_.crosses(p.x_m, p.y_m, x, y)) {
        p.x_m = x;
        p.y_m = y;
      }
      p.offset_deg += offset_sd_deg * rng_.normal();
      p.weight = 1.0 / static_cast<double>(n);
      before_[j] = p;
      parent_[j] = static_cast<std::uint32_t>(i);
      u += step;
      ++j;
    }
  }
  for (; j < n; ++j) {  // rounding: copies of the first
    before_[j] = before_[0];
    anchor_[j] = anchor_[0];
    parent_[j] = parent_[0];
  }
}

}  // namespace headway
