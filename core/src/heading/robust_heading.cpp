// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/heading/robust_heading.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "headway/base/angles.hpp"
#include "headway/heading/heading_kalman.hpp"
#include "headway/heading/heading_methods.hpp"
#include "headway/heading/heading_smoother.hpp"

namespace headway {

const char* to_string(RkhdModel m) { return m == RkhdModel::filter ? "filter" : "rules"; }

std::optional<RkhdModel> parse_rkhd_model(const std::string& name) {
  if (name == "filter") return RkhdModel::filter;
  if (name == "rules") return RkhdModel::rules;
  return std::nullopt;
}

namespace {

// A scalar Kalman update of a heading h (variance ph) by a measurement at innovation nu with
// variance r.
void update_heading(double& h, double& ph, double nu, double r) {
  h += ph / (ph + r) * nu;
  ph *= r / (ph + r);
}

}  // namespace

std::vector<bool> robust_turning_steps(std::span<const double> s, const RobustHeadingOptions& o) {
  const auto n = static_cast<long>(s.size());
  std::vector<bool> turning(s.size(), false);
  bool in_turn = false;
  for (long i = 0; i < n; ++i) {
    double sum = 0.0;
    for (long k = std::max(0L, i - o.turn_window_steps); k <= std::min(n - 1, i + o.turn_window_steps); ++k) {
      sum += s[static_cast<std::size_t>(k)];
    }
    // A step inside the window of a turn turns only if it turns itself a little: the steps before
    // and after a sharp turn stay straight.
    const bool self = std::abs(s[static_cast<std::size_t>(i)]) > 0.25 * o.turn_off_deg;
    if (!in_turn && std::abs(sum) > o.turn_on_deg && self) in_turn = true;
    else if (in_turn && (std::abs(sum) < o.turn_off_deg || !self)) in_turn = false;
    turning[static_cast<std::size_t>(i)] = in_turn;
  }
  return turning;
}

RobustHeadingResult run_robust_heading(std::span<const double> xi, std::span<const double> sgyr,
                                       std::span<const double> directions, const RobustHeadingOptions& o,
                                       std::span<const double> yaw, std::span<const double> t) {
  if (o.model == RkhdModel::filter) return run_rkhd_filter(xi, sgyr, directions, o, yaw, t);
  validate_directions(directions);
  if (xi.size() != sgyr.size()) throw std::invalid_argument("headings and gyro sums differ in length");
  if (!yaw.empty() && yaw.size() != xi.size()) throw std::invalid_argument("headings and gyro yaws differ in length");
  if (!(o.jitter_sd_deg > 0.0) || !(o.support_sd_deg > 0.0) || o.turn_window_steps < 0 || !(o.inflation >= 1.0)) {
    throw std::invalid_argument("RKHD options out of range");
  }
  const std::size_t n = xi.size();
  RobustHeadingResult r;
  r.turning = robust_turning_steps(sgyr, o);
  r.heading_deg.resize(n);
  r.delta_deg.assign(n, std::nullopt);
  r.measured.assign(n, false);
  r.predicted_sd_deg.resize(n);

  Eigen::Matrix<double, 5, 1> prior;
  prior << o.prior_sd_offset_deg * o.prior_sd_offset_deg, o.prior_sd_trig_deg * o.prior_sd_trig_deg,
      o.prior_sd_trig_deg * o.prior_sd_trig_deg, o.prior_sd_trig_deg * o.prior_sd_trig_deg,
      o.prior_sd_trig_deg * o.prior_sd_trig_deg;
  // The model's measurement z = d − ξ errs by the compass's jitter and by the walker's deviation
  // from the corridor's axis: R = jitter² + corridor_sd². The heading filter's compass has the jitter alone.
  const double c2 = std::max(1e-6, o.corridor_sd_deg * o.corridor_sd_deg);
  double rr = o.jitter_sd_deg * o.jitter_sd_deg;
  HeadingKalman kf(prior, o.process_sd_deg * o.process_sd_deg, rr + c2);
  std::vector<double> jitter_samples;  // |compass change − gyro change| between straight steps, a ring
  std::size_t jitter_next = 0;
  std::vector<double> scratch;
  const double support2 = o.support_sd_deg * o.support_sd_deg;
  double nis_sum = 0.0;
  int straight_run = 0, rejections = 0;

  auto reject = [&] {
    ++r.rejected;
    if (++rejections >= o.disturbance_run) {  // the compass has changed, or the walk left the corridors
      // Re-learn, but never beyond what was known before the walk: P stays below the prior.
      double factor = o.inflation;
      for (int j = 0; j < 5; ++j) factor = std::min(factor, prior(j) / std::max(1e-12, kf.covariance()(j, j)));
      if (factor > 1.0) kf.inflate(factor);
      ++r.inflations;
      rejections = 0;
    }
  };
  const auto window = static_cast<std::size_t>(std::max(1, o.consistency_window_steps));
  // The heading filter (point 6): h and its variance ph, degrees.
  double h = 0.0, ph = 0.0;
  bool h_started = false;
  int compass_rejections = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double raw = wrap360(xi[i]);
    kf.predict();
    straight_run = r.turning[i] ? 0 : straight_run + 1;
    // The gyro's rotation from the middle of the last step to this one's.
    const double rotation = i == 0 ? 0.0 : yaw.empty() ? 0.5 * (sgyr[i - 1] + sgyr[i]) : yaw[i] - yaw[i - 1];
    if (h_started && o.gyro_propagation) {
      h = wrap360(h + rotation);
      ph += o.gyro_sd_per_step_deg * o.gyro_sd_per_step_deg + std::pow(o.gyro_scale_sd * rotation, 2);
    }
    // Compass against gyro over the last steps: a disagreement is a magnetic disturbance.
    bool disturbed = false;
    if (i >= window) {
      double gyro = 0.0;
      for (std::size_t k = i + 1 - window; k <= i; ++k) gyro += sgyr[k];
      disturbed = std::abs(angle_diff(xi[i], xi[i - window]) - gyro) > o.consistency_deg;
    }
    const bool straight = straight_run > o.settle_steps;
    if (o.estimate_jitter && i > 0 && !r.turning[i] && !r.turning[i - 1]) {
      const double d_jitter = std::abs(angle_diff(xi[i], xi[i - 1]) - rotation);
      const auto cap = static_cast<std::size_t>(std::max(10, o.jitter_window_steps));
      if (jitter_samples.size() < cap) jitter_samples.push_back(d_jitter);
      else jitter_samples[jitter_next++ % cap] = d_jitter;
      if (jitter_samples.size() >= 10) {
        scratch = jitter_samples;
        std::nth_element(scratch.begin(), scratch.begin() + static_cast<long>(scratch.size() / 2), scratch.end());
        const double sd = 1.4826 * scratch[scratch.size() / 2] / std::sqrt(2.0);
        rr = std::pow(std::clamp(sd, o.jitter_floor_deg, 10.0), 2);
        kf.set_measurement_variance(rr + c2);
      }
    }
    const bool carried = o.gyro_propagation && h_started;

    // The corrected compass as a measurement of the heading, with its variance.
    const double var_before = kf.correction_variance(raw);
    double compass = raw, compass_var = rr + var_before;
    if (var_before < support2) {
      compass = raw + kf.correction_deg(raw);
    } else {  // the raw compass, uncorrected: a phone's compass is seldom off by more than this
      compass_var = rr + o.compass_sd_unsupported_deg * o.compass_sd_unsupported_deg;
    }
    if (!carried) {
      h = compass;
      ph = compass_var;
      h_started = true;
    } else if (!r.turning[i]) {  // while turning the phone's fused compass lags the gyro: not a measurement
      const double nu = angle_diff(compass, h);
      if (nu * nu / (ph + compass_var) < o.nis_gate) {
        update_heading(h, ph, nu, compass_var);
        compass_rejections = 0;
      } else if (++compass_rejections >= o.compass_rejections_reset) {  // the gyro went astray, not the compass
        h = compass;
        ph = compass_var;
        compass_rejections = 0;
      }
    }

    // The corridor, matched on the heading h: the gyro-carried one, or, without the gyro, the corrected
    // compass where the correction is supported and the raw one elsewhere (an extrapolated
    // correction, with a large h P hᵀ, would pick a wrong corridor and lock onto it).
    const double d = nearest_direction_deg(directions, wrap360(h));
    const double corridor_nu = angle_diff(d, h);
    const bool in_gate = std::abs(corridor_nu) < o.gate_deg;
    const bool corridor_ok = in_gate && (!carried || corridor_nu * corridor_nu / (ph + c2) < o.nis_gate);

    // Training the error model: a straight, undisturbed step on a matched corridor, z = d − ξ (eq. 14).
    if (straight && disturbed) {
      ++r.disturbed;
      reject();
    } else if (straight && corridor_ok) {
      const double z = angle_diff(d, raw);
      const double nu = z - kf.correction_deg(raw);
      const double nis = nu * nu / (var_before + kf.measurement_variance());
      if (nis < o.nis_gate) {
        kf.correct(raw, z);
        nis_sum += nis;
        ++r.updates;
        r.measured[i] = true;
        rejections = 0;
      } else {
        reject();
      }
    } else if (straight) {
      reject();  // outside every corridor's gate
    }

    // The matched corridor is also a measurement of the heading.
    bool matched = false;
    if (carried ? straight && corridor_ok : r.measured[i]) {
      update_heading(h, ph, corridor_nu, c2);  // h has not moved since the match
      matched = true;
    }
    const double var = kf.correction_variance(raw);
    r.predicted_sd_deg[i] = std::sqrt(std::max(0.0, var));
    if (!carried && !matched && var < support2) h = raw + kf.correction_deg(raw);  // the model after this step's update
    r.heading_deg[i] = wrap360(h);
    if (var < support2 || matched) r.delta_deg[i] = angle_diff(r.heading_deg[i], raw);
  }
  r.jitter_sd_deg = std::sqrt(rr);
  r.nis_mean = r.updates > 0 ? nis_sum / static_cast<double>(r.updates) : 0.0;
  r.final_state = kf.coefficients();
  return r;
}

}  // namespace headway
