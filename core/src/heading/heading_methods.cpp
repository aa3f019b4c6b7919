// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/heading/heading_methods.hpp"

#include <Eigen/QR>
#include <cmath>
#include <stdexcept>

#include "headway/base/angles.hpp"
#include "headway/heading/heading_kalman.hpp"

namespace headway {

void validate(const HeadingMethodOptions& o) {
  auto positive = [](double v, const char* name) {
    if (!std::isfinite(v) || v <= 0.0) throw std::invalid_argument(std::string(name) + " must be a positive number");
  };
  if (!std::isfinite(o.turn_threshold_deg) || o.turn_threshold_deg < 0.0) {
    throw std::invalid_argument("turn threshold must be a non-negative number of degrees");
  }
  if (o.train_steps < 1) throw std::invalid_argument("training length must be at least 1 step");
  positive(o.gate_deg, "gate");
  positive(o.kf_p0, "kf-p0");
  if (!std::isfinite(o.kf_q) || o.kf_q < 0.0) throw std::invalid_argument("kf-q must be a non-negative number");
  positive(o.kf_r, "kf-r");
}

void validate_directions(std::span<const double> directions_deg) {
  if (directions_deg.empty()) throw std::invalid_argument("the list of corridor directions is empty");
  for (double d : directions_deg) {
    if (!std::isfinite(d) || d < 0.0 || d >= 360.0) {
      throw std::invalid_argument("corridor direction " + std::to_string(d) + " is outside [0, 360)");
    }
  }
}

double nearest_direction_deg(std::span<const double> directions_deg, double heading_deg) {
  double best = directions_deg.front();
  double best_err = std::abs(angle_diff(best, heading_deg));
  for (double d : directions_deg.subspan(1)) {
    const double err = std::abs(angle_diff(d, heading_deg));
    if (err < best_err) {
      best = d;
      best_err = err;
    }
  }
  return best;
}

std::vector<bool> turning_steps(std::span<const double> s, double threshold_deg) {
  std::vector<bool> turning(s.size(), false);
  for (std::size_t i = 0; i < s.size(); ++i) {
    turning[i] = std::abs(s[i]) > threshold_deg && (i == 0 || s[i] * s[i - 1] > 0.0);
  }
  return turning;
}

HeadingErrorCoefficients fit_least_squares(std::span<const double> xi_deg, std::span<const double> z_deg) {
  const auto n = static_cast<Eigen::Index>(xi_deg.size());
  Eigen::Matrix<double, Eigen::Dynamic, 5> h(n, 5);
  Eigen::VectorXd z(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    h.row(k) = heading_model_row(xi_deg[static_cast<std::size_t>(k)]);
    z(k) = z_deg[static_cast<std::size_t>(k)];
  }
  HeadingErrorCoefficients c;
  c.x = h.completeOrthogonalDecomposition().solve(z);
  return c;
}

namespace {

void fit_segment(StraightSegment& seg, std::size_t index, std::span<const double> xi,
                 std::span<const double> directions, const HeadingMethodOptions& o, HeadingMethodsResult& r) {
  std::vector<double> train_xi, train_z;
  for (std::size_t i : seg.training_steps) train_xi.push_back(xi[i]);
  seg.mean_heading_deg = circular_mean(train_xi);
  const double m = *seg.mean_heading_deg;
  const double d = nearest_direction_deg(directions, m);
  seg.direction_deg = d;
  seg.fitted = std::abs(angle_diff(d, m)) < o.gate_deg;
  if (!seg.fitted) return;
  for (double x : train_xi) train_z.push_back(angle_diff(d, x));
  seg.lhd = fit_least_squares(train_xi, train_z);
  HeadingKalman kf(o.kf_p0, o.kf_q, o.kf_r);
  for (std::size_t k = 0; k < train_xi.size(); ++k) {
    KalmanTraceRow row;
    row.x_before = kf.coefficients();
    kf.predict();  // update() is predict() then correct(): split to record P in between
    row.p_diagonal_before = kf.covariance().diagonal();
    const KalmanUpdate u = kf.correct(train_xi[k], train_z[k]);
    row.segment = index;
    row.step = seg.training_steps[k];
    row.update = k + 1;
    row.xi_deg = train_xi[k];
    row.measurement_deg = train_z[k];
    row.gain = u.gain;
    row.p_diagonal = kf.covariance().diagonal();
    row.innovation_deg = u.innovation_deg;
    row.innovation_variance = u.innovation_variance;
    row.x = kf.coefficients();
    r.kf_trace.push_back(row);
  }
  seg.khd = kf.coefficients();
}

}  // namespace

HeadingMethodsRun::HeadingMethodsRun(std::vector<double> directions, const HeadingMethodOptions& o)
    : directions_(std::move(directions)), o_(o) {
  validate(o_);
  validate_directions(directions_);
}

void HeadingMethodsRun::add_step(double xi, double sgyr) {
  const std::size_t i = xi_.size();
  if (!std::isfinite(xi) || !std::isfinite(sgyr)) {
    throw std::invalid_argument("step " + std::to_string(i) + ": heading or gyro sum is not finite");
  }
  xi_.push_back(xi);
  // Paper eq. 7, as turning_steps.
  const bool turning = std::abs(sgyr) > o_.turn_threshold_deg && (i == 0 || sgyr * previous_sgyr_ > 0.0);
  previous_sgyr_ = sgyr;
  const double raw = wrap360(xi);
  r_.turning.push_back(turning);
  r_.segment.push_back(-1);
  r_.ohd_deg.push_back(raw);
  r_.lhd_deg.push_back(raw);
  r_.khd_deg.push_back(raw);
  r_.lhd_delta_deg.emplace_back();
  r_.khd_delta_deg.emplace_back();
  if (turning) {  // a turn ends the segment; the next straight step begins a new one
    r_.ghd_deg.push_back(raw);
    segment_open_ = false;
    return;
  }
  r_.ghd_deg.push_back(nearest_direction_deg(directions_, raw));
  if (!segment_open_) {
    r_.segments.push_back({});
    r_.segments.back().first_step = i;
    segment_open_ = true;
  }
  const std::size_t index = r_.segments.size() - 1;
  StraightSegment& seg = r_.segments.back();
  seg.last_step = i;
  r_.segment[i] = static_cast<int>(index);
  if (seg.training_steps.size() < o_.train_steps) {
    seg.training_steps.push_back(i);
    if (seg.training_steps.size() == o_.train_steps) fit_segment(seg, index, xi_, directions_, o_, r_);
  }
  if (seg.fitted) {
    const double dl = heading_correction_deg(seg.lhd, raw);
    const double dk = heading_correction_deg(seg.khd, raw);
    r_.lhd_delta_deg[i] = dl;
    r_.khd_delta_deg[i] = dk;
    r_.lhd_deg[i] = wrap360(raw + dl);
    r_.khd_deg[i] = wrap360(raw + dk);
  }
}

HeadingMethodsResult run_heading_methods(std::span<const double> xi, std::span<const double> sgyr,
                                         std::span<const double> directions, const HeadingMethodOptions& o) {
  validate(o);
  validate_directions(directions);
  if (xi.size() != sgyr.size()) throw std::invalid_argument("headings and gyro sums differ in length");
  for (std::size_t i = 0; i < xi.size(); ++i) {
    if (!std::isfinite(xi[i]) || !std::isfinite(sgyr[i])) {
      throw std::invalid_argument("step " + std::to_string(i) + ": heading or gyro sum is not finite");
    }
  }
  HeadingMethodsRun run(std::vector<double>(directions.begin(), directions.end()), o);
  for (std::size_t i = 0; i < xi.size(); ++i) run.add_step(xi[i], sgyr[i]);
  return run.take();
}

}  // namespace headway
