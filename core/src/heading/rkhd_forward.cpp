// SPDX-License-Identifier: GPL-3.0-or-later
// RKHD's forward filter one step at a time (rkhd_forward.hpp).
#include "rkhd_forward.hpp"

#include <algorithm>
#include <cmath>

#include "headway/base/angles.hpp"
#include "headway/heading/heading_methods.hpp"

namespace headway::rkhd {
namespace {


// A scalar measurement update (Joseph form); returns ν²/S before it. With `robust`, a ν²/S above
// the gate is down-weighted (S scaled up) until it sits on the gate.
double update(StateVec& x, StateMat& p, const StateRow& h, double nu, double r, double gate, bool robust, bool* downweighted) {
  const double s0 = (h * p * h.transpose())(0, 0) + r;
  const double nis = nu * nu / s0;
  if (robust && nis > gate) {
    r = nu * nu / gate - (s0 - r);
    *downweighted = true;
  }
  const StateVec ph = p * h.transpose();
  const double s = h.dot(ph.transpose()) + r;
  const StateVec k = ph / s;
  x += k * nu;
  // Joseph form, (I − k h) P (I − k h)ᵀ + r k kᵀ, by rank-one updates instead of 7×7 products:
  // (I − k h) P = P − k (P hᵀ)ᵀ for a symmetric P, then the same from the right.
  const StateMat ap = p - k * ph.transpose();
  const StateVec aph = ap * h.transpose();
  p = ap - aph * k.transpose() + r * k * k.transpose();
  return nis;
}

// The compass's measurement, linearised at the state: ξ = h − δ(ξ) is predicted with the model
// evaluated at ξ̂ = h − δ(h), the compass heading the state expects, not at the reading itself.
// Evaluated at the noisy reading (as KHD's eq. 8 does), the row carries the reading's jitter, and
// the filter fits the jitter as a slope of δ: on a straight leg ξ − h is the jitter alone, and a
// δ with slope −1 explains it all. Measured on a simulated walk, B…E grew to their prior's 3σ
// within one leg and the heading ended 5° off where the raw compass was 1.2° (docs/decisions.md).
struct CompassPrediction {
  StateRow h;
  double xi_deg = 0.0;  ///< the compass reading the state predicts
};
CompassPrediction predict_compass(const StateVec& x) {
  HeadingErrorCoefficients c;
  c.x = x.segment<5>(1).transpose();
  const double at_h = wrap360(x(0));
  const double xi_hat = wrap360(at_h - heading_correction_deg(c, at_h));
  const ModelRow row = heading_model_row(xi_hat);
  // The heading's column is 1, not 1 − dδ/dξ: with the heading and A both vague (no corridor yet),
  // the slope term tilts the h–A ridge that the compass leaves unobserved, and the state slid along
  // it by 45° in 20 steps of a simulated walk. δ's slope is a few hundredths of a degree per degree.
  CompassPrediction p;
  p.h(0) = 1.0;
  p.h.segment<5>(1) = -row;
  p.h(kBias) = 0.0;
  p.xi_deg = wrap360(x(0) - row.dot(c.x.transpose()));
  return p;
}

StateRow heading_row() {
  StateRow h = StateRow::Zero();
  h(0) = 1.0;
  return h;
}

}  // namespace

JitterEstimate jitter_start(const RobustHeadingOptions& o) {
  JitterEstimate j;
  j.var = o.jitter_sd_deg * o.jitter_sd_deg;
  return j;
}

void size_inputs(std::size_t n, const RobustHeadingOptions& o, StepInputs& in) {
  in.rotation_deg.resize(n, 0.0);
  in.process_var.resize(n, 0.0);
  in.dt_s.resize(n, 0.0);
  in.compass_var.resize(n, o.jitter_sd_deg * o.jitter_sd_deg + o.compass_place_sd_deg * o.compass_place_sd_deg);
  in.compass_ok.resize(n, false);
}

void step_input(std::size_t i, std::span<const double> xi, std::span<const double> sgyr, std::span<const double> yaw,
                std::span<const double> t, const std::vector<bool>& turning, const RobustHeadingOptions& o,
                JitterEstimate& jitter, StepInputs& in) {
  const double place_var = o.compass_place_sd_deg * o.compass_place_sd_deg;
  const auto window = static_cast<std::size_t>(std::max(1, o.consistency_window_steps));
  if (i > 0) {
    const double rot = yaw.empty() ? 0.5 * (sgyr[i - 1] + sgyr[i]) : yaw[i] - yaw[i - 1];
    in.rotation_deg[i] = rot;
    double var = o.gyro_sd_per_step_deg * o.gyro_sd_per_step_deg + std::pow(o.gyro_scale_sd * rot, 2);
    if (!t.empty()) {
      in.dt_s[i] = std::max(0.0, t[i] - t[i - 1]);
      const double idle_s = t[i] - t[i - 1] - o.pause_after_s;
      if (idle_s > 0.0) {
        var += o.pause_sd_deg * o.pause_sd_deg * idle_s;
        ++in.pauses;
      }
    }
    in.process_var[i] = var;
  }
  // The compass's jitter from the walk so far: its change from step to step against the gyro's.
  if (o.estimate_jitter && i > 0 && !turning[i] && !turning[i - 1]) {
    const double d = std::abs(angle_diff(xi[i], xi[i - 1]) - in.rotation_deg[i]);
    const auto cap = static_cast<std::size_t>(std::max(10, o.jitter_window_steps));
    if (jitter.samples.size() < cap) jitter.samples.push_back(d);
    else jitter.samples[jitter.next++ % cap] = d;
    if (jitter.samples.size() >= 10) {
      jitter.scratch = jitter.samples;
      std::nth_element(jitter.scratch.begin(), jitter.scratch.begin() + static_cast<long>(jitter.scratch.size() / 2),
                       jitter.scratch.end());
      jitter.var = std::pow(
          std::clamp(1.4826 * jitter.scratch[jitter.scratch.size() / 2] / std::sqrt(2.0), o.jitter_floor_deg, 10.0), 2);
    }
  }
  in.compass_var[i] = jitter.var + place_var;
  bool disturbed = false;
  if (i >= window) {
    double gyro = 0.0;
    for (std::size_t k = i + 1 - window; k <= i; ++k) gyro += sgyr[k];
    disturbed = std::abs(angle_diff(xi[i], xi[i - window]) - gyro) > o.consistency_deg;
  }
  if (!turning[i] && disturbed) ++in.disturbed;
  in.compass_ok[i] = !turning[i] && !disturbed;
  in.jitter_var = jitter.var;  // the jitter at the last step, as estimated (the option's where it is not)
}

void without_gyro(std::size_t i, StepInputs& in) {
  in.rotation_deg[i] = 0.0;
  in.process_var[i] = 180.0 * 180.0;
}

ForwardState forward_start(double first_xi_deg, const RobustHeadingOptions& o, bool heading_terms) {
  ForwardState s;
  s.x = StateVec::Zero();
  s.x(0) = wrap360(first_xi_deg);
  s.p = StateMat::Zero();
  s.p(0, 0) = 180.0 * 180.0;  // nothing is known of the heading before the first compass reading
  s.p(1, 1) = o.prior_sd_offset_deg * o.prior_sd_offset_deg;
  // B…E held at 0 (a variance of 1e-6 deg², which keeps P definite for the smoother) where no corridor
  // teaches them: the compass and the gyro alone would fit them to the gyro's scale error and bias.
  const double trig_var = heading_terms ? o.prior_sd_trig_deg * o.prior_sd_trig_deg : 1e-6;
  for (int j = 2; j < 6; ++j) s.p(j, j) = trig_var;
  // Without a bias prior the bias is a decoupled state of unit variance that nothing moves.
  const bool bias = o.gyro_bias_prior_sd_dps > 0.0;
  s.p(kBias, kBias) = bias ? o.gyro_bias_prior_sd_dps * o.gyro_bias_prior_sd_dps : 1.0;
  return s;
}

void size_pass(std::size_t n, Pass& f) {
  f.x_pred.resize(n);
  f.x_filt.resize(n);
  f.p_pred.resize(n);
  f.p_filt.resize(n);
  f.matched.resize(n, false);
  f.dt_s.resize(n, 0.0);
}

void forward_step(std::size_t i, double xi_deg, std::span<const double> directions, bool turning, const StepInputs& in,
                  const std::optional<double>* assigned, const RobustHeadingOptions& o, bool heading_terms,
                  ForwardState& s, Pass& f) {
  StateVec& x = s.x;
  StateMat& p = s.p;
  const bool bias = o.gyro_bias_prior_sd_dps > 0.0;
  const double q = o.process_sd_deg * o.process_sd_deg;
  const double c2 = std::max(1e-6, o.corridor_sd_deg * o.corridor_sd_deg);
  // h ← h + rotation − b·dt: the transition F is the identity with F(h, b) = −dt.
  const double dt = bias ? in.dt_s[i] : 0.0;
  f.dt_s[i] = dt;
  x(0) += in.rotation_deg[i] - x(kBias) * dt;
  if (dt > 0.0) {
    // F P Fᵀ for F = I − dt·e₀e_bᵀ, as two row and column updates instead of 7×7 products.
    p.row(0) -= dt * p.row(kBias);
    p.col(0) -= dt * p.col(kBias);
    p(kBias, kBias) += o.gyro_bias_drift_sd_dps * o.gyro_bias_drift_sd_dps * dt;
  }
  p(0, 0) += in.process_var[i];
  for (int j = 1; j < 6; ++j) p(j, j) += j == 1 || heading_terms ? q : 0.0;
  f.x_pred[i] = x;
  f.p_pred[i] = p;
  if (in.compass_ok[i]) {
    const CompassPrediction pred = predict_compass(x);
    const double nu = angle_diff(wrap360(xi_deg), pred.xi_deg);
    bool down = false;
    f.nis_sum += update(x, p, pred.h, nu, in.compass_var[i], o.nis_gate, s.compass_seen, &down);
    f.downweighted += down ? 1 : 0;
    ++f.compass_updates;
    s.compass_seen = true;
  }
  std::optional<double> d;
  if (assigned) {
    d = *assigned;
  } else if (!turning && s.compass_seen) {
    const double near = nearest_direction_deg(directions, wrap360(x(0)));
    const double nu = angle_diff(near, x(0));
    if (std::abs(nu) < o.gate_deg && nu * nu / (p(0, 0) + c2) < o.nis_gate) d = near;
  }
  f.matched[i] = d.has_value();
  if (d) {
    bool down = false;
    f.nis_sum += update(x, p, heading_row(), angle_diff(*d, x(0)), c2, o.nis_gate, false, &down);
    ++f.corridor_updates;
  }
  f.x_filt[i] = x;
  f.p_filt[i] = p;
}

}  // namespace headway::rkhd
