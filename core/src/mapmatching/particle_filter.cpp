// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/mapmatching/particle_filter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "headway/base/angles.hpp"

namespace headway {

namespace {
constexpr int kWidenings = 3;              // ×2, ×4, ×8
constexpr int kQuietSteps = 10;            // steps without a recovery that end a run of them
constexpr std::size_t kMaxGridCells = 1u << 16;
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
    : walls_(walls), length_m_(length_m), heading_deg_(heading_deg), alternative_deg_(alternative_heading_deg),
      integrated_(std::move(integrated)), start_x_(start_x_m), start_y_(start_y_m), o_(options), rng_(options.seed) {
  if (length_m_.size() != heading_deg_.size() || integrated_.size() != length_m_.size()) {
    throw std::invalid_argument("map matching: step lengths, headings and flags differ in number");
  }
  if (!alternative_deg_.empty() && alternative_deg_.size() != heading_deg_.size()) {
    throw std::invalid_argument("map matching: the alternative heading and the steps differ in number");
  }
  if (!(o_.alternative_share >= 0.0 && o_.alternative_share <= 1.0)) {
    throw std::invalid_argument("map matching: the alternative heading's share must be between 0 and 1");
  }
  if (!(o_.alternative_share > 0.0)) alternative_deg_ = {};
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
    if (!alternative_deg_.empty()) p.source = rng_.uniform() < o_.alternative_share ? 1 : 0;
  }
  est_x_ = start_x_;
  est_y_ = start_y_;
  step_heading_.assign(particles_.size(), 0.0);
  parent_.resize(particles_.size());
  anchor_.resize(particles_.size());
  in_estimate_.assign(particles_.size(), 1);
}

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
