// SPDX-License-Identifier: GPL-3.0-or-later
// MPF's move of every live particle by one step, and the walls that kill the moves crossing them.
#include "headway/mapmatching/particle_filter.hpp"

#include <algorithm>
#include <cmath>

#include "headway/base/angles.hpp"

namespace headway {

std::uint32_t MapMatchingFilter::move_all(double widen, bool ignore_walls, bool from_anchor) {
  const double length = length_m_[next_];
  const double headings[2] = {heading_deg_[next_], alternative_deg_.empty() ? heading_deg_[next_] : alternative_deg_[next_]};
  const double jitter = widen * o_.heading_jitter_sd_deg, drift = widen * o_.heading_drift_sd_deg;
  const double length_jitter = widen * o_.length_jitter, scale_drift = widen * o_.length_scale_drift;
  killed_.clear();
  moves_.resize(particles_.size());
  double lo_x = INFINITY, hi_x = -INFINITY, lo_y = INFINITY, hi_y = -INFINITY;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const Particle& from = before_[i];
    Particle& p = particles_[i];
    p = from;
    if (!(from.weight > 0.0)) continue;
    p.offset_deg += drift * rng_.normal();
    p.scale = std::clamp(p.scale + scale_drift * rng_.normal(), min_scale_, max_scale_);
    const double h = headings[p.source] + p.offset_deg + jitter * rng_.normal();
    const double l = std::max(0.0, length * p.scale * (1.0 + length_jitter * rng_.normal()));
    const double hr = deg_to_rad(h);
    const double x = from.x_m + l * std::sin(hr), y = from.y_m + l * std::cos(hr);
    step_heading_[i] = h;
    moves_[i] = {from.x_m, from.y_m, x, y};
    lo_x = std::min({lo_x, from.x_m, x});
    hi_x = std::max({hi_x, from.x_m, x});
    lo_y = std::min({lo_y, from.y_m, y});
    hi_y = std::max({hi_y, from.y_m, y});
  }
  // One R-tree query for the whole cloud; when it finds only a few edges (the cloud is in a
  // corridor), every move is tested against those, else each move asks the tree itself. Both give
  // the same answer: the same exact test on every edge whose box meets the move's.
  near_.clear();
  if (!ignore_walls && lo_x <= hi_x) walls_.edges_near(lo_x, lo_y, hi_x, hi_y, near_);
  const bool few = near_.size() <= 24;
  std::uint32_t died = 0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    Particle& p = particles_[i];
    if (!(before_[i].weight > 0.0)) continue;
    const auto& m = moves_[i];
    bool hit = false;
    if (!ignore_walls && !near_.empty()) {
      if (few) {
        const double mx0 = std::min(m[0], m[2]), mx1 = std::max(m[0], m[2]);
        const double my0 = std::min(m[1], m[3]), my1 = std::max(m[1], m[3]);
        for (const auto& e : near_) {
          if (std::max(e[0], e[2]) < mx0 || std::min(e[0], e[2]) > mx1 || std::max(e[1], e[3]) < my0 ||
              std::min(e[1], e[3]) > my1) {
            continue;
          }
          if (segments_intersect(m[0], m[1], m[2], m[3], e[0], e[1], e[2], e[3])) {
            hit = true;
            break;
          }
        }
      } else {
        hit = walls_.crosses(m[0], m[1], m[2], m[3]);
      }
      // A re-seeded particle's lineage goes from its survivor straight to the step's end: that too.
      if (!hit && from_anchor) hit = walls_.crosses(anchor_[i][0], anchor_[i][1], m[2], m[3]);
    }
    if (hit) {
      p.weight = 0.0;
      killed_.push_back(m);
      ++died;
      continue;
    }
    p.x_m = m[2];
    p.y_m = m[3];
  }
  return died;
}

}  // namespace headway
