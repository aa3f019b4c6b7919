// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/metrics/metrics.hpp"

#include <algorithm>
#include <cmath>

#include "headway/base/angles.hpp"

namespace headway {

ErrorStats error_stats(std::vector<double> e) {
  ErrorStats s;
  s.count = e.size();
  if (e.empty()) return s;
  std::sort(e.begin(), e.end());
  const auto n = static_cast<double>(e.size());
  double sum = 0.0, sq = 0.0;
  for (double v : e) {
    sum += v;
    sq += v * v;
  }
  s.min = e.front();
  s.max = e.back();
  s.mean = sum / n;
  s.rmse = std::sqrt(sq / n);
  double var = 0.0;
  for (double v : e) var += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(var / n);
  s.p75 = quantile_of_sorted(e, 0.75);
  return s;
}

double quantile_of_sorted(std::span<const double> e, double q) {
  if (e.empty()) return std::nan("");
  const double rank = std::clamp(q, 0.0, 1.0) * static_cast<double>(e.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, e.size() - 1);
  return e[lo] + (rank - static_cast<double>(lo)) * (e[hi] - e[lo]);
}

std::optional<double> error_growth_m_per_100m(std::span<const double> errors_m, std::span<const double> walked_m) {
  constexpr double kLeastWalkedM = 10.0;
  const std::size_t n = std::min(errors_m.size(), walked_m.size());
  if (n < 2 || !(walked_m[n - 1] >= kLeastWalkedM)) return std::nullopt;
  double de = 0.0, dd = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    de += walked_m[i] * errors_m[i];
    dd += walked_m[i] * walked_m[i];
  }
  return 100.0 * de / dd;
}

std::vector<double> truth_walked_m(std::span<const TruthPoint> truth, double t0_s) {
  std::vector<double> out;
  double walked = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (i > 0) walked += std::hypot(truth[i].x_m - truth[i - 1].x_m, truth[i].y_m - truth[i - 1].y_m);
    if (truth[i].t_s > t0_s) out.push_back(walked);
  }
  return out;
}

TimedTrack timed_track(const PdrResult& pdr, const Track& track) {
  TimedTrack t;
  t.t_s.push_back(pdr.start_time_s);
  t.x_m.push_back(pdr.start_x_m);
  t.y_m.push_back(pdr.start_y_m);
  for (std::size_t i = 0; i < pdr.steps.size(); ++i) {
    if (!pdr.steps[i].integrated) continue;
    t.t_s.push_back(pdr.steps[i].t_s);
    t.x_m.push_back(track.x_m[i]);
    t.y_m.push_back(track.y_m[i]);
  }
  return t;
}

std::pair<double, double> position_at(const TimedTrack& tr, double t_s) {
  if (tr.t_s.empty()) return {0.0, 0.0};
  if (t_s <= tr.t_s.front()) return {tr.x_m.front(), tr.y_m.front()};
  if (t_s >= tr.t_s.back()) return {tr.x_m.back(), tr.y_m.back()};
  const auto it = std::upper_bound(tr.t_s.begin(), tr.t_s.end(), t_s);
  const auto j = static_cast<std::size_t>(it - tr.t_s.begin());
  const double span = tr.t_s[j] - tr.t_s[j - 1];
  const double f = span > 0.0 ? (t_s - tr.t_s[j - 1]) / span : 1.0;
  return {tr.x_m[j - 1] + f * (tr.x_m[j] - tr.x_m[j - 1]), tr.y_m[j - 1] + f * (tr.y_m[j] - tr.y_m[j - 1])};
}

std::vector<double> position_errors_m(const TimedTrack& track, std::span<const TruthPoint> truth) {
  std::vector<double> e;
  if (track.t_s.empty()) return e;
  for (const TruthPoint& p : truth) {
    if (p.t_s <= track.t_s.front()) continue;  // the start point: its error is zero by construction
    const auto [x, y] = position_at(track, p.t_s);
    e.push_back(std::hypot(x - p.x_m, y - p.y_m));
  }
  return e;
}

std::vector<SegmentHeadingError> segment_heading_errors(const HeadingMethodsResult& r,
                                                        std::span<const double> heading_deg) {
  std::vector<SegmentHeadingError> out;
  for (std::size_t k = 0; k < r.segments.size(); ++k) {
    const StraightSegment& seg = r.segments[k];
    if (!seg.fitted) continue;
    SegmentHeadingError e;
    e.segment = k;
    e.direction_deg = *seg.direction_deg;
    double sum = 0.0;
    e.min_abs_deg = 1e300;
    for (std::size_t i = seg.first_step; i <= seg.last_step; ++i) {
      const double err = std::abs(angle_diff(heading_deg[i], e.direction_deg));
      sum += err;
      e.max_abs_deg = std::max(e.max_abs_deg, err);
      e.min_abs_deg = std::min(e.min_abs_deg, err);
      ++e.steps;
    }
    e.mean_abs_deg = sum / static_cast<double>(e.steps);
    out.push_back(e);
  }
  return out;
}

std::vector<double> heading_errors_vs_truth_deg(const PdrResult& pdr, std::span<const TruthPoint> truth,
                                                std::span<const double> heading_deg, double margin_s, double min_leg_m) {
  std::vector<double> out;
  if (truth.size() < 2 || heading_deg.size() != pdr.steps.size()) return out;
  std::size_t leg = 0;  // truth[leg] → truth[leg + 1] holds the step's time
  for (std::size_t i = 0; i < pdr.steps.size(); ++i) {
    const Step& s = pdr.steps[i];
    if (!s.integrated) continue;
    const double t = s.t_peak_s;
    while (leg + 1 < truth.size() && truth[leg + 1].t_s < t) ++leg;
    if (leg + 1 >= truth.size() || truth[leg].t_s > t) continue;
    const TruthPoint &a = truth[leg], &b = truth[leg + 1];
    if (t - a.t_s < margin_s || b.t_s - t < margin_s) continue;
    const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
    if (std::hypot(dx, dy) < min_leg_m) continue;
    const double bearing = wrap360(rad_to_deg(std::atan2(dx, dy)));
    out.push_back(std::abs(angle_diff(heading_deg[i], bearing)));
  }
  return out;
}

}  // namespace headway
