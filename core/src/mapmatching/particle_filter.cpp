// SPDX-License-Identifier: GPL-3.0-or-later
// MPF: the filter's start, one step in its order (move, recover, estimate, resample), the whole walk.
#include "headway/mapmatching/particle_filter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "headway/base/angles.hpp"

namespace headway {

namespace {
constexpr int kWidenings = 3;              // ×2, ×4, ×8
constexpr int kQuietSteps = 10;            // steps without a recovery that end a run of them
constexpr double kMinScale = 0.3, kMaxScale = 2.0;
}  // namespace

const char* track_name(const MapMatchingOptions& o) {
  if (!o.smoother) return "filtered";
  return o.smoother_mean ? "mean" : "lineage";
}

bool set_track(MapMatchingOptions& o, std::string_view name) {
  if (name == "mean" || name == "lineage") {
    o.smoother = true;
    o.smoother_mean = name == "mean";
    return true;
  }
  if (name == "filtered") {
    o.smoother = false;
    return true;
  }
  return false;
}

MapMatchingFilter::MapMatchingFilter(const WallIndex& walls, std::span<const double> length_m,
                                     std::span<const double> heading_deg, std::vector<bool> integrated,
                                     double start_x_m, double start_y_m, const MapMatchingOptions& options,
                                     std::span<const double> alternative_heading_deg)
    : walls_(walls), length_m_(length_m.begin(), length_m.end()), heading_deg_(heading_deg.begin(), heading_deg.end()),
      alternative_deg_(alternative_heading_deg.begin(), alternative_heading_deg.end()),
      integrated_(std::move(integrated)), start_x_(start_x_m), start_y_(start_y_m), o_(options), rng_(options.seed) {
  if (length_m_.size() != heading_deg_.size() || integrated_.size() != length_m_.size()) {
    throw std::invalid_argument("map matching: step lengths, headings and flags differ in number");
  }
  if (!alternative_deg_.empty() && alternative_deg_.size() != heading_deg_.size()) {
    throw std::invalid_argument("map matching: the alternative heading and the steps differ in number");
  }
  with_alternative_ = !alternative_deg_.empty();
  start();
}

MapMatchingFilter::MapMatchingFilter(const WallIndex& walls, double start_x_m, double start_y_m,
                                     const MapMatchingOptions& options, bool with_alternative)
    : walls_(walls), start_x_(start_x_m), start_y_(start_y_m), o_(options), rng_(options.seed),
      with_alternative_(with_alternative) {
  start();
}

void MapMatchingFilter::add_step(double length_m, double heading_deg, bool integrated, double alternative_heading_deg) {
  length_m_.push_back(length_m);
  heading_deg_.push_back(heading_deg);
  integrated_.push_back(integrated);
  if (with_alternative_) alternative_deg_.push_back(alternative_heading_deg);
}

void MapMatchingFilter::start() {
  if (!(o_.alternative_share >= 0.0 && o_.alternative_share <= 1.0)) {
    throw std::invalid_argument("map matching: the alternative heading's share must be between 0 and 1");
  }
  if (!(o_.alternative_share > 0.0)) {
    alternative_deg_.clear();
    with_alternative_ = false;
  }
  if (o_.particle_count == 0) throw std::invalid_argument("map matching: the particle count must be at least 1");
  if (!(o_.cluster_cell_m > 0.0)) throw std::invalid_argument("map matching: the cluster cell must be positive");
  // The scale's prior is a normal truncated at ±scale_limit_sd sd (within [0.3, 2]): a walker whose
  // stride is half what Weinberg's K says is not a hypothesis, yet it is the one that best survives
  // walls (it barely moves), so without the bound the cloud shrinks onto slow particles.
  const double reach = o_.scale_limit_sd > 0.0 ? o_.scale_limit_sd * o_.length_scale_sd : INFINITY;
  min_scale_ = std::max(kMinScale, o_.length_scale_mean - reach);
  max_scale_ = std::min(kMaxScale, o_.length_scale_mean + reach);
  particles_.resize(o_.particle_count);
  const double w = 1.0 / static_cast<double>(o_.particle_count);
  for (Particle& p : particles_) {
    // A start drawn across a wall from the start point is drawn again (the walker is not in the shop).
    p.x_m = start_x_;
    p.y_m = start_y_;
    for (int attempt = 0; attempt < 10; ++attempt) {
      const double x = start_x_ + o_.start_sd_m * rng_.normal(), y = start_y_ + o_.start_sd_m * rng_.normal();
      if (!walls_.crosses(start_x_, start_y_, x, y)) {
        p.x_m = x;
        p.y_m = y;
        break;
      }
    }
    p.offset_deg = o_.heading_offset_sd_deg * rng_.normal();
    p.scale = std::clamp(o_.length_scale_mean + o_.length_scale_sd * rng_.normal(), min_scale_, max_scale_);
    p.weight = w;
    // Without an alternative no number is drawn: the run is the same as before the option.
    if (with_alternative_) p.source = rng_.uniform() < o_.alternative_share ? 1 : 0;
  }
  est_x_ = start_x_;
  est_y_ = start_y_;
  step_heading_.assign(particles_.size(), 0.0);
  parent_.resize(particles_.size());
  anchor_.resize(particles_.size());
  in_estimate_.assign(particles_.size(), 1);
}

MapMatchingStepInfo MapMatchingFilter::advance() {
  MapMatchingStepInfo info;
  if (done()) return info;
  before_ = particles_;
  for (const Particle& p : particles_) info.alive_before += p.weight > 0.0 ? 1u : 0u;
  if (!integrated_[next_]) {  // before the start time: the walker is at the start
    killed_.clear();
    est_x_ = start_x_;
    est_y_ = start_y_;
    double s = 0.0, s2 = 0.0;
    for (const Particle& p : particles_) {
      s += p.weight;
      s2 += p.weight * p.weight;
    }
    info.alive_after = info.alive_before;
    info.ess = s2 > 0.0 ? s * s / s2 : 0.0;
    for (std::size_t i = 0; i < parent_.size(); ++i) parent_[i] = static_cast<std::uint32_t>(i);
    record();
    ++next_;
    return info;
  }
  for (std::size_t i = 0; i < parent_.size(); ++i) parent_[i] = static_cast<std::uint32_t>(i);
  info.died = move_all(1.0, false);
  if (info.died == info.alive_before) {
    // Every particle died: the step again from a cloud drawn around the previous step's survivors
    // (wider at each attempt), with the noise widened; at last the survivors move ignoring the walls.
    survivors_ = before_;
    for (int k = 1; k <= kWidenings + 1; ++k) {
      const bool last = k == kWidenings + 1;
      const double grow = std::ldexp(1.0, k - 1);
      // Re-seeding that must be done again step after step is a wall the walk goes through (a
      // door missing from the plan): after recovery_patience such recoveries, only widen, then ignore the walls.
      const bool reseeding = !last && o_.recovery_spread_m > 0.0 && all_died_run_ < o_.recovery_patience;
      if (reseeding) {
        reseed(o_.recovery_spread_m * grow, o_.recovery_offset_sd_deg * grow);
      } else {
        before_ = survivors_;
        for (std::size_t i = 0; i < parent_.size(); ++i) parent_[i] = static_cast<std::uint32_t>(i);
      }
      const std::uint32_t died = move_all(last ? 1.0 : 2.0 * grow, last, reseeding);
      info.recovery = k;
      if (died < static_cast<std::uint32_t>(particles_.size()) &&
          std::any_of(particles_.begin(), particles_.end(), [](const Particle& p) { return p.weight > 0.0; })) {
        break;
      }
    }
  }
  // Recoveries count as one run until kQuietSteps steps pass without one (a cloud drawn back from
  // a wall reaches it again a few steps later).
  if (info.recovery > 0) {
    ++all_died_run_;
    quiet_steps_ = 0;
  } else if (++quiet_steps_ >= kQuietSteps) {
    all_died_run_ = 0;
  }
  info.alive_after = 0;
  for (const Particle& p : particles_) info.alive_after += p.weight > 0.0 ? 1u : 0u;
  estimate(info);
  if (info.ess < o_.resample_below * static_cast<double>(particles_.size())) {
    resample();
    info.resampled = true;
  }
  record();
  ++next_;
  return info;
}

MapMatchingResult run_map_matching(const WallIndex& walls, std::span<const double> length_m,
                                   std::span<const double> heading_deg, const std::vector<bool>& integrated,
                                   double start_x_m, double start_y_m, const MapMatchingOptions& options,
                                   std::span<const double> alternative_heading_deg) {
  MapMatchingResult r;
  if (walls.empty()) {
    r.warnings.push_back({Severity::warning, {}, 0, "MPF: the plan has no outlines (walls), so there is no map matching"});
    return r;
  }
  MapMatchingFilter f(walls, length_m, heading_deg, integrated, start_x_m, start_y_m, options, alternative_heading_deg);
  const std::size_t n = length_m.size();
  r.x_m.reserve(n);
  r.y_m.reserve(n);
  r.heading_deg.reserve(n);
  r.steps.reserve(n);
  std::size_t first_recovery = n, first_ignored = n;
  while (!f.done()) {
    const std::size_t i = f.step_index();
    const MapMatchingStepInfo info = f.advance();
    if (info.recovery > 0 && info.recovery <= kWidenings) {
      ++r.recovered_steps;
      first_recovery = std::min(first_recovery, i);
    } else if (info.recovery > kWidenings) {
      ++r.walls_ignored_steps;
      first_ignored = std::min(first_ignored, i);
    }
    r.steps.push_back(info);
    r.x_m.push_back(f.estimate_x_m());
    r.y_m.push_back(f.estimate_y_m());
    r.heading_deg.push_back(integrated[i] ? f.estimate_heading_deg() : wrap360(heading_deg[i]));
  }
  r.filtered_x_m = r.x_m;
  r.filtered_y_m = r.y_m;
  if (options.smoother) {
    std::vector<double> sx, sy;
    f.smoothed_track(sx, sy);
    if (sx.size() == n) {
      // The heading stays the forward estimate's (the particles' mean step heading): one lineage's
      // step direction carries that particle's gait jitter.
      r.x_m = std::move(sx);
      r.y_m = std::move(sy);
    }
  }
  if (r.recovered_steps > 0) {
    r.warnings.push_back({Severity::warning, {}, 0,
                          "MPF: every particle hit a wall at " + std::to_string(r.recovered_steps) +
                              " step(s) (the first: step " + std::to_string(first_recovery + 1) +
                              "); recovered from the previous step's survivors with widened noise"});
  }
  if (r.walls_ignored_steps > 0) {
    r.warnings.push_back({Severity::warning, {}, 0,
                          "MPF: at " + std::to_string(r.walls_ignored_steps) + " step(s) (the first: step " +
                              std::to_string(first_ignored + 1) +
                              ") no widening saved a particle; the survivors moved ignoring the walls (a door missing "
                              "from the plan, or the walk leaves it)"});
  }
  return r;
}

}  // namespace headway
