// SPDX-License-Identifier: GPL-3.0-or-later
// MPF's systematic resampling of the particles by weight.
#include "headway/mapmatching/particle_filter.hpp"

#include <algorithm>

namespace headway {

void MapMatchingFilter::resample() {
  const std::size_t n = particles_.size();
  scratch_.resize(n);
  scratch_parent_.resize(n);
  scratch_flag_.resize(n);
  const double step = 1.0 / static_cast<double>(n);
  double u = rng_.uniform() * step, cumulative = 0.0;
  std::size_t j = 0;
  for (std::size_t i = 0; i < n; ++i) {
    cumulative += particles_[i].weight;
    while (j < n && u < cumulative) {
      scratch_[j] = particles_[i];
      scratch_[j].weight = step;
      scratch_parent_[j] = parent_[i];
      scratch_flag_[j] = in_estimate_[i];
      u += step;
      ++j;
    }
  }
  for (; j < n; ++j) {  // rounding left the last few: the last live particle
    auto last = std::find_if(particles_.rbegin(), particles_.rend(), [](const Particle& p) { return p.weight > 0.0; });
    scratch_[j] = *last;
    scratch_[j].weight = step;
    const auto i = static_cast<std::size_t>(particles_.rend() - last) - 1;
    scratch_parent_[j] = parent_[i];
    scratch_flag_[j] = in_estimate_[i];
  }
  particles_.swap(scratch_);
  parent_.swap(scratch_parent_);
  in_estimate_.swap(scratch_flag_);
}

}  // namespace headway
