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

void check_rules_inputs(std::span<const double> xi, std::span<const double> sgyr, std::span<const double> directions,
                        const RobustHeadingOptions& o, std::span<const double> yaw) {
  validate_directions(directions);
  if (xi.size() != sgyr.size()) throw std::invalid_argument("headings and gyro sums differ in length");
  if (!yaw.empty() && yaw.size() != xi.size()) throw std::invalid_argument("headings and gyro yaws differ in length");
  if (!(o.jitter_sd_deg > 0.0) || !(o.support_sd_deg > 0.0) || o.turn_window_steps < 0 || !(o.inflation >= 1.0)) {
    throw std::invalid_argument("RKHD options out of range");
  }
}

Eigen::Matrix<double, 5, 1> prior_variances_deg2(const RobustHeadingOptions& o) {
  Eigen::Matrix<double, 5, 1> prior;
  prior << o.prior_sd_offset_deg * o.prior_sd_offset_deg, o.prior_sd_trig_deg * o.prior_sd_trig_deg,
      o.prior_sd_trig_deg * o.prior_sd_trig_deg, o.prior_sd_trig_deg * o.prior_sd_trig_deg,
      o.prior_sd_trig_deg * o.prior_sd_trig_deg;
  return prior;
}

// The five-term error model's filter and what its training carries from step to step.
// The model's measurement z = d − ξ errs by the compass's jitter and by the walker's deviation
// from the corridor's axis: R = jitter² + corridor_sd². The heading filter's compass has the jitter alone.
struct ErrorModelTraining {
  explicit ErrorModelTraining(const RobustHeadingOptions& o)
      : prior_var_deg2(prior_variances_deg2(o)),
        corridor_var_deg2(std::max(1e-6, o.corridor_sd_deg * o.corridor_sd_deg)),
        jitter_var_deg2(o.jitter_sd_deg * o.jitter_sd_deg),
        kf(prior_var_deg2, o.process_sd_deg * o.process_sd_deg, jitter_var_deg2 + corridor_var_deg2) {}

  Eigen::Matrix<double, 5, 1> prior_var_deg2;
  double corridor_var_deg2;
  double jitter_var_deg2;  // the compass's jitter: estimated from the walk, or the option's
  HeadingKalman kf;
  std::vector<double> jitter_samples_deg;  // |compass change − gyro change| between straight steps, a ring
  std::size_t jitter_next = 0;
  std::vector<double> scratch_deg;
  double nis_sum = 0.0;
  int rejections_in_row = 0;
};

// The heading filter (point 6): the heading and its variance.
struct HeadingEstimate {
  double heading_deg = 0.0, var_deg2 = 0.0;
  bool started = false;
  int compass_rejections_in_row = 0;
};

// The corrected compass as a measurement of the heading.
struct CompassMeasurement {
  double heading_deg = 0.0, var_deg2 = 0.0;
  double model_var_deg2 = 0.0;  // h P hᵀ of the error model at the raw heading, before this step's update
};

// The corridor nearest the heading and whether it passes the gates.
struct CorridorMatch {
  double direction_deg = 0.0;
  double innovation_deg = 0.0;  // the corridor's direction − the heading
  bool ok = false;
};

// The gyro's rotation from the middle of the last step to this one's.
double gyro_rotation_deg(std::span<const double> sgyr, std::span<const double> yaw, std::size_t i) {
  return i == 0 ? 0.0 : yaw.empty() ? 0.5 * (sgyr[i - 1] + sgyr[i]) : yaw[i] - yaw[i - 1];
}

void carry_by_gyro(HeadingEstimate& h, double rotation_deg, const RobustHeadingOptions& o) {
  h.heading_deg = wrap360(h.heading_deg + rotation_deg);
  h.var_deg2 += o.gyro_sd_per_step_deg * o.gyro_sd_per_step_deg + std::pow(o.gyro_scale_sd * rotation_deg, 2);
}

// Compass against gyro over the last `window` steps: a disagreement is a magnetic disturbance.
bool compass_disagrees_with_gyro(std::span<const double> xi, std::span<const double> sgyr, std::size_t i,
                                 std::size_t window, double consistency_deg) {
  double gyro = 0.0;
  for (std::size_t k = i + 1 - window; k <= i; ++k) gyro += sgyr[k];
  return std::abs(angle_diff(xi[i], xi[i - window]) - gyro) > consistency_deg;
}

// One sample of the compass's jitter into the ring; from 10 samples on, R is their robust sd:
// 1.4826 × their median is the sd of a change (two steps' jitters), ÷ √2 one step's.
void learn_jitter(ErrorModelTraining& m, double change_deg, const RobustHeadingOptions& o) {
  const auto cap = static_cast<std::size_t>(std::max(10, o.jitter_window_steps));
  if (m.jitter_samples_deg.size() < cap) m.jitter_samples_deg.push_back(change_deg);
  else m.jitter_samples_deg[m.jitter_next++ % cap] = change_deg;
  if (m.jitter_samples_deg.size() >= 10) {
    std::vector<double>& scratch = m.scratch_deg;
    scratch = m.jitter_samples_deg;
    std::nth_element(scratch.begin(), scratch.begin() + static_cast<long>(scratch.size() / 2), scratch.end());
    const double sd = 1.4826 * scratch[scratch.size() / 2] / std::sqrt(2.0);
    m.jitter_var_deg2 = std::pow(std::clamp(sd, o.jitter_floor_deg, 10.0), 2);
    m.kf.set_measurement_variance(m.jitter_var_deg2 + m.corridor_var_deg2);
  }
}

CompassMeasurement measure_compass(const ErrorModelTraining& m, double raw_deg, double support_var_deg2,
                                   const RobustHeadingOptions& o) {
  CompassMeasurement c;
  c.model_var_deg2 = m.kf.correction_variance(raw_deg);
  c.heading_deg = raw_deg;
  c.var_deg2 = m.jitter_var_deg2 + c.model_var_deg2;
  if (c.model_var_deg2 < support_var_deg2) {
    c.heading_deg = raw_deg + m.kf.correction_deg(raw_deg);
  } else {  // the raw compass, uncorrected: a phone's compass is seldom off by more than this
    c.var_deg2 = m.jitter_var_deg2 + o.compass_sd_unsupported_deg * o.compass_sd_unsupported_deg;
  }
  return c;
}

void restart_heading(HeadingEstimate& h, const CompassMeasurement& c) {
  h.heading_deg = c.heading_deg;
  h.var_deg2 = c.var_deg2;
  h.started = true;
}

// The compass updates the gyro-carried heading when its innovation passes the gate; after
// compass_rejections_reset rejections in a row the gyro went astray, not the compass.
void update_by_compass(HeadingEstimate& h, const CompassMeasurement& c, const RobustHeadingOptions& o) {
  const double nu = angle_diff(c.heading_deg, h.heading_deg);
  if (nu * nu / (h.var_deg2 + c.var_deg2) < o.nis_gate) {
    update_heading(h.heading_deg, h.var_deg2, nu, c.var_deg2);
    h.compass_rejections_in_row = 0;
  } else if (++h.compass_rejections_in_row >= o.compass_rejections_reset) {
    h.heading_deg = c.heading_deg;
    h.var_deg2 = c.var_deg2;
    h.compass_rejections_in_row = 0;
  }
}

// The corridor, matched on the heading h: the gyro-carried one, or, without the gyro, the corrected
// compass where the correction is supported and the raw one elsewhere (an extrapolated
// correction, with a large h P hᵀ, would pick a wrong corridor and lock onto it).
CorridorMatch match_corridor(std::span<const double> directions, const HeadingEstimate& h, bool carried,
                             double corridor_var_deg2, const RobustHeadingOptions& o) {
  CorridorMatch c;
  c.direction_deg = nearest_direction_deg(directions, wrap360(h.heading_deg));
  c.innovation_deg = angle_diff(c.direction_deg, h.heading_deg);
  const bool in_gate = std::abs(c.innovation_deg) < o.gate_deg;
  c.ok = in_gate &&
         (!carried || c.innovation_deg * c.innovation_deg / (h.var_deg2 + corridor_var_deg2) < o.nis_gate);
  return c;
}

// A straight step the model does not learn from; disturbance_run of them in a row mean the compass
// has changed, or the walk left the corridors: re-learn, but never beyond what was known before the
// walk (P stays below the prior).
void reject_training_step(ErrorModelTraining& m, RobustHeadingResult& r, const RobustHeadingOptions& o) {
  ++r.rejected;
  if (++m.rejections_in_row >= o.disturbance_run) {
    double factor = o.inflation;
    for (int j = 0; j < 5; ++j) {
      factor = std::min(factor, m.prior_var_deg2(j) / std::max(1e-12, m.kf.covariance()(j, j)));
    }
    if (factor > 1.0) m.kf.inflate(factor);
    ++r.inflations;
    m.rejections_in_row = 0;
  }
}

// Training the error model: a straight, undisturbed step on a matched corridor, z = d − ξ (eq. 14).
void train_error_model(ErrorModelTraining& m, RobustHeadingResult& r, std::size_t i, double raw_deg, bool straight,
                       bool disturbed, const CorridorMatch& corridor, double model_var_deg2,
                       const RobustHeadingOptions& o) {
  if (straight && disturbed) {
    ++r.disturbed;
    reject_training_step(m, r, o);
  } else if (straight && corridor.ok) {
    const double z = angle_diff(corridor.direction_deg, raw_deg);
    const double nu = z - m.kf.correction_deg(raw_deg);
    const double nis = nu * nu / (model_var_deg2 + m.kf.measurement_variance());
    if (nis < o.nis_gate) {
      m.kf.correct(raw_deg, z);
      m.nis_sum += nis;
      ++r.updates;
      r.measured[i] = true;
      m.rejections_in_row = 0;
    } else {
      reject_training_step(m, r, o);
    }
  } else if (straight) {
    reject_training_step(m, r, o);  // outside every corridor's gate
  }
}

// The matched corridor as a measurement of the heading, then the step's outputs.
void finish_step(RobustHeadingResult& r, std::size_t i, HeadingEstimate& h, const ErrorModelTraining& m,
                 double raw_deg, bool carried, bool straight, const CorridorMatch& corridor,
                 double support_var_deg2) {
  bool matched = false;
  if (carried ? straight && corridor.ok : r.measured[i]) {  // h has not moved since the match
    update_heading(h.heading_deg, h.var_deg2, corridor.innovation_deg, m.corridor_var_deg2);
    matched = true;
  }
  const double var = m.kf.correction_variance(raw_deg);
  r.predicted_sd_deg[i] = std::sqrt(std::max(0.0, var));
  // The model after this step's update.
  if (!carried && !matched && var < support_var_deg2) h.heading_deg = raw_deg + m.kf.correction_deg(raw_deg);
  r.heading_deg[i] = wrap360(h.heading_deg);
  if (var < support_var_deg2 || matched) r.delta_deg[i] = angle_diff(r.heading_deg[i], raw_deg);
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
  check_rules_inputs(xi, sgyr, directions, o, yaw);
  const std::size_t n = xi.size();
  RobustHeadingResult r;
  r.turning = robust_turning_steps(sgyr, o);
  r.heading_deg.resize(n);
  r.delta_deg.assign(n, std::nullopt);
  r.measured.assign(n, false);
  r.predicted_sd_deg.resize(n);

  ErrorModelTraining model(o);
  const double support_var_deg2 = o.support_sd_deg * o.support_sd_deg;
  const auto window = static_cast<std::size_t>(std::max(1, o.consistency_window_steps));
  HeadingEstimate h;
  int straight_run = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double raw = wrap360(xi[i]);
    model.kf.predict();
    straight_run = r.turning[i] ? 0 : straight_run + 1;
    const double rotation = gyro_rotation_deg(sgyr, yaw, i);
    if (h.started && o.gyro_propagation) carry_by_gyro(h, rotation, o);
    const bool disturbed = i >= window && compass_disagrees_with_gyro(xi, sgyr, i, window, o.consistency_deg);
    const bool straight = straight_run > o.settle_steps;
    if (o.estimate_jitter && i > 0 && !r.turning[i] && !r.turning[i - 1]) {
      learn_jitter(model, std::abs(angle_diff(xi[i], xi[i - 1]) - rotation), o);
    }
    const bool carried = o.gyro_propagation && h.started;
    const CompassMeasurement compass = measure_compass(model, raw, support_var_deg2, o);
    if (!carried) {
      restart_heading(h, compass);
    } else if (!r.turning[i]) {  // while turning the phone's fused compass lags the gyro: not a measurement
      update_by_compass(h, compass, o);
    }
    const CorridorMatch corridor = match_corridor(directions, h, carried, model.corridor_var_deg2, o);
    train_error_model(model, r, i, raw, straight, disturbed, corridor, compass.model_var_deg2, o);
    finish_step(r, i, h, model, raw, carried, straight, corridor, support_var_deg2);
  }
  r.jitter_sd_deg = std::sqrt(model.jitter_var_deg2);
  r.nis_mean = r.updates > 0 ? model.nis_sum / static_cast<double>(r.updates) : 0.0;
  r.final_state = model.kf.coefficients();
  return r;
}

}  // namespace headway
