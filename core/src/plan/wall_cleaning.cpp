// SPDX-License-Identifier: GPL-3.0-or-later
// The walls grid cleaned: wall specks removed, the outside of the floor blocked. Both flood the
// connected regions of one kind of cell with an explicit stack of 32-bit cell numbers (no
// recursion: a region may hold millions of cells). Blocked cells connect through their 8
// neighbours and walkable ones through their 4, so a wall drawn as a diagonal line of pixels stays
// one wall and separates the cells on either side, as MPF's wall segments do (they touch at the
// corners, and a move through a corner touches them).
#include <algorithm>
#include <cstdint>
#include <vector>

#include "headway/plan/wall_extraction.hpp"

namespace headway {

namespace {

// Floods from `seed` over cells whose value is `kind`, calling visit(cell) once for each; `mark`
// sets a visited cell so it is not taken again. Returns whether the region touches the border.
template <typename Marked, typename Mark, typename Visit>
bool flood(const WallGrid& g, std::uint32_t seed, bool eight, Marked marked, Mark mark, Visit visit,
           std::vector<std::uint32_t>& stack) {
  bool border = false;
  stack.assign(1, seed);
  mark(seed);
  const long w = g.width, h = g.height;
  while (!stack.empty()) {
    const std::uint32_t c = stack.back();
    stack.pop_back();
    visit(c);
    const long x = static_cast<long>(c % static_cast<std::uint32_t>(w)), y = static_cast<long>(c / static_cast<std::uint32_t>(w));
    if (x == 0 || y == 0 || x == w - 1 || y == h - 1) border = true;
    for (long dy = -1; dy <= 1; ++dy) {
      for (long dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || (!eight && dx != 0 && dy != 0)) continue;
        const long nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const auto n = static_cast<std::uint32_t>(ny * w + nx);
        if (marked(n)) continue;
        mark(n);
        stack.push_back(n);
      }
    }
  }
  return border;
}

}  // namespace

std::size_t remove_specks(WallGrid& g, std::size_t max_cells_area) {
  if (max_cells_area == 0) return 0;
  std::vector<std::uint8_t> seen(g.blocked.size(), 0);
  std::vector<std::uint32_t> stack, cells;
  std::size_t removed = 0;
  for (std::uint32_t c = 0; c < g.blocked.size(); ++c) {
    if (seen[c] || g.blocked[c] == 0) continue;
    cells.clear();
    std::size_t area = 0;
    const bool border = flood(
        g, c, true, [&](std::uint32_t n) { return seen[n] != 0 || g.blocked[n] == 0; }, [&](std::uint32_t n) { seen[n] = 1; },
        [&](std::uint32_t n) {
          if (++area < max_cells_area) cells.push_back(n);  // a large region's cells are not kept
        },
        stack);
    if (border || area >= max_cells_area) continue;
    for (std::uint32_t k : cells) g.blocked[k] = 0;
    ++removed;
  }
  return removed;
}

namespace {

// One pass of a square along rows (`along_rows`) or columns over the set `in` (non-zero cells): a
// cell is in the result when every cell of its window is in `in` (erode) or any is (dilate). The
// window covers [i − before, i + after]; cells off the grid count as in the set when `off_grid`.
void window_pass(const WallGrid& g, const std::vector<std::uint8_t>& in, std::vector<std::uint8_t>& out, bool along_rows,
                 bool erode, long before, long after, bool off_grid = true) {
  const long w = g.width, h = g.height, lines = along_rows ? h : w, n = along_rows ? w : h;
  out.assign(in.size(), 0);
  for (long line = 0; line < lines; ++line) {
    auto at = [&](long i) -> std::size_t {
      return static_cast<std::size_t>(along_rows ? line * w + i : i * w + line);
    };
    auto blocked = [&](long i) -> long { return (i < 0 || i >= n) ? off_grid : in[at(i)] != 0; };
    long count = 0;  // blocked cells in the window of cell 0
    for (long k = -before; k <= after; ++k) count += blocked(k);
    const long size = before + after + 1;
    for (long i = 0; i < n; ++i) {
      out[at(i)] = erode ? count == size : count > 0;
      count += blocked(i + after + 1) - blocked(i - before);
    }
  }
}

}  // namespace

std::size_t block_outside(WallGrid& g, int gap_cells) {
  // The square moves in the grid widened by its reach on every side (walkable there: the outside
  // goes on beyond the image), so it reaches a narrow margin between the border and the boundary.
  const long r = std::max(0, gap_cells), w = g.width, h = g.height;
  WallGrid ext;
  ext.width = static_cast<int>(w + 2 * r);
  ext.height = static_cast<int>(h + 2 * r);
  ext.blocked.assign(static_cast<std::size_t>(ext.width) * static_cast<std::size_t>(ext.height), 0);
  auto ext_at = [&](long x, long y) { return static_cast<std::size_t>((y + r) * ext.width + (x + r)); };
  for (long y = 0; y < h; ++y)
    for (long x = 0; x < w; ++x) ext.blocked[ext_at(x, y)] = g.blocked[static_cast<std::size_t>(y * w + x)];
  // Where the square fits among walkable cells: the only centres the flood may pass, so that it
  // cannot pass a gap in the outer boundary narrower than the square.
  std::vector<std::uint8_t> near_wall, tmp, reached(ext.blocked.size(), 0);
  window_pass(ext, ext.blocked, tmp, true, false, r, r, false);
  window_pass(ext, tmp, near_wall, false, false, r, r, false);
  std::vector<std::uint32_t> stack;
  auto from = [&](std::uint32_t c) {
    if (near_wall[c] != 0 || reached[c] != 0) return;
    flood(
        ext, c, false, [&](std::uint32_t n) { return near_wall[n] != 0 || reached[n] != 0; },
        [&](std::uint32_t n) { reached[n] = 1; }, [](std::uint32_t) {}, stack);
  };
  const auto ew = static_cast<std::uint32_t>(ext.width), eh = static_cast<std::uint32_t>(ext.height);
  for (std::uint32_t x = 0; x < ew; ++x) {
    from(x);
    from((eh - 1) * ew + x);
  }
  for (std::uint32_t y = 0; y < eh; ++y) {
    from(y * ew);
    from(y * ew + ew - 1);
  }
  // The square's reach around the centres reached: the walkable cells of the outside.
  window_pass(ext, reached, tmp, true, false, r, r, false);
  window_pass(ext, tmp, reached, false, false, r, r, false);
  std::size_t blocked = 0;
  for (long y = 0; y < h; ++y) {
    for (long x = 0; x < w; ++x) {
      std::uint8_t& b = g.blocked[static_cast<std::size_t>(y * w + x)];
      if (b != 0 || reached[ext_at(x, y)] == 0) continue;
      b = 1;
      ++blocked;
    }
  }
  return blocked;
}

std::size_t open_walls(WallGrid& g, int side_cells) {
  if (side_cells < 2) return 0;
  const long before = (side_cells - 1) / 2, after = side_cells / 2;
  std::vector<std::uint8_t> a, b;
  window_pass(g, g.blocked, a, true, true, before, after);  // erosion by the square
  window_pass(g, a, b, false, true, before, after);
  window_pass(g, b, a, true, false, after, before);  // dilation by the reflected square
  window_pass(g, a, b, false, false, after, before);
  std::size_t freed = 0;
  for (std::size_t c = 0; c < b.size(); ++c) {
    if (g.blocked[c] != 0 && b[c] == 0) ++freed;
    g.blocked[c] = static_cast<std::uint8_t>(g.blocked[c] != 0 && b[c] != 0);
  }
  return freed;
}

}  // namespace headway
