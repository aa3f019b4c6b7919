// SPDX-License-Identifier: GPL-3.0-or-later
// Walls from a floor image's colours: classify, remove specks, block the outside.
#include "headway/plan/wall_extraction.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "wall_raster.hpp"

namespace headway {

const char* to_string(WallRule r) { return r == WallRule::colour ? "colour" : "darkness"; }

bool parse_wall_rule(std::string_view name, WallRule& r) {
  if (name == "colour") r = WallRule::colour;
  else if (name == "darkness") r = WallRule::darkness;
  else return false;
  return true;
}

int pixels_per_cell_for(int width_px, int height_px, std::size_t max_cells) {
  const std::size_t limit = std::max<std::size_t>(1, max_cells);
  int k = 1;
  auto cells = [&](int side) {
    return static_cast<std::size_t>((width_px + side - 1) / side) * static_cast<std::size_t>((height_px + side - 1) / side);
  };
  while (cells(k) > limit) ++k;
  return k;
}

namespace wall_raster {

void check_placed_size(const std::string& name, const FloorImage& placement, const PngSize& size, bool mask) {
  if (placement.width_px <= 0 || placement.height_px <= 0) return;
  if (placement.width_px == size.width_px && placement.height_px == size.height_px) return;
  const std::string is = size_text(size.width_px, size.height_px), placed = size_text(placement.width_px, placement.height_px);
  throw InputError(name, 0, mask ? "the walls mask is " + is + " but the floor image is " + placed + ": a mask must be the image's size"
                                 : "the image is " + is + " but the plan placed one of " + placed +
                                       ": its walls would not line up with the plan (place the image again)");
}

Diagnostic downsampled_warning(const std::string& name, const WallGrid& g, std::size_t max_cells) {
  char metres[32];
  std::snprintf(metres, sizeof metres, "%.3g", g.metres_per_cell());
  return {Severity::warning, name, 0,
          size_text(g.image_width_px, g.image_height_px) + " is more than " + std::to_string(max_cells) +
              " cells (mpf.walls_max_cells): the walls are on a grid of " + std::to_string(g.width) + " × " +
              std::to_string(g.height) + " cells of " + std::to_string(g.pixels_per_cell) + " × " +
              std::to_string(g.pixels_per_cell) + " px (" + metres + " m), a cell blocked where any of its pixels is"};
}

}  // namespace wall_raster

namespace {

std::string colour_text(const WallImageOptions& o) {
  return "rgb(" + std::to_string(o.walkable_red) + ", " + std::to_string(o.walkable_green) + ", " +
         std::to_string(o.walkable_blue) + ")";
}

}  // namespace

WallGridResult extract_walls(std::istream& in, const std::string& name, const FloorImage& image, const WallImageOptions& o) {
  WallGridResult out;
  std::size_t walkable_px = 0;
  const double tol2 = o.colour_tolerance * o.colour_tolerance;
  auto blocked_pixel = [&](const std::uint8_t* rgba) {
    double r = 0.0, g = 0.0, b = 0.0;
    wall_raster::on_white(rgba, r, g, b);
    if (o.rule == WallRule::darkness) return 0.299 * r + 0.587 * g + 0.114 * b < o.dark_below;
    const double dr = r - o.walkable_red, dg = g - o.walkable_green, db = b - o.walkable_blue;
    return dr * dr + dg * dg + db * db > tol2;
  };
  out.grid = wall_raster::rasterise(in, name, image, false, o.max_cells, blocked_pixel, walkable_px, out.warnings);
  if (walkable_px == 0) {
    throw InputError(name, 0, o.rule == WallRule::colour
                                  ? "no walkable colour found: no pixel within " + std::to_string(std::lround(o.colour_tolerance)) +
                                        " (mpf.walls_colour_tolerance) of " + colour_text(o) + " (mpf.walls_walkable_*)"
                                  : "no walkable pixel: every pixel is darker than " + std::to_string(std::lround(o.dark_below)) +
                                        " (mpf.walls_dark_below)");
  }
  const double cell_m = out.grid.metres_per_cell();
  if (o.outside_blocked) block_outside(out.grid, static_cast<int>(std::lround(0.5 * o.outside_gap_m / cell_m)));
  open_walls(out.grid, static_cast<int>(std::lround(o.opening_m / cell_m)));
  remove_specks(out.grid, static_cast<std::size_t>(std::ceil(o.speck_area_m2 / (cell_m * cell_m))));
  if (out.grid.walkable_cells() == 0) {
    throw InputError(name, 0,
                     "no walkable cell is left inside the floor: every walkable pixel is reached from the image's border "
                     "(the floor has no closed outer boundary: turn mpf.walls_outside off to keep them)");
  }
  return out;
}

WallGridResult extract_walls(const FloorImage& image, const WallImageOptions& o) {
  std::ifstream in(image.path, std::ios::binary);
  if (!in) throw InputError(image.path, 0, "cannot open the floor image");
  return extract_walls(in, image.path, image, o);
}

}  // namespace headway
