// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The walls of a floor image: an occupancy grid of walkable and blocked cells over the image as the
// plan places it (FloorImage: metres per pixel, origin, rotation). A cell is one image pixel, or a
// square of k × k pixels where the image has more pixels than the grid may have cells. Made from
// the image's colours (wall_extraction.hpp) or read from a walls mask (wall_mask.hpp).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "headway/plan/plan.hpp"

namespace headway {

struct WallGrid {
  int width = 0, height = 0;   ///< cells; row 0 is the image's top row
  int pixels_per_cell = 1;     ///< image pixels along a cell's side
  int image_width_px = 0, image_height_px = 0;  ///< the image the grid covers
  FloorImage placement;        ///< where the image lies in the plan
  std::vector<std::uint8_t> blocked;  ///< width × height, row-major: 1 blocked, 0 walkable

  double metres_per_cell() const { return placement.metres_per_pixel * pixels_per_cell; }
  /// Blocked, and every cell outside the grid blocked.
  bool blocked_at(long cx, long cy) const {
    if (cx < 0 || cy < 0 || cx >= width || cy >= height) return true;
    return blocked[static_cast<std::size_t>(cy) * static_cast<std::size_t>(width) + static_cast<std::size_t>(cx)] != 0;
  }
  std::size_t walkable_cells() const;
  /// A point of the plan (metres) in cell coordinates: cell (i, j) spans [i, i + 1) × [j, j + 1).
  std::pair<double, double> plan_to_cell(double x_m, double y_m) const;
  /// Cell coordinates to the plan (metres), the inverse of plan_to_cell.
  std::pair<double, double> cell_to_plan(double cx, double cy) const;
  /// Whether the plan point lies in a blocked cell (or off the grid).
  bool blocked_at_plan(double x_m, double y_m) const;
};

/// The centre of the walkable cell nearest to the plan point within `radius_m`, in plan metres;
/// nullopt when there is none.
std::optional<std::pair<double, double>> nearest_walkable(const WallGrid& grid, double x_m, double y_m, double radius_m);

}  // namespace headway
