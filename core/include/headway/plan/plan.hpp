// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Headway's floor plan: corridors with their directions, an optional floor image placed in metres,
// and how the plan's "up" relates to north. Stored as JSON (format described in the README,
// "Plan files").
#include <optional>
#include <string>
#include <vector>

namespace headway {

struct Corridor {
  std::string name;
  double x0_m = 0.0, y0_m = 0.0, x1_m = 0.0, y1_m = 0.0;  ///< centre line ends, plan metres
  bool both_ways = true;  ///< walked in both directions: contributes d and d + 180°
  /// Azimuth from the first end to the second, clockwise from the plan's up, [0, 360).
  double direction_deg() const;
};

struct FloorImage {
  std::string path;                ///< relative to the plan file's folder, or absolute
  double metres_per_pixel = 0.05;
  double origin_x_px = 0.0;        ///< image pixel (x right, y down) at plan (0, 0)
  double origin_y_px = 0.0;
  double rotation_deg = 0.0;       ///< image rotation relative to the plan axes, clockwise
  int width_px = 0, height_px = 0;  ///< the image's size when it was placed; 0: not recorded
  std::string walls_mask;          ///< a walls mask PNG (wall_mask.hpp), relative like path; empty: none named
  bool operator==(const FloorImage&) const = default;
};

/// A polyline of a vector plan (a wall, a shop's outline), plan metres.
struct PlanOutline {
  std::vector<std::pair<double, double>> points_m;
};

struct Plan {
  std::string name;
  double up_azimuth_deg = 0.0;  ///< azimuth of the plan's +y axis, clockwise from north
  std::vector<Corridor> corridors;
  std::vector<PlanOutline> outlines;  ///< walls and shapes of a vector plan (GeoJSON import)
  std::vector<double> extra_directions_deg;  ///< directions typed without geometry, plan frame
  std::optional<FloorImage> image;
};

/// The set D of the heading methods: every corridor's direction (and its opposite when walked
/// both ways) and the extra directions, in the plan frame, without duplicates, sorted.
std::vector<double> plan_directions_deg(const Plan& plan);

std::string plan_to_json(const Plan& plan);
/// Throws InputError naming `path` and what is wrong.
Plan plan_from_json(const std::string& text, const std::string& path);
Plan read_plan(const std::string& path);
void write_plan(const std::string& path, const Plan& plan);  ///< atomically

}  // namespace headway
