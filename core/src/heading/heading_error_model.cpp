// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/heading/heading_error_model.hpp"

#include <cmath>

#include "headway/base/angles.hpp"

namespace headway {

ModelRow heading_model_row(double xi_deg) {
  const double r = deg_to_rad(xi_deg);
  ModelRow h;
  h << 1.0, std::sin(r), std::cos(r), std::sin(2.0 * r), std::cos(2.0 * r);
  return h;
}

double heading_correction_deg(const HeadingErrorCoefficients& coeffs, double xi_deg) {
  return heading_model_row(xi_deg).dot(coeffs.x.transpose());
}

}  // namespace headway
