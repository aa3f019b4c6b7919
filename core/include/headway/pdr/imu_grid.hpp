// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The recording's inertial streams on one uniform time grid, and the attitude quantities the PDR
// chain needs: the gravity direction, the dynamic acceleration magnitude and the yaw rate.
#include <vector>

#include "headway/base/diagnostics.hpp"
#include "headway/io/recording.hpp"
#include "headway/pdr/signal.hpp"

namespace headway {

struct PdrOptions;

struct ImuGrid {
  double rate_hz = 0.0;
  std::vector<double> t_s;
  Vec3Series acc;  ///< m/s², device frame, gravity included
  Vec3Series gyro; ///< rad/s, device frame
  Vec3Series mag;  ///< µT, device frame (empty series when the log has no magnetometer)
  bool has_mag = false;
};

/// Resamples accelerometer, gyroscope and magnetometer onto a uniform grid at the
/// accelerometer's median rate, over the time all required streams cover. Gaps longer than
/// 0.5 s in a stream are reported as warnings and interpolated across; a gap longer than
/// options.longest_gap_s splits the recording, and the longest part between such gaps is kept
/// (a warning says which). The grid is never larger than four times the accelerometer's samples
/// plus one longest gap: a clock that leaves more time uncovered is an InputError.
ImuGrid make_imu_grid(const Recording& rec, const PdrOptions& options, DiagnosticSink& sink);

struct Attitude {
  Vec3Series up;                       ///< unit vector of "up" in the device frame (low-passed accel)
  std::vector<double> acc_dynamic_mps2;  ///< |a| − |g|: the navigation-frame acceleration magnitude minus gravity
  std::vector<double> yaw_rate_cw_dps;   ///< rotation rate about the vertical, degrees/s, clockwise positive
};

/// One sample of the attitude: from the acceleration `a`, its average over the gravity window `g`
/// and the rotation rate `w` (rad/s), all in the device frame.
struct AttitudeSample {
  double up_x = 0.0, up_y = 0.0, up_z = 1.0;
  double acc_dynamic_mps2 = 0.0, yaw_rate_cw_dps = 0.0;
};
AttitudeSample attitude_sample(double ax, double ay, double az, double gx, double gy, double gz, double wx, double wy,
                               double wz);
/// The gravity window in grid samples (odd).
std::size_t gravity_window_samples(double gravity_window_s, double rate_hz);

/// Gravity is the accelerometer averaged over `gravity_window_s` (centred). The magnitude of the
/// acceleration is the same in the device and the navigation frame, so |a_N| − |g| needs no
/// heading; the yaw rate is the gyro projected on the vertical (−ω·up, so that a right turn is
/// positive, matching azimuths that grow clockwise).
Attitude estimate_attitude(const ImuGrid& grid, double gravity_window_s = 1.0);

}  // namespace headway
