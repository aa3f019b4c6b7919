// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/heading/heading_kalman.hpp"

namespace headway {

HeadingKalman::HeadingKalman(double p0, double q, double r) : q_(q), r_(r), p_(Matrix5::Identity() * p0) {}

KalmanUpdate HeadingKalman::update(double xi_deg, double z_deg) {
  predict();
  return correct(xi_deg, z_deg);
}

void HeadingKalman::predict() { p_.diagonal().array() += q_; }

KalmanUpdate HeadingKalman::correct(double xi_deg, double z_deg) {
  const ModelRow h = heading_model_row(xi_deg);
  KalmanUpdate u;
  const Eigen::Matrix<double, 5, 1> ph = p_ * h.transpose();
  u.innovation_variance = h.dot(ph.transpose()) + r_;
  u.gain = ph / u.innovation_variance;
  u.innovation_deg = z_deg - h.dot(coeffs_.x.transpose());
  coeffs_.x += u.gain * u.innovation_deg;
  const Matrix5 i_kh = Matrix5::Identity() - u.gain * h;
  const Matrix5 joseph = i_kh * p_ * i_kh.transpose() + r_ * u.gain * u.gain.transpose();
  p_ = 0.5 * (joseph + joseph.transpose());  // exactly symmetric (no aliasing: joseph is a copy)
  return u;
}

}  // namespace headway
