// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Angle helpers used everywhere in Headway. Convention: degrees; an azimuth (heading) is measured
// clockwise from north and lies in [0, 360); a difference between two angles lies in (-180, 180].
#include <numbers>
#include <span>

namespace headway {

inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;
inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;

constexpr double deg_to_rad(double deg) { return deg * kRadPerDeg; }
constexpr double rad_to_deg(double rad) { return rad * kDegPerRad; }

/// An azimuth folded into [0, 360).
double wrap360(double angle_deg);

/// An angle difference folded into (-180, 180].
double wrap180(double angle_deg);

/// Signed smallest rotation from `from_deg` to `to_deg`, in (-180, 180].
inline double angle_diff(double to_deg, double from_deg) { return wrap180(to_deg - from_deg); }

/// Circular mean of azimuths, in [0, 360). Returns NaN when the mean is undefined (empty input,
/// or the unit vectors cancel out, e.g. {0, 180}).
double circular_mean(std::span<const double> angles_deg);

/// Weighted circular mean; weights must be non-negative. NaN when undefined.
double circular_mean(std::span<const double> angles_deg, std::span<const double> weights);

/// Linear interpolation between two azimuths along the shorter arc; f in [0, 1]. Result in [0, 360).
double interpolate_azimuth(double a_deg, double b_deg, double f);

}  // namespace headway
