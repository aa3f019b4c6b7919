// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Heading sources: where the raw heading ξ of each sample comes from.
#include <optional>
#include <string>
#include <vector>

#include "headway/pdr/imu_grid.hpp"
#include "headway/io/recording.hpp"

namespace headway {

enum class HeadingSource {
  device,   ///< the phone's own orientation (IPIN AHRS yaw, MS rotation vector): the paper's "original direction sensor"
  compass,  ///< tilt-compensated magnetometer
  fused,    ///< paper eq. 6: gyro integration pulled towards the compass with weight W
};

const char* to_string(HeadingSource s);
std::optional<HeadingSource> parse_heading_source(const std::string& name);

/// Azimuth of the device y axis from the magnetometer, tilt-compensated with the gravity
/// direction: east = m × up, north = up × east, heading = atan2(east_y, north_y). Degrees [0, 360),
/// magnetic north.
std::vector<double> compass_heading_deg(const ImuGrid& grid, const Attitude& att);
/// It at one sample: the magnetometer m and the up vector u in the device frame.
double compass_heading_at(double mx, double my, double mz, double ux, double uy, double uz);

/// Paper eq. 6, h_k = (1−W)(h_{k−1} + ω_k dt) + W h_mag,k, written with wrapped differences:
/// h_k = wrap360(p + W · wrap180(h_mag,k − p)) with p = h_{k−1} + ω_k dt, so that 359° and 1°
/// blend to 0°. W is the per-sample weight; ω is the clockwise yaw rate.
/// One sample of it: from the previous fused heading, the compass's and the yaw rate, dt = 1 / rate.
double fused_heading_step(double previous_deg, double compass_deg, double yaw_rate_cw_dps, double dt_s, double weight);
std::vector<double> fused_heading_deg(const std::vector<double>& compass_deg, const std::vector<double>& yaw_rate_cw_dps,
                                      double rate_hz, double weight);

}  // namespace headway
