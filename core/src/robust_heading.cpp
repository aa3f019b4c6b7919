#include "headway/robust_heading.hpp"

#include <cmath>
#include <stdexcept>

#include "headway/angles.hpp"
#include "headway/heading_kalman.hpp"
#include "headway/heading_methods.hpp"

namespace headway {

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
                                       std::span<const double> directions, const RobustHeadingOptions& o) {
  validate_directions(directions);
  if (xi.size() != sgyr.size()) throw std::invalid_argument("headings and gyro sums differ in length");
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
  HeadingKalman kf(prior, o.process_sd_deg * o.process_sd_deg, o.jitter_sd_deg * o.jitter_sd_deg);
  const double rr = kf.measurement_variance();
  const double support2 = o.support_sd_deg * o.support_sd_deg;
  double nis_sum = 0.0;
  int straight_run = 0, rejections = 0;

  auto reject = [&] {
    ++r.rejected;
    if (++rejections >= o.disturbance_run) {  // the compass has changed, or the walk left the corridors
      kf.inflate(o.inflation);
      ++r.inflations;
      rejections = 0;
    }
  };
  const auto window = static_cast<std::size_t>(std::max(1, o.consistency_window_steps));
  for (std::size_t i = 0; i < n; ++i) {
    const double raw = wrap360(xi[i]);
    kf.predict();
    straight_run = r.turning[i] ? 0 : straight_run + 1;
    // Compass against gyro over the last steps: a disagreement is a magnetic disturbance.
    bool disturbed = false;
    if (i >= window) {
      double gyro = 0.0;
      for (std::size_t k = i + 1 - window; k <= i; ++k) gyro += sgyr[k];
      disturbed = std::abs(angle_diff(xi[i], xi[i - window]) - gyro) > o.consistency_deg;
    }
    if (disturbed && straight_run > o.settle_steps) {
      ++r.disturbed;
      reject();
    } else if (straight_run > o.settle_steps) {
      const double predicted = kf.correction_deg(raw);
      // The corridor is matched on the corrected heading only where the correction is supported:
      // an extrapolated correction (large h P hᵀ) would pick a wrong corridor and lock onto it.
      const double prior_var = kf.correction_variance(raw);
      const double matched_on = prior_var < support2 ? raw + predicted : raw;
      const double d = nearest_direction_deg(directions, wrap360(matched_on));
      if (std::abs(angle_diff(d, matched_on)) < o.gate_deg) {
        const double z = angle_diff(d, raw);
        const double nu = z - predicted;
        const double nis = nu * nu / (prior_var + rr);
        if (nis < o.nis_gate) {
          kf.correct(raw, z);
          nis_sum += nis;
          ++r.updates;
          r.measured[i] = true;
          rejections = 0;
        } else {
          reject();
        }
      } else {
        reject();  // outside every corridor's gate
      }
    }
    const double var = kf.correction_variance(raw);
    r.predicted_sd_deg[i] = std::sqrt(std::max(0.0, var));
    double heading = raw, heading_var = rr + var;
    if (var < support2) {
      heading = raw + kf.correction_deg(raw);
    } else {
      heading_var = rr + o.prior_sd_offset_deg * o.prior_sd_offset_deg;  // the raw compass, uncorrected
    }
    if (r.measured[i]) {  // matched to a corridor: fuse with it
      const double d = nearest_direction_deg(directions, wrap360(heading));
      const double c2 = o.corridor_sd_deg * o.corridor_sd_deg;
      heading += heading_var / (heading_var + c2) * angle_diff(d, heading);
    }
    r.heading_deg[i] = wrap360(heading);
    if (var < support2 || r.measured[i]) r.delta_deg[i] = angle_diff(r.heading_deg[i], raw);
  }
  r.nis_mean = r.updates > 0 ? nis_sum / static_cast<double>(r.updates) : 0.0;
  r.final_state = kf.coefficients();
  return r;
}

}  // namespace headway
