// SPDX-License-Identifier: GPL-3.0-or-later
// MPF's estimate after a step: the weights normalised, the live particles' clusters, the mean of the heaviest.
#include "headway/mapmatching/particle_filter.hpp"

#include <algorithm>
#include <cmath>

#include "headway/base/angles.hpp"

namespace headway {

namespace {
constexpr std::size_t kMaxGridCells = 1u << 16;
}  // namespace

void MapMatchingFilter::estimate(MapMatchingStepInfo& info) {
  double total = 0.0, sq = 0.0;
  double lo_x = INFINITY, hi_x = -INFINITY, lo_y = INFINITY, hi_y = -INFINITY;
  for (const Particle& p : particles_) {
    if (!(p.weight > 0.0)) continue;
    total += p.weight;
    lo_x = std::min(lo_x, p.x_m);
    hi_x = std::max(hi_x, p.x_m);
    lo_y = std::min(lo_y, p.y_m);
    hi_y = std::max(hi_y, p.y_m);
  }
  for (Particle& p : particles_) {
    p.weight /= total;
    sq += p.weight * p.weight;
    if (p.source == 1) info.alternative_weight += p.weight;
  }
  info.ess = 1.0 / sq;
  // Clusters: occupied cells of a grid over the live particles, connected through their 8 neighbours.
  double cell = o_.cluster_cell_m;
  int heaviest = 0;
  info.clusters = 1;
  const bool one_block = hi_x - lo_x < cell && hi_y - lo_y < cell;  // within 2 × 2 cells: connected
  std::size_t nx = 1, ny = 1;
  if (!one_block) {
    auto cells = [&](double c) {
      nx = static_cast<std::size_t>((hi_x - lo_x) / c) + 1;
      ny = static_cast<std::size_t>((hi_y - lo_y) / c) + 1;
    };
    cells(cell);
    while (nx * ny > kMaxGridCells) {
      cell *= 2.0;
      cells(cell);
    }
    cell_label_.assign(nx * ny, -1);  // -1 empty, -2 occupied and not labelled, ≥ 0 the cluster
    auto cell_of = [&](const Particle& p) {
      const auto cx = std::min(nx - 1, static_cast<std::size_t>((p.x_m - lo_x) / cell));
      const auto cy = std::min(ny - 1, static_cast<std::size_t>((p.y_m - lo_y) / cell));
      return cy * nx + cx;
    };
    for (const Particle& p : particles_)
      if (p.weight > 0.0) cell_label_[cell_of(p)] = -2;
    int label = 0;
    std::vector<std::size_t> stack;
    for (std::size_t c0 = 0; c0 < cell_label_.size(); ++c0) {
      if (cell_label_[c0] != -2) continue;
      cell_label_[c0] = label;
      stack.assign(1, c0);
      while (!stack.empty()) {
        const std::size_t c = stack.back();
        stack.pop_back();
        const auto cx = static_cast<long>(c % nx), cy = static_cast<long>(c / nx);
        for (long dy = -1; dy <= 1; ++dy)
          for (long dx = -1; dx <= 1; ++dx) {
            const long x = cx + dx, y = cy + dy;
            if (x < 0 || y < 0 || x >= static_cast<long>(nx) || y >= static_cast<long>(ny)) continue;
            const auto n = static_cast<std::size_t>(y) * nx + static_cast<std::size_t>(x);
            if (cell_label_[n] == -2) {
              cell_label_[n] = label;
              stack.push_back(n);
            }
          }
      }
      ++label;
    }
    info.clusters = static_cast<std::uint32_t>(label);
    if (label > 1) {
      std::vector<double> weight(static_cast<std::size_t>(label), 0.0);
      for (const Particle& p : particles_)
        if (p.weight > 0.0) weight[static_cast<std::size_t>(cell_label_[cell_of(p)])] += p.weight;
      heaviest = static_cast<int>(std::max_element(weight.begin(), weight.end()) - weight.begin());
    }
    // Keep the cell of each particle for the mean below.
    double sx = 0.0, sy = 0.0, ss = 0.0, sc = 0.0, sw = 0.0;
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      const Particle& p = particles_[i];
      in_estimate_[i] = p.weight > 0.0 && !(label > 1 && cell_label_[cell_of(p)] != heaviest);
      if (!in_estimate_[i]) continue;
      sx += p.weight * p.x_m;
      sy += p.weight * p.y_m;
      ss += p.weight * std::sin(deg_to_rad(step_heading_[i]));
      sc += p.weight * std::cos(deg_to_rad(step_heading_[i]));
      sw += p.weight;
    }
    est_x_ = sx / sw;
    est_y_ = sy / sw;
    est_heading_ = wrap360(rad_to_deg(std::atan2(ss, sc)));
  } else {
    double sx = 0.0, sy = 0.0, ss = 0.0, sc = 0.0;
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      const Particle& p = particles_[i];
      in_estimate_[i] = p.weight > 0.0;
      if (!(p.weight > 0.0)) continue;
      sx += p.weight * p.x_m;
      sy += p.weight * p.y_m;
      ss += p.weight * std::sin(deg_to_rad(step_heading_[i]));
      sc += p.weight * std::cos(deg_to_rad(step_heading_[i]));
    }
    est_x_ = sx;
    est_y_ = sy;
    est_heading_ = wrap360(rad_to_deg(std::atan2(ss, sc)));
  }
  double spread = 0.0;
  for (const Particle& p : particles_) {
    if (p.weight > 0.0) spread += p.weight * ((p.x_m - est_x_) * (p.x_m - est_x_) + (p.y_m - est_y_) * (p.y_m - est_y_));
  }
  info.spread_m = std::sqrt(spread);
}

}  // namespace headway
