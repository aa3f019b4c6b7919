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
#include "rkhd_forward.hpp"

namespace headway {
namespace {

using namespace rkhd;
StepInputs step_inputs(std::span<const double> xi, std::span<const double> sgyr, std::span<const double> yaw,
                       std::span<const double> t, const std::vector<bool>& turning, const RobustHeadingOptions& o) {
  StepInputs in;
  size_inputs(xi.size(), o, in);
  JitterEstimate jitter = jitter_start(o);
  in.jitter_var = jitter.var;
  for (std::size_t i = 0; i < xi.size(); ++i) step_input(i, xi, sgyr, yaw, t, turning, o, jitter, in);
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
  size_pass(n, f);
  ForwardState s = forward_start(xi.empty() ? 0.0 : xi[0], o, heading_terms);
  for (std::size_t i = 0; i < n; ++i) {
    forward_step(i, xi[i], directions, turning[i], in, assigned.empty() ? nullptr : &assigned[i], o, heading_terms, s, f);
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
