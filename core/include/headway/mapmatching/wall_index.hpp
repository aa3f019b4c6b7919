// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The walls of a floor plan for map matching: every edge of the plan's outlines in an R-tree
// (Boost.Geometry), so that "does this step cross a wall?" looks at the few edges near the step,
// not at all of them. Which shapes count as walls: see the README, "Map matching".
#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include "headway/plan/plan.hpp"

namespace headway {

class WallIndex {
 public:
  /// Every edge of every outline (consecutive points; polygons from GeoJSON repeat their first point
  /// at the end, so they are closed). Zero-length edges are dropped. Corridors are not walls.
  explicit WallIndex(const std::vector<PlanOutline>& outlines);
  explicit WallIndex(const std::vector<std::array<double, 4>>& segments);  ///< [x0, y0, x1, y1], plan metres
  ~WallIndex();
  WallIndex(WallIndex&&) noexcept;
  WallIndex& operator=(WallIndex&&) noexcept;

  std::size_t size() const;  ///< number of wall edges
  bool empty() const { return size() == 0; }
  /// True when the segment from (x0, y0) to (x1, y1) touches or crosses a wall edge.
  bool crosses(double x0_m, double y0_m, double x1_m, double y1_m) const;

  /// The edges whose bounding boxes meet the box [x0, x1] × [y0, y1] (one R-tree query), appended to `out`.
  void edges_near(double lo_x, double lo_y, double hi_x, double hi_y, std::vector<std::array<double, 4>>& out) const;

  struct Tree;  ///< the R-tree and the edges, defined where Boost is included (wall_index.cpp)

 private:
  std::unique_ptr<Tree> tree_;
};

/// True when segments ab and cd touch or cross (collinear overlapping segments included).
bool segments_intersect(double ax, double ay, double bx, double by, double cx, double cy, double dx, double dy);

}  // namespace headway
