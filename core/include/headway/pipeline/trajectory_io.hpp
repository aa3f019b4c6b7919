// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Trajectories for other tools: TUM (`timestamp tx ty tz qx qy qz qw`, read by evo and the like)
// and GeoJSON LineStrings (lon/lat where the recording is georeferenced, else plan metres).
#include <string>

#include "headway/pipeline/analysis.hpp"

namespace headway {

/// One pose per line: the start, then the position after each integrated step at its end time.
/// Orientation: the heading as a rotation about z in an x-east, y-north (or plan) frame,
/// yaw = 90° − azimuth.
std::string tum_trajectory(const Analysis& a, const MethodResult& m);
std::string tum_truth(const Analysis& a);  ///< truth points, identity orientation

/// A FeatureCollection: one LineString per method (property "method") and one for the truth.
std::string trajectories_geojson(const Analysis& a);

}  // namespace headway
