// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/mapmatching/grid_walls.hpp"

namespace headway {

namespace {

// The runs along one grid line: `boundary(i)` says whether side i of the line is a wall; each run
// of consecutive wall sides [start, end) is handed to `emit`.
template <typename Boundary, typename Emit>
void runs(long count, Boundary boundary, Emit emit) {
  long start = -1;
  for (long i = 0; i <= count; ++i) {
    const bool wall = i < count && boundary(i);
    if (wall && start < 0) start = i;
    if (!wall && start >= 0) {
      emit(start, i);
      start = -1;
    }
  }
}

}  // namespace

std::vector<std::array<double, 4>> grid_wall_segments(const WallGrid& g) {
  std::vector<std::array<double, 4>> out;
  auto add = [&](double cx0, double cy0, double cx1, double cy1) {
    const auto [x0, y0] = g.cell_to_plan(cx0, cy0);
    const auto [x1, y1] = g.cell_to_plan(cx1, cy1);
    out.push_back({x0, y0, x1, y1});
  };
  const long w = g.width, h = g.height;
  for (long j = 0; j <= h; ++j) {  // horizontal line j: between rows j − 1 and j
    runs(
        w, [&](long i) { return g.blocked_at(i, j - 1) != g.blocked_at(i, j); },
        [&](long a, long b) { add(static_cast<double>(a), static_cast<double>(j), static_cast<double>(b), static_cast<double>(j)); });
  }
  for (long i = 0; i <= w; ++i) {  // vertical line i: between columns i − 1 and i
    runs(
        h, [&](long j) { return g.blocked_at(i - 1, j) != g.blocked_at(i, j); },
        [&](long a, long b) { add(static_cast<double>(i), static_cast<double>(a), static_cast<double>(i), static_cast<double>(b)); });
  }
  return out;
}

}  // namespace headway
