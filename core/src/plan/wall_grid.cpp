// SPDX-License-Identifier: GPL-3.0-or-later
// The walls grid's geometry: cells to plan metres and back through the image's placement. An image
// vector (u right, v up, metres from the origin pixel) turned clockwise by the rotation is the plan's.
#include "headway/plan/wall_grid.hpp"

#include <algorithm>
#include <cmath>

#include "headway/base/angles.hpp"

namespace headway {

std::size_t WallGrid::walkable_cells() const {
  return static_cast<std::size_t>(std::count(blocked.begin(), blocked.end(), std::uint8_t{0}));
}

std::pair<double, double> WallGrid::plan_to_cell(double x_m, double y_m) const {
  const double r = deg_to_rad(placement.rotation_deg), c = std::cos(r), s = std::sin(r);
  const double u = x_m * c - y_m * s, v = x_m * s + y_m * c;
  const double px = placement.origin_x_px + u / placement.metres_per_pixel;
  const double py = placement.origin_y_px - v / placement.metres_per_pixel;
  return {px / pixels_per_cell, py / pixels_per_cell};
}

std::pair<double, double> WallGrid::cell_to_plan(double cx, double cy) const {
  const double r = deg_to_rad(placement.rotation_deg), c = std::cos(r), s = std::sin(r);
  const double u = (cx * pixels_per_cell - placement.origin_x_px) * placement.metres_per_pixel;
  const double v = (placement.origin_y_px - cy * pixels_per_cell) * placement.metres_per_pixel;
  return {u * c + v * s, -u * s + v * c};
}

bool WallGrid::blocked_at_plan(double x_m, double y_m) const {
  const auto [cx, cy] = plan_to_cell(x_m, y_m);
  if (!std::isfinite(cx) || !std::isfinite(cy)) return true;
  return blocked_at(static_cast<long>(std::floor(cx)), static_cast<long>(std::floor(cy)));
}

std::optional<std::pair<double, double>> nearest_walkable(const WallGrid& grid, double x_m, double y_m, double radius_m) {
  const auto [cx, cy] = grid.plan_to_cell(x_m, y_m);
  const double radius_cells = radius_m / grid.metres_per_cell();
  if (!std::isfinite(cx) || !std::isfinite(cy) || !(radius_cells >= 0.0)) return std::nullopt;
  const long r = static_cast<long>(std::ceil(radius_cells));
  const long x0 = static_cast<long>(std::floor(cx)), y0 = static_cast<long>(std::floor(cy));
  double best = INFINITY;
  std::optional<std::pair<double, double>> out;
  for (long j = y0 - r; j <= y0 + r; ++j) {
    for (long i = x0 - r; i <= x0 + r; ++i) {
      if (grid.blocked_at(i, j)) continue;
      const double mx = static_cast<double>(i) + 0.5, my = static_cast<double>(j) + 0.5;
      const double d = std::hypot(mx - cx, my - cy);
      if (d <= radius_cells && d < best) {
        best = d;
        out = grid.cell_to_plan(mx, my);
      }
    }
  }
  return out;
}

}  // namespace headway
