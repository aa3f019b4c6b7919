// SPDX-License-Identifier: GPL-3.0-or-later
// MPF's estimate after a step: the weights normalised, the live particles' clusters, the mean of the heaviest.
#include "headway/mapmatching/particle_filter.hpp"

#include <algorithm>
#include <cmath>

#include "headway/base/angles.hpp"

namespace headway {

namespace {

constexpr std::size_t kMaxGridCells = 1u << 16;

// The live particles' total weight and bounding box.
struct LiveCloud {
  double total_weight = 0.0;
  double lo_x_m = INFINITY, hi_x_m = -INFINITY, lo_y_m = INFINITY, hi_y_m = -INFINITY;
};

// The grid the clusters are found on: cells cluster_cell_m wide over the live cloud, doubled
// until there are at most kMaxGridCells.
struct ClusterGrid {
  double lo_x_m = 0.0, lo_y_m = 0.0, cell_m = 0.0;
  std::size_t nx = 1, ny = 1;
  std::size_t cell_of(const Particle& p) const {
    const auto cx = std::min(nx - 1, static_cast<std::size_t>((p.x_m - lo_x_m) / cell_m));
    const auto cy = std::min(ny - 1, static_cast<std::size_t>((p.y_m - lo_y_m) / cell_m));
    return cy * nx + cx;
  }
};

// Weighted sums over the particles in the estimate: position, the step headings' sine and cosine.
struct WeightedSums {
  double x = 0.0, y = 0.0, sin = 0.0, cos = 0.0, weight = 0.0;
};

LiveCloud live_cloud(const std::vector<Particle>& particles) {
  LiveCloud c;
  for (const Particle& p : particles) {
    if (!(p.weight > 0.0)) continue;
    c.total_weight += p.weight;
    c.lo_x_m = std::min(c.lo_x_m, p.x_m);
    c.hi_x_m = std::max(c.hi_x_m, p.x_m);
    c.lo_y_m = std::min(c.lo_y_m, p.y_m);
    c.hi_y_m = std::max(c.hi_y_m, p.y_m);
  }
  return c;
}

// The weights divided by their total; the effective sample size and the alternative heading's share into info.
void normalise_weights(std::vector<Particle>& particles, double total_weight, MapMatchingStepInfo& info) {
  double sq = 0.0;
  for (Particle& p : particles) {
    p.weight /= total_weight;
    sq += p.weight * p.weight;
    if (p.source == 1) info.alternative_weight += p.weight;
  }
  info.ess = 1.0 / sq;
}

ClusterGrid cluster_grid(const LiveCloud& cloud, double cell_m) {
  ClusterGrid g;
  g.lo_x_m = cloud.lo_x_m;
  g.lo_y_m = cloud.lo_y_m;
  g.cell_m = cell_m;
  auto cells = [&](double c) {
    g.nx = static_cast<std::size_t>((cloud.hi_x_m - cloud.lo_x_m) / c) + 1;
    g.ny = static_cast<std::size_t>((cloud.hi_y_m - cloud.lo_y_m) / c) + 1;
  };
  cells(g.cell_m);
  while (g.nx * g.ny > kMaxGridCells) {
    g.cell_m *= 2.0;
    cells(g.cell_m);
  }
  return g;
}

// Gives `label` to the occupied, unlabelled cells connected to c0 through their 8 neighbours.
void flood_cluster(const ClusterGrid& g, std::vector<int>& cell_label, std::size_t c0, int label,
                   std::vector<std::size_t>& stack) {
  cell_label[c0] = label;
  stack.assign(1, c0);
  while (!stack.empty()) {
    const std::size_t c = stack.back();
    stack.pop_back();
    const auto cx = static_cast<long>(c % g.nx), cy = static_cast<long>(c / g.nx);
    for (long dy = -1; dy <= 1; ++dy)
      for (long dx = -1; dx <= 1; ++dx) {
        const long x = cx + dx, y = cy + dy;
        if (x < 0 || y < 0 || x >= static_cast<long>(g.nx) || y >= static_cast<long>(g.ny)) continue;
        const auto n = static_cast<std::size_t>(y) * g.nx + static_cast<std::size_t>(x);
        if (cell_label[n] == -2) {
          cell_label[n] = label;
          stack.push_back(n);
        }
      }
  }
}

// Each cell's cluster (-1 empty, ≥ 0 the cluster: occupied cells connected through their 8
// neighbours); returns the number of clusters.
int label_clusters(const ClusterGrid& g, const std::vector<Particle>& particles, std::vector<int>& cell_label) {
  cell_label.assign(g.nx * g.ny, -1);  // -1 empty, -2 occupied and not labelled, ≥ 0 the cluster
  for (const Particle& p : particles)
    if (p.weight > 0.0) cell_label[g.cell_of(p)] = -2;
  int label = 0;
  std::vector<std::size_t> stack;
  for (std::size_t c0 = 0; c0 < cell_label.size(); ++c0) {
    if (cell_label[c0] != -2) continue;
    flood_cluster(g, cell_label, c0, label, stack);
    ++label;
  }
  return label;
}

int heaviest_cluster(const ClusterGrid& g, const std::vector<Particle>& particles, const std::vector<int>& cell_label,
                     int clusters) {
  std::vector<double> weight(static_cast<std::size_t>(clusters), 0.0);
  for (const Particle& p : particles)
    if (p.weight > 0.0) weight[static_cast<std::size_t>(cell_label[g.cell_of(p)])] += p.weight;
  return static_cast<int>(std::max_element(weight.begin(), weight.end()) - weight.begin());
}

WeightedSums weighted_sums(const std::vector<Particle>& particles, const std::vector<double>& step_heading_deg,
                           const std::vector<char>& in_estimate) {
  WeightedSums s;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (!in_estimate[i]) continue;
    const Particle& p = particles[i];
    s.x += p.weight * p.x_m;
    s.y += p.weight * p.y_m;
    s.sin += p.weight * std::sin(deg_to_rad(step_heading_deg[i]));
    s.cos += p.weight * std::cos(deg_to_rad(step_heading_deg[i]));
    s.weight += p.weight;
  }
  return s;
}

// The weighted sd of the live particles' distance to the estimate.
double weighted_spread_m(const std::vector<Particle>& particles, double x_m, double y_m) {
  double spread = 0.0;
  for (const Particle& p : particles) {
    if (p.weight > 0.0) spread += p.weight * ((p.x_m - x_m) * (p.x_m - x_m) + (p.y_m - y_m) * (p.y_m - y_m));
  }
  return std::sqrt(spread);
}

}  // namespace

void MapMatchingFilter::estimate(MapMatchingStepInfo& info) {
  const LiveCloud cloud = live_cloud(particles_);
  normalise_weights(particles_, cloud.total_weight, info);
  // Clusters: occupied cells of a grid over the live particles; the estimate is the heaviest's mean.
  const double cell_m = o_.cluster_cell_m;
  info.clusters = 1;
  const bool one_block =  // within 2 × 2 cells: connected
      cloud.hi_x_m - cloud.lo_x_m < cell_m && cloud.hi_y_m - cloud.lo_y_m < cell_m;
  if (!one_block) {
    const ClusterGrid grid = cluster_grid(cloud, cell_m);
    const int clusters = label_clusters(grid, particles_, cell_label_);
    info.clusters = static_cast<std::uint32_t>(clusters);
    const int heaviest = clusters > 1 ? heaviest_cluster(grid, particles_, cell_label_, clusters) : 0;
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      const Particle& p = particles_[i];
      in_estimate_[i] = p.weight > 0.0 && !(clusters > 1 && cell_label_[grid.cell_of(p)] != heaviest);
    }
  } else {
    for (std::size_t i = 0; i < particles_.size(); ++i) in_estimate_[i] = particles_[i].weight > 0.0;
  }
  const WeightedSums s = weighted_sums(particles_, step_heading_, in_estimate_);
  // The whole cloud's weights sum to 1 already; a cluster's mean is divided by the cluster's weight.
  est_x_ = one_block ? s.x : s.x / s.weight;
  est_y_ = one_block ? s.y : s.y / s.weight;
  est_heading_ = wrap360(rad_to_deg(std::atan2(s.sin, s.cos)));
  info.spread_m = weighted_spread_m(particles_, est_x_, est_y_);
}
}  // namespace headway
