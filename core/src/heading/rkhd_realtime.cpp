// SPDX-License-Identifier: GPL-3.0-or-later
// RKHD in real time, step by step (RobustHeadingFilter): the whole walk's forward pass with the
// smoother off, run as the steps come.
#include <cmath>
#include <stdexcept>

#include "headway/base/angles.hpp"
#include "headway/heading/heading_methods.hpp"
#include "headway/heading/robust_heading.hpp"
#include "rkhd_forward.hpp"

namespace headway {

using namespace rkhd;

struct RobustHeadingFilter::State {
  std::vector<double> directions;
  RobustHeadingOptions o;
  std::vector<double> xi, sgyr, yaw, t;
  std::vector<bool> turning;
  bool in_turn = false;
  StepInputs in;
  JitterEstimate jitter;
  ForwardState filter;
  Pass pass;
  std::vector<RobustHeadingStep> out;
};

RobustHeadingFilter::RobustHeadingFilter(std::vector<double> directions_deg, const RobustHeadingOptions& o)
    : s_(std::make_unique<State>()) {
  validate_directions(directions_deg);
  if (o.smoother) throw std::invalid_argument("RKHD in real time runs without the smoother (rkhd.smoother off)");
  if (!(o.pause_sd_deg >= 0.0) || !(o.pause_after_s >= 0.0) || o.association_passes < 1 ||
      !(o.corridor_share >= 0.0 && o.corridor_share <= 1.0) || !(o.leg_sd_deg > 0.0)) {
    throw std::invalid_argument("RKHD options out of range");
  }
  s_->directions = std::move(directions_deg);
  s_->o = o;
  s_->jitter = jitter_start(o);
  s_->in.jitter_var = s_->jitter.var;
}

RobustHeadingFilter::~RobustHeadingFilter() = default;

std::size_t RobustHeadingFilter::steps() const { return s_->xi.size(); }

RobustHeadingStep RobustHeadingFilter::add_step(double xi, double sgyr, double yaw, double t_s) {
  State& s = *s_;
  const RobustHeadingOptions& o = s.o;
  if (!std::isfinite(xi) || !std::isfinite(sgyr)) {
    throw std::invalid_argument("step " + std::to_string(s.xi.size()) + ": heading or gyro sum is not finite");
  }
  const std::size_t i = s.xi.size();
  s.xi.push_back(xi);
  s.sgyr.push_back(sgyr);
  if (o.gyro_propagation) s.yaw.push_back(yaw);  // without it the rotation comes from SGyr, as offline
  s.t.push_back(t_s);
  s.turning.push_back(turn_test(s.sgyr, i, o, s.in_turn));
  size_inputs(i + 1, o, s.in);
  step_input(i, s.xi, s.sgyr, s.yaw, s.t, s.turning, o, s.jitter, s.in);
  if (!o.gyro_propagation) without_gyro(i, s.in);
  if (i == 0) s.filter = forward_start(xi, o, true);
  size_pass(i + 1, s.pass);
  forward_step(i, xi, s.directions, s.turning[i], s.in, nullptr, o, true, s.filter, s.pass);

  RobustHeadingStep out;
  const StateVec& x = s.pass.x_filt[i];
  const StateMat& p = s.pass.p_filt[i];
  for (int j = 0; j < 6; ++j) {
    out.state_deg[static_cast<std::size_t>(j)] = x(j);
    out.variance_deg2[static_cast<std::size_t>(j)] = p(j, j);
  }
  out.state_deg[0] = wrap360(x(0));
  out.heading_deg = wrap360(x(0));
  const double raw = wrap360(xi);
  out.delta_deg = angle_diff(out.heading_deg, raw);
  const ModelRow h = heading_model_row(raw);
  out.predicted_sd_deg = std::sqrt(std::max(0.0, (h * p.block<5, 5>(1, 1) * h.transpose())(0, 0)));
  out.turning = s.turning[i];
  out.measured = s.pass.matched[i];
  out.gyro_bias_dps = o.gyro_bias_prior_sd_dps > 0.0 ? x(kBias) : 0.0;
  out.jitter_sd_deg = std::sqrt(s.in.jitter_var);
  s.out.push_back(out);
  return out;
}

RobustHeadingResult RobustHeadingFilter::result() const {
  const State& s = *s_;
  RobustHeadingResult r;
  r.turning = s.turning;
  r.measured = s.pass.matched;
  for (const RobustHeadingStep& k : s.out) {
    r.heading_deg.push_back(k.heading_deg);
    r.delta_deg.emplace_back(k.delta_deg);
    r.predicted_sd_deg.push_back(k.predicted_sd_deg);
    r.state_deg.push_back(k.state_deg);
    r.variance_deg2.push_back(k.variance_deg2);
    r.gyro_bias_dps.push_back(k.gyro_bias_dps);
  }
  r.updates = s.pass.corridor_updates;
  r.rejected = s.pass.downweighted;
  r.pauses = s.in.pauses;
  r.disturbed = s.in.disturbed;
  const std::size_t all = s.pass.compass_updates + s.pass.corridor_updates;
  r.nis_mean = all > 0 ? s.pass.nis_sum / static_cast<double>(all) : 0.0;
  r.jitter_sd_deg = std::sqrt(s.in.jitter_var);
  if (!s.pass.x_filt.empty()) r.final_state.x = s.pass.x_filt.back().segment<5>(1);
  return r;
}

}  // namespace headway
