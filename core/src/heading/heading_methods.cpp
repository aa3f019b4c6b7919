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
  const std::size_t n = xi.size();
  HeadingMethodsResult r;
  r.turning = turning_steps(sgyr, o.turn_threshold_deg);
  r.segment.assign(n, -1);
  r.ohd_deg.resize(n);
  r.ghd_deg.resize(n);
  r.lhd_deg.resize(n);
  r.khd_deg.resize(n);
  r.lhd_delta_deg.assign(n, std::nullopt);
  r.khd_delta_deg.assign(n, std::nullopt);

  bool segment_open = false;
  for (std::size_t i = 0; i < n; ++i) {
    const double raw = wrap360(xi[i]);
    r.ohd_deg[i] = raw;
    r.lhd_deg[i] = raw;
    r.khd_deg[i] = raw;
    if (r.turning[i]) {  // a turn ends the segment; the next straight step begins a new one
      r.ghd_deg[i] = raw;
      segment_open = false;
      continue;
    }
    r.ghd_deg[i] = nearest_direction_deg(directions, raw);
    if (!segment_open) {
      r.segments.push_back({});
      r.segments.back().first_step = i;
      segment_open = true;
    }
    const std::size_t index = r.segments.size() - 1;
    StraightSegment& seg = r.segments.back();
    seg.last_step = i;
    r.segment[i] = static_cast<int>(index);
    if (seg.training_steps.size() < o.train_steps) {
      seg.training_steps.push_back(i);
      if (seg.training_steps.size() == o.train_steps) fit_segment(seg, index, xi, directions, o, r);
    }
    if (seg.fitted) {
      const double dl = heading_correction_deg(seg.lhd, raw);
      const double dk = heading_correction_deg(seg.khd, raw);
      r.lhd_delta_deg[i] = dl;
      r.khd_delta_deg[i] = dk;
      r.lhd_deg[i] = wrap360(raw + dl);
      r.khd_deg[i] = wrap360(raw + dk);
    }
  }
  return r;
}

}  // namespace headway
