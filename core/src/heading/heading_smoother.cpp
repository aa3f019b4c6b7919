// SPDX-License-Identifier: GPL-3.0-or-later
// RKHD: the filter, its smoother and the leg-wise assignment of corridors (robust_heading.hpp).
#include "headway/heading/robust_heading.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "headway/base/angles.hpp"
#include "headway/heading/heading_methods.hpp"
#include "rkhd_legs.hpp"

namespace headway {
namespace {

using namespace rkhd;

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

StepInputs step_inputs(std::span<const double> xi, std::span<const double> sgyr, std::span<const double> yaw,
                       std::span<const double> t, const std::vector<bool>& turning, const RobustHeadingOptions& o) {
  const std::size_t n = xi.size();
  StepInputs in;
  in.rotation_deg.assign(n, 0.0);
  in.process_var.assign(n, 0.0);
  in.dt_s.assign(n, 0.0);
  const double place_var = o.compass_place_sd_deg * o.compass_place_sd_deg;
  in.compass_var.assign(n, o.jitter_sd_deg * o.jitter_sd_deg + place_var);
  in.compass_ok.assign(n, false);
  const auto window = static_cast<std::size_t>(std::max(1, o.consistency_window_steps));
  std::vector<double> samples, scratch;
  std::size_t next = 0;
  double rr = o.jitter_sd_deg * o.jitter_sd_deg;
  for (std::size_t i = 0; i < n; ++i) {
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
      if (samples.size() < cap) samples.push_back(d);
      else samples[next++ % cap] = d;
      if (samples.size() >= 10) {
        scratch = samples;
        std::nth_element(scratch.begin(), scratch.begin() + static_cast<long>(scratch.size() / 2), scratch.end());
        rr = std::pow(std::clamp(1.4826 * scratch[scratch.size() / 2] / std::sqrt(2.0), o.jitter_floor_deg, 10.0), 2);
      }
    }
    in.compass_var[i] = rr + place_var;
    bool disturbed = false;
    if (i >= window) {
      double gyro = 0.0;
      for (std::size_t k = i + 1 - window; k <= i; ++k) gyro += sgyr[k];
      disturbed = std::abs(angle_diff(xi[i], xi[i - window]) - gyro) > o.consistency_deg;
    }
    if (!turning[i] && disturbed) ++in.disturbed;
    in.compass_ok[i] = !turning[i] && !disturbed;
  }
  in.jitter_var = rr;  // the jitter at the last step, as estimated (the option's where it is not)
  return in;
}

// The forward filter, into `f` (whose storage the association passes reuse: on a ten-hour walk a
// pass holds some 50 MB). `assigned` holds each step's corridor (offline), or is empty (real time:
// a straight step is matched on the predicted heading).
void forward(std::span<const double> xi, std::span<const double> directions, const std::vector<bool>& turning,
             const StepInputs& in, const std::vector<std::optional<double>>& assigned, const RobustHeadingOptions& o,
             bool heading_terms, Pass& f) {
  const std::size_t n = xi.size();
  f.compass_updates = f.corridor_updates = f.downweighted = 0;
  f.nis_sum = 0.0;
  f.x_pred.resize(n);
  f.x_filt.resize(n);
  f.p_pred.resize(n);
  f.p_filt.resize(n);
  f.matched.assign(n, false);
  StateVec x = StateVec::Zero();
  x(0) = wrap360(xi.empty() ? 0.0 : xi[0]);
  StateMat p = StateMat::Zero();
  p(0, 0) = 180.0 * 180.0;  // nothing is known of the heading before the first compass reading
  p(1, 1) = o.prior_sd_offset_deg * o.prior_sd_offset_deg;
  // B…E held at 0 (a variance of 1e-6 deg², which keeps P definite for the smoother) where no corridor
  // teaches them: the compass and the gyro alone would fit them to the gyro's scale error and bias.
  const double trig_var = heading_terms ? o.prior_sd_trig_deg * o.prior_sd_trig_deg : 1e-6;
  for (int j = 2; j < 6; ++j) p(j, j) = trig_var;
  // Without a bias prior the bias is a decoupled state of unit variance that nothing moves.
  const bool bias = o.gyro_bias_prior_sd_dps > 0.0;
  p(kBias, kBias) = bias ? o.gyro_bias_prior_sd_dps * o.gyro_bias_prior_sd_dps : 1.0;
  const double q = o.process_sd_deg * o.process_sd_deg;
  const double c2 = std::max(1e-6, o.corridor_sd_deg * o.corridor_sd_deg);
  bool compass_seen = false;
  f.dt_s.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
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
      const double nu = angle_diff(wrap360(xi[i]), pred.xi_deg);
      bool down = false;
      f.nis_sum += update(x, p, pred.h, nu, in.compass_var[i], o.nis_gate, compass_seen, &down);
      f.downweighted += down ? 1 : 0;
      ++f.compass_updates;
      compass_seen = true;
    }
    std::optional<double> d;
    if (!assigned.empty()) {
      d = assigned[i];
    } else if (!turning[i] && compass_seen) {
      const double near = nearest_direction_deg(directions, wrap360(x(0)));
      const double nu = angle_diff(near, x(0));
      if (std::abs(nu) < o.gate_deg && nu * nu / (p(0, 0) + c2) < o.nis_gate) d = near;
    }
    if (d) {
      bool down = false;
      f.nis_sum += update(x, p, heading_row(), angle_diff(*d, x(0)), c2, o.nis_gate, false, &down);
      ++f.corridor_updates;
      f.matched[i] = true;
    }
    f.x_filt[i] = x;
    f.p_filt[i] = p;
  }
}

// X = A⁻¹ B for a symmetric positive definite 7 × 7 A, by A = L D Lᵀ without pivoting in loops of
// the fixed size: the smoother solves one a step and pass, and Eigen's pivoting LDLT, written for
// any size, costs a fifth of an edit's recomputation (docs/decisions.md). False where a pivot is not
// positive (A not definite to rounding): the caller takes the pivoting solver then.
bool solve_definite(const StateMat& a, const StateMat& b, StateMat& x) {
  StateMat l = StateMat::Zero();
  StateVec d;
  for (int j = 0; j < 7; ++j) {
    double dj = a(j, j);
    for (int k = 0; k < j; ++k) dj -= l(j, k) * l(j, k) * d(k);
    if (!(dj > 1e-12 * std::abs(a(j, j))) || !std::isfinite(dj)) return false;
    d(j) = dj;
    for (int i = j + 1; i < 7; ++i) {
      double v = a(i, j);
      for (int k = 0; k < j; ++k) v -= l(i, k) * l(j, k) * d(k);
      l(i, j) = v / dj;
    }
  }
  x = b;
  for (int i = 1; i < 7; ++i) {  // L y = b
    for (int k = 0; k < i; ++k) x.row(i) -= l(i, k) * x.row(k);
  }
  for (int i = 0; i < 7; ++i) x.row(i) /= d(i);  // D z = y
  for (int i = 5; i >= 0; --i) {  // Lᵀ x = z
    for (int k = i + 1; k < 7; ++k) x.row(i) -= l(k, i) * x.row(k);
  }
  return true;
}

// Rauch–Tung–Striebel: the transition is the identity but for the bias's column, F(h, b) = −dt (the
// gyro's rotation is a known input).
void smooth(Pass& f) {
  const std::size_t n = f.x_filt.size();
  f.x_smooth = f.x_filt;
  f.p_smooth = f.p_filt;
  for (std::size_t k = n; k-- > 1;) {
    const std::size_t i = k - 1;
    // G = P_filt Fᵀ P_pred⁻¹; P_filt Fᵀ is P_filt with its heading column less dt × its bias column,
    // and Gᵀ = P_pred⁻¹ (F P_filt) solves for it without the inverse (both P symmetric).
    StateMat pf = f.p_filt[i];
    pf.col(0) -= f.dt_s[k] * pf.col(kBias);
    StateMat gt;
    if (!solve_definite(f.p_pred[k], pf.transpose(), gt)) gt = f.p_pred[k].ldlt().solve(pf.transpose());
    const StateMat g = gt.transpose();
    f.x_smooth[i] = f.x_filt[i] + g * (f.x_smooth[k] - f.x_pred[k]);
    f.p_smooth[i] = f.p_filt[i] + g * (f.p_smooth[k] - f.p_pred[k]) * g.transpose();
  }
}

}  // namespace

RobustHeadingResult run_robust_heading(std::span<const double> xi, std::span<const double> sgyr,
                                       std::span<const double> directions, const RobustHeadingOptions& o,
                                       std::span<const double> yaw, std::span<const double> t) {
  validate_directions(directions);
  if (xi.size() != sgyr.size()) throw std::invalid_argument("headings and gyro sums differ in length");
  if (!yaw.empty() && yaw.size() != xi.size()) throw std::invalid_argument("headings and gyro yaws differ in length");
  if (!t.empty() && t.size() != xi.size()) throw std::invalid_argument("headings and step times differ in length");
  if (!(o.pause_sd_deg >= 0.0) || !(o.pause_after_s >= 0.0) || o.association_passes < 1 ||
      !(o.corridor_share >= 0.0 && o.corridor_share <= 1.0) || !(o.leg_sd_deg > 0.0)) {
    throw std::invalid_argument("RKHD options out of range");
  }
  const std::size_t n = xi.size();
  RobustHeadingResult r;
  r.turning = robust_turning_steps(sgyr, o);
  if (!o.gyro_propagation) yaw = {};
  StepInputs in = step_inputs(xi, sgyr, yaw, t, r.turning, o);
  if (!o.gyro_propagation) {  // the compass alone: the heading is free to move from step to step
    for (double& v : in.rotation_deg) v = 0.0;
    for (double& v : in.process_var) v = 180.0 * 180.0;
  }
  Pass f;
  std::size_t legs_rejected = 0;
  if (o.smoother) {
    std::vector<std::optional<double>> assigned(n);
    for (int pass = 0; pass <= o.association_passes; ++pass) {
      forward(xi, directions, r.turning, in, assigned, o, true, f);
      smooth(f);
      if (pass == o.association_passes) break;
      auto next = pass == 0 && o.corridor_share < 1.0
                      ? first_assignment(legs_of(f, r.turning, o), n, directions, o, &legs_rejected)
                      : assign(f, in, r.turning, directions, o, &legs_rejected);
      if (next == assigned) break;
      assigned = std::move(next);
    }
    // No corridor: the fallback is the gyro-carried compass with its offset alone (B…E held at 0).
    const bool any = std::any_of(assigned.begin(), assigned.end(), [](const auto& d) { return d.has_value(); });
    if (!any && o.corridor_share < 1.0) {
      forward(xi, directions, r.turning, in, assigned, o, false, f);
      smooth(f);
    }
  } else {
    forward(xi, directions, r.turning, in, {}, o, true, f);
    f.x_smooth = f.x_filt;
    f.p_smooth = f.p_filt;
  }
  r.heading_deg.resize(n);
  r.delta_deg.assign(n, std::nullopt);
  r.measured = f.matched;
  r.predicted_sd_deg.resize(n);
  r.state_deg.resize(n);
  r.variance_deg2.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int j = 0; j < 6; ++j) {
      r.state_deg[i][static_cast<std::size_t>(j)] = f.x_smooth[i](j);
      r.variance_deg2[i][static_cast<std::size_t>(j)] = f.p_smooth[i](j, j);
    }
    r.state_deg[i][0] = wrap360(f.x_smooth[i](0));
    const double raw = wrap360(xi[i]);
    r.heading_deg[i] = wrap360(f.x_smooth[i](0));
    r.delta_deg[i] = angle_diff(r.heading_deg[i], raw);
    const ModelRow h = heading_model_row(raw);
    r.predicted_sd_deg[i] = std::sqrt(std::max(0.0, (h * f.p_smooth[i].block<5, 5>(1, 1) * h.transpose())(0, 0)));
  }
  r.updates = f.corridor_updates;
  r.rejected = f.downweighted + legs_rejected;
  r.pauses = in.pauses;
  r.disturbed = in.disturbed;
  const std::size_t all = f.compass_updates + f.corridor_updates;
  r.nis_mean = all > 0 ? f.nis_sum / static_cast<double>(all) : 0.0;
  r.jitter_sd_deg = std::sqrt(in.jitter_var);
  if (n > 0) r.final_state.x = f.x_smooth.back().segment<5>(1);
  r.gyro_bias_dps.resize(n);
  for (std::size_t i = 0; i < n; ++i) r.gyro_bias_dps[i] = o.gyro_bias_prior_sd_dps > 0.0 ? f.x_smooth[i](kBias) : 0.0;
  return r;
}

}  // namespace headway
