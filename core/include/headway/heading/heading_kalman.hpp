// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The Kalman filter of KHD (paper section 3.3): the state is the five coefficients of the
// heading-error model (eq. 12), a random walk X_{k+1} = X_k + W_k (eq. 13); each straight
// training step gives one scalar measurement z = FPH − OriH (eq. 14), the corridor direction
// minus the raw heading, with the measurement row h(ξ) (eq. 15).
//
// Update, per measurement:  P ← P + q I;  K = P hᵀ / (h P hᵀ + r);  x ← x + K (z − h x);
//                           P ← (I − K h) P (I − K h)ᵀ + r K Kᵀ
// The covariance update is the Joseph form, which keeps P symmetric positive definite where the
// short form P − K h P loses it with p0 = 1000 and r = 1e-4; the measurement is scalar, so no
// matrix is inverted.
#include <Eigen/Core>

#include "headway/heading/heading_error_model.hpp"

namespace headway {

struct KalmanUpdate {
  double innovation_deg = 0.0;           ///< z − h x before the update
  double innovation_variance = 0.0;      ///< h P hᵀ + r
  Eigen::Matrix<double, 5, 1> gain;      ///< K
};

class HeadingKalman {
 public:
  using Matrix5 = Eigen::Matrix<double, 5, 5>;

  /// x = 0, P = p0 I.
  HeadingKalman(double p0, double q, double r);

  /// One step of the paper's filter: predict() then correct().
  KalmanUpdate update(double xi_deg, double z_deg);

  /// The random-walk prediction: P ← P + q I.
  void predict();
  /// The measurement update alone (Joseph form).
  KalmanUpdate correct(double xi_deg, double z_deg);

  const HeadingErrorCoefficients& coefficients() const { return coeffs_; }
  const Matrix5& covariance() const { return p_; }

 private:
  double q_, r_;
  HeadingErrorCoefficients coeffs_;
  Matrix5 p_;
};

}  // namespace headway
