// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Walls painted by hand over a floor image: a walls grid (wall_grid.hpp) whose cells are held in
// square tiles shared between versions, so that a brush stroke copies only the tiles it touches and
// an editor's undo history of many strokes over a large grid holds little more than the grid once.
// The brush is a disc in plan metres; a stroke sets every cell whose centre lies within the brush's
// radius of its path, blocked (a wall painted) or walkable (a wall erased, a door opened).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "headway/plan/wall_grid.hpp"

namespace headway {

struct WallStroke {
  std::vector<std::pair<double, double>> points_m;  ///< the brush's path, plan metres; one point: a dab
  double brush_radius_m = 0.5;
  bool blocked = true;  ///< paint walls; false: erase them (walkable)
};

/// Calls `cell(cx, cy)` once for every cell of `grid`'s geometry (its size and placement; its cells
/// are not read) that the stroke covers; cells off the grid are left out.
void for_each_stroke_cell(const WallGrid& grid, const WallStroke& stroke, const std::function<void(int cx, int cy)>& cell);

class PaintedWalls {
 public:
  static constexpr int kTileCells = 64;  ///< cells along a tile's side

  /// The walls of `grid` (its cells copied into tiles).
  explicit PaintedWalls(const WallGrid& grid);

  /// These walls with the stroke painted (the tiles it does not touch shared with these); `changed`,
  /// when given, counts the cells whose state changed.
  PaintedWalls painted(const WallStroke& stroke, std::size_t* changed = nullptr) const;
  /// The same cells placed as `placement` (the plan's image moved or scaled since): tiles shared.
  PaintedWalls placed(const FloorImage& placement) const;

  int width() const { return geometry_.width; }
  int height() const { return geometry_.height; }
  /// The grid's size and placement, its cells left empty.
  const WallGrid& geometry() const { return geometry_; }
  bool blocked_at(long cx, long cy) const;
  /// The whole grid, cells copied out.
  WallGrid grid() const;
  /// Whether every cell is the same as `other`'s (same size).
  bool same_cells(const PaintedWalls& other) const;
  /// Tiles held by these walls and shared with `other` (for tests: what a stroke did not copy).
  std::size_t tiles_shared_with(const PaintedWalls& other) const;
  std::size_t tile_count() const { return tiles_.size(); }

 private:
  using Tile = std::vector<std::uint8_t>;  // kTileCells², row-major, 1 blocked
  const Tile& tile_of(long cx, long cy) const {
    return *tiles_[static_cast<std::size_t>(cy / kTileCells) * static_cast<std::size_t>(tiles_x_) +
                   static_cast<std::size_t>(cx / kTileCells)];
  }
  WallGrid geometry_;
  int tiles_x_ = 0, tiles_y_ = 0;
  std::vector<std::shared_ptr<const Tile>> tiles_;
};

}  // namespace headway
