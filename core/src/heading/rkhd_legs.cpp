// SPDX-License-Identifier: GPL-3.0-or-later
// RKHD's legs and the corridors they take (rkhd_legs.hpp).
#include "rkhd_legs.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "headway/base/angles.hpp"
#include "headway/heading/heading_methods.hpp"

namespace headway::rkhd {

double LegEvidence::log_ratio(double nu, double var) const {
  if (share >= 1.0) return 1.0;
  if (share <= 0.0) return -1.0;
  const double log_on = std::log(share) - 0.5 * nu * nu / var - 0.5 * std::log(2.0 * std::numbers::pi * var);
  return log_on - std::log((1.0 - share) / spacing_deg);
}

LegEvidence leg_evidence(std::span<const double> directions, const RobustHeadingOptions& o) {
  return {o.corridor_share, 360.0 / static_cast<double>(std::max<std::size_t>(1, directions.size()))};
}

std::vector<std::optional<double>> first_assignment(const std::vector<Leg>& legs, std::size_t n,
                                                    std::span<const double> directions, const RobustHeadingOptions& o,
                                                    std::size_t* legs_rejected) {
  std::vector<std::optional<double>> out(n);
  const LegEvidence ev = leg_evidence(directions, o);
  const double var = o.leg_sd_deg * o.leg_sd_deg, prior_var = o.prior_sd_offset_deg * o.prior_sd_offset_deg;
  const double step = 0.5, log_free = std::log((1.0 - ev.share) / ev.spacing_deg);
  // A correction beyond the gate would take legs the gate refuses: A is searched within it, its
  // prior normalised over that range.
  const double reach = std::min(o.gate_deg, 0.5 * ev.spacing_deg);
  std::vector<double> offsets, log_mix;
  double prior_sum = 0.0;
  for (double a = -reach; a <= reach; a += step) {
    offsets.push_back(a);
    prior_sum += std::exp(-0.5 * a * a / prior_var);
  }
  double best = -1e300, best_a = 0.0, evidence_max = -1e300;
  for (double a : offsets) {
    double ll = 0.0;
    for (const Leg& leg : legs) {
      const double h = leg.mean_deg + a;
      const double r = log_free + ev.log_ratio(angle_diff(nearest_direction_deg(directions, h), h), var);
      ll += std::max(r, log_free) + std::log1p(std::exp(-std::abs(r - log_free)));
    }
    const double log_prior = -0.5 * a * a / prior_var - std::log(prior_sum);
    log_mix.push_back(ll + log_prior);
    evidence_max = std::max(evidence_max, log_mix.back());
    if (ll + log_prior > best) best = ll + log_prior, best_a = a;
  }
  double sum = 0.0;
  for (double v : log_mix) sum += std::exp(v - evidence_max);
  const double log_evidence = evidence_max + std::log(sum);
  const double log_all_free = static_cast<double>(legs.size()) * std::log(1.0 / ev.spacing_deg);
  const bool corridors = log_evidence > log_all_free;
  for (const Leg& leg : legs) {
    const double h = leg.mean_deg + best_a;
    const double d = nearest_direction_deg(directions, h);
    const double nu = angle_diff(d, h);
    if (corridors && std::abs(nu) < o.gate_deg && ev.log_ratio(nu, var) > 0.0) {
      for (std::size_t i = leg.first; i <= leg.last; ++i) out[i] = d;
    } else {
      ++*legs_rejected;
    }
  }
  return out;
}

std::vector<Leg> legs_of(const Pass& s, const std::vector<bool>& turning, const RobustHeadingOptions& o) {
  const std::size_t n = turning.size();
  std::vector<Leg> legs;
  std::vector<double> h;
  for (std::size_t a = 0; a < n;) {
    if (turning[a]) {
      ++a;
      continue;
    }
    std::size_t b = a;
    while (b + 1 < n && !turning[b + 1] && std::abs(s.x_smooth[b + 1](0) - s.x_smooth[a](0)) < o.leg_bend_deg) ++b;
    h.clear();
    for (std::size_t i = a; i <= b; ++i) h.push_back(s.x_smooth[i](0));
    legs.push_back({a, b, circular_mean(h)});
    a = b + 1;
  }
  return legs;
}

std::vector<std::optional<double>> assign(const Pass& s, const StepInputs& in, const std::vector<bool>& turning,
                                          std::span<const double> directions, const RobustHeadingOptions& o,
                                          std::size_t* legs_rejected) {
  const std::size_t n = turning.size();
  std::vector<std::optional<double>> out(n);
  const double c2 = std::max(1e-6, o.corridor_sd_deg * o.corridor_sd_deg);
  const double vague = 1.0 / (o.prior_sd_offset_deg * o.prior_sd_offset_deg + 4.0 * o.prior_sd_trig_deg * o.prior_sd_trig_deg);
  const LegEvidence ev = leg_evidence(directions, o);
  // The gyro's process variance summed from the first step: between steps j < k it is q_sum[k] − q_sum[j].
  std::vector<double> q_sum(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) q_sum[i] = q_sum[i - 1] + in.process_var[i];
  *legs_rejected = 0;
  for (const Leg& leg : legs_of(s, turning, o)) {
    const std::size_t a = leg.first, b = leg.last;
    const double d = nearest_direction_deg(directions, leg.mean_deg);
    double nu = 0.0;
    for (std::size_t i = a; i <= b; ++i) nu += angle_diff(d, s.x_smooth[i](0));
    nu /= static_cast<double>(b - a + 1);
    // The cavity: the leg's own corridor evidence divided out at its middle. Each matched step's
    // 1/c² reaches the middle through the gyro's process noise between them, 1/(c² + Σ q); divided
    // out whole, as m/c², it would over-subtract on long legs: the cavity would fall below the vague
    // level and the test fall back to the gate alone (on the benchmark set the count through the noise
    // is worth IPIN RKHD 2.34 → 2.11 m, MS 2.99 → 2.96 m, IPIN trial 25 rep. 2's diagonal legs
    // 3.93 → 2.20 m; docs/decisions.md).
    const std::size_t mid = (a + b) / 2;
    const double p_mid = s.p_smooth[mid](0, 0);
    double own = 0.0;
    for (std::size_t i = a; i <= b; ++i) {
      if (!s.matched[i]) continue;
      own += 1.0 / (c2 + std::abs(q_sum[i] - q_sum[mid]));
    }
    const double lambda = 1.0 / p_mid - own;
    bool ok = false;
    if (lambda > vague) {
      const double nu_cav = nu / (lambda * p_mid);
      ok = std::abs(nu_cav) < o.gate_deg && nu_cav * nu_cav / (1.0 / lambda + c2) < o.nis_gate &&
           ev.log_ratio(nu_cav, 1.0 / lambda + o.leg_sd_deg * o.leg_sd_deg) > 0.0;
    } else {  // nothing but the leg itself knows its heading: the gate alone
      ok = std::abs(nu) < o.gate_deg;
    }
    if (ok) {
      for (std::size_t i = a; i <= b; ++i) out[i] = d;
    } else {
      ++*legs_rejected;
    }
  }
  return out;
}

}  // namespace headway::rkhd
