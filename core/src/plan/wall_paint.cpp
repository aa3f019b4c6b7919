// SPDX-License-Identifier: GPL-3.0-or-later
// Walls painted by hand: the cells a brush stroke covers, and the tiled grid the strokes change.
#include "headway/plan/wall_paint.hpp"

#include <algorithm>
#include <cmath>

namespace headway {

namespace {

// Squared distance from (px, py) to the segment from a to b.
double distance2_to_segment(double px, double py, std::pair<double, double> a, std::pair<double, double> b) {
  const double dx = b.first - a.first, dy = b.second - a.second;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? ((px - a.first) * dx + (py - a.second) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = a.first + t * dx - px, ey = a.second + t * dy - py;
  return ex * ex + ey * ey;
}

}  // namespace

void for_each_stroke_cell(const WallGrid& grid, const WallStroke& stroke, const std::function<void(int, int)>& cell) {
  const double radius = stroke.brush_radius_m / grid.metres_per_cell();  // the cells are squares: metres scale alike
  if (stroke.points_m.empty() || !(radius > 0.0) || !std::isfinite(radius) || grid.width <= 0 || grid.height <= 0) return;
  std::vector<std::pair<double, double>> path;  // in cells
  for (const auto& [x, y] : stroke.points_m) {
    const auto c = grid.plan_to_cell(x, y);
    if (std::isfinite(c.first) && std::isfinite(c.second)) path.push_back(c);
  }
  if (path.empty()) return;
  if (path.size() == 1) path.push_back(path.front());  // a dab: a segment of no length
  double lo_x = INFINITY, hi_x = -INFINITY, lo_y = INFINITY, hi_y = -INFINITY;
  for (const auto& [x, y] : path) {
    lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x), lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
  }
  auto clamp_to = [](double v, int n) { return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(n))); };
  const int x0 = clamp_to(std::floor(lo_x - radius), grid.width), x1 = clamp_to(std::ceil(hi_x + radius), grid.width);
  const int y0 = clamp_to(std::floor(lo_y - radius), grid.height), y1 = clamp_to(std::ceil(hi_y + radius), grid.height);
  if (x0 >= x1 || y0 >= y1) return;
  // Each cell once, though the brush's discs along the path overlap.
  const auto span = static_cast<std::size_t>(x1 - x0);
  std::vector<bool> seen(span * static_cast<std::size_t>(y1 - y0), false);
  const double r2 = radius * radius;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const auto a = path[k], b = path[k + 1];
    const int sx0 = clamp_to(std::floor(std::min(a.first, b.first) - radius), grid.width);
    const int sx1 = clamp_to(std::ceil(std::max(a.first, b.first) + radius), grid.width);
    const int sy0 = clamp_to(std::floor(std::min(a.second, b.second) - radius), grid.height);
    const int sy1 = clamp_to(std::ceil(std::max(a.second, b.second) + radius), grid.height);
    for (int cy = sy0; cy < sy1; ++cy) {
      for (int cx = sx0; cx < sx1; ++cx) {
        const std::size_t at = static_cast<std::size_t>(cy - y0) * span + static_cast<std::size_t>(cx - x0);
        if (seen[at] || distance2_to_segment(cx + 0.5, cy + 0.5, a, b) > r2) continue;
        seen[at] = true;
        cell(cx, cy);
      }
    }
  }
}

PaintedWalls::PaintedWalls(const WallGrid& grid) : geometry_(grid) {
  geometry_.blocked.clear();
  geometry_.blocked.shrink_to_fit();
  tiles_x_ = (grid.width + kTileCells - 1) / kTileCells;
  tiles_y_ = (grid.height + kTileCells - 1) / kTileCells;
  tiles_.reserve(static_cast<std::size_t>(tiles_x_) * static_cast<std::size_t>(tiles_y_));
  for (int ty = 0; ty < tiles_y_; ++ty) {
    for (int tx = 0; tx < tiles_x_; ++tx) {
      auto tile = std::make_shared<Tile>(static_cast<std::size_t>(kTileCells) * kTileCells, std::uint8_t{1});
      for (int j = 0; j < kTileCells; ++j) {
        for (int i = 0; i < kTileCells; ++i) {
          (*tile)[static_cast<std::size_t>(j) * kTileCells + static_cast<std::size_t>(i)] =
              grid.blocked_at(tx * kTileCells + i, ty * kTileCells + j) ? 1 : 0;
        }
      }
      tiles_.push_back(std::move(tile));
    }
  }
}

bool PaintedWalls::blocked_at(long cx, long cy) const {
  if (cx < 0 || cy < 0 || cx >= geometry_.width || cy >= geometry_.height) return true;
  return tile_of(cx, cy)[static_cast<std::size_t>(cy % kTileCells) * kTileCells + static_cast<std::size_t>(cx % kTileCells)] != 0;
}

PaintedWalls PaintedWalls::painted(const WallStroke& stroke, std::size_t* changed) const {
  PaintedWalls out = *this;  // every tile shared until a cell of it changes
  std::vector<std::shared_ptr<Tile>> own(out.tiles_.size());  // the tiles copied, written through
  std::size_t count = 0;
  const std::uint8_t value = stroke.blocked ? 1 : 0;
  for_each_stroke_cell(geometry_, stroke, [&](int cx, int cy) {
    const std::size_t t = static_cast<std::size_t>(cy / kTileCells) * static_cast<std::size_t>(tiles_x_) +
                          static_cast<std::size_t>(cx / kTileCells);
    const std::size_t at = static_cast<std::size_t>(cy % kTileCells) * kTileCells + static_cast<std::size_t>(cx % kTileCells);
    if ((*out.tiles_[t])[at] == value) return;
    if (!own[t]) {
      own[t] = std::make_shared<Tile>(*out.tiles_[t]);
      out.tiles_[t] = own[t];
    }
    (*own[t])[at] = value;
    ++count;
  });
  if (changed) *changed = count;
  return out;
}

PaintedWalls PaintedWalls::placed(const FloorImage& placement) const {
  PaintedWalls out = *this;
  out.geometry_.placement = placement;
  return out;
}

WallGrid PaintedWalls::grid() const {
  WallGrid g = geometry_;
  const auto w = static_cast<std::size_t>(g.width);
  g.blocked.assign(w * static_cast<std::size_t>(g.height), 0);
  for (int cy = 0; cy < g.height; ++cy) {  // row by row, a tile's run of the row at a time
    for (int tx = 0; tx < tiles_x_; ++tx) {
      const Tile& tile = tile_of(static_cast<long>(tx) * kTileCells, cy);
      const auto from = tile.begin() + static_cast<std::ptrdiff_t>(cy % kTileCells) * kTileCells;
      const int run = std::min(kTileCells, g.width - tx * kTileCells);
      std::copy(from, from + run, g.blocked.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(cy) * w) + tx * kTileCells);
    }
  }
  return g;
}

bool PaintedWalls::same_cells(const PaintedWalls& other) const {
  if (width() != other.width() || height() != other.height()) return false;
  for (std::size_t t = 0; t < tiles_.size(); ++t) {
    if (tiles_[t] != other.tiles_[t] && *tiles_[t] != *other.tiles_[t]) return false;
  }
  return true;
}

std::size_t PaintedWalls::tiles_shared_with(const PaintedWalls& other) const {
  std::size_t n = 0;
  for (std::size_t t = 0; t < std::min(tiles_.size(), other.tiles_.size()); ++t) n += tiles_[t] == other.tiles_[t] ? 1 : 0;
  return n;
}

}  // namespace headway
