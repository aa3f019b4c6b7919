// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The five-term compass heading-error model of the paper (eq. 4):
//   δ(ξ) = A + B sin ξ + C cos ξ + D sin 2ξ + E cos 2ξ
// ξ is the raw heading in degrees (the trigonometric functions take it in radians), δ in degrees.
#include <Eigen/Core>

namespace headway {

/// The coefficients x = [A, B, C, D, E]ᵀ (degrees), with named accessors.
struct HeadingErrorCoefficients {
  Eigen::Matrix<double, 5, 1> x = Eigen::Matrix<double, 5, 1>::Zero();
  double a() const { return x(0); }
  double b() const { return x(1); }
  double c() const { return x(2); }
  double d() const { return x(3); }
  double e() const { return x(4); }
};

using ModelRow = Eigen::Matrix<double, 1, 5>;

/// h(ξ) = [1, sin ξ, cos ξ, sin 2ξ, cos 2ξ] (paper eq. 15, one row of H).
ModelRow heading_model_row(double xi_deg);

/// δ(ξ) = h(ξ) · x, degrees.
double heading_correction_deg(const HeadingErrorCoefficients& coeffs, double xi_deg);

}  // namespace headway
