// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Floor plans from elsewhere, and the corridor directions their geometry suggests.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "headway/plan/plan.hpp"

namespace headway {

/// A GeoJSON FeatureCollection of Polygon, MultiPolygon, LineString or MultiLineString shapes in
/// lon/lat (as the MS ILC floors ship) as a plan of outlines in metres: x east, y north, about
/// the given origin (or the shapes' centre when none is given). Throws InputError naming what is wrong.
struct GeoJsonPlan {
  Plan plan;
  double origin_lat_deg = 0.0, origin_lon_deg = 0.0;
};
GeoJsonPlan import_geojson_plan(const std::string& text, const std::string& path,
                                std::optional<std::pair<double, double>> origin_lat_lon = std::nullopt);

/// A direction suggested from geometry: an axis (a direction and its opposite) and its share of
/// the evidence (0..1, the strongest axis 1).
struct SuggestedDirection {
  double direction_deg = 0.0;  ///< in [0, 180): the axis; its opposite is direction + 180
  double strength = 0.0;
};

/// Dominant axes of line segments (each [x0, y0, x1, y1] in plan metres), weighted by length:
/// a 1°-bin histogram of azimuths modulo 180°, smoothed, its peaks refined by a weighted circular
/// mean. Axes below `min_strength` of the strongest are dropped; strongest first.
std::vector<SuggestedDirection> suggest_directions(std::span<const std::array<double, 4>> segments,
                                                   double min_strength = 0.25);

/// The same for an image: the gradient (Sobel) of a grey image, row-major, y down; straight edges
/// run across their gradient. Azimuths are in the image's frame with up = the top of the image.
std::vector<SuggestedDirection> suggest_directions_from_image(std::span<const std::uint8_t> grey, int width,
                                                              int height, double min_strength = 0.25);

/// The edges of a plan's outlines and corridors, for suggest_directions.
std::vector<std::array<double, 4>> plan_segments(const Plan& plan);

}  // namespace headway
