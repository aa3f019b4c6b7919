// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Orientation conversions shared by the readers and the pipeline.
#include <array>

#include "headway/io/recording.hpp"

namespace headway {

/// Azimuth, pitch and roll (degrees, Android getOrientation convention) of a unit quaternion
/// (w, x, y, z) rotating device coordinates into the east-north-up world frame.
/// yaw_deg is the azimuth of the device y axis, clockwise from north, in [0, 360).
OrientationSample orientation_from_quaternion(double t_s, double w, double x, double y, double z);

/// The unit quaternion (w, x, y, z) of an orientation: the inverse of orientation_from_quaternion
/// for pitch in (-90, 90) degrees (device -> ENU is Rz(-azimuth) Rx(-pitch) Ry(roll)).
std::array<double, 4> quaternion_from_orientation(const OrientationSample& o);

}  // namespace headway
