// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A PNG streamed onto a walls grid, row by row: each pixel judged blocked or walkable by the
// caller's rule, a cell blocked when any of its pixels is (downsampling never opens a wall). Only
// the grid is held in memory, never the image. Shared by the colour extraction and the mask reader.
#include <istream>
#include <string>
#include <vector>

#include "headway/base/diagnostics.hpp"
#include "headway/plan/png_rows.hpp"
#include "headway/plan/wall_extraction.hpp"

namespace headway::wall_raster {

/// "800 × 588 px".
inline std::string size_text(int w, int h) { return std::to_string(w) + " × " + std::to_string(h) + " px"; }

/// Throws InputError when the placement recorded a size and the file's differs (`mask`: the file
/// is a walls mask, which must be the image's size).
void check_placed_size(const std::string& name, const FloorImage& placement, const PngSize& size, bool mask);

/// Says (a warning) that the grid is coarser than the image.
Diagnostic downsampled_warning(const std::string& name, const WallGrid& grid, std::size_t max_cells);

template <typename BlockedPixel>
WallGrid rasterise(std::istream& in, const std::string& name, const FloorImage& placement, bool mask, std::size_t max_cells,
                   BlockedPixel blocked_pixel, std::size_t& walkable_pixels, std::vector<Diagnostic>& warnings) {
  WallGrid g;
  g.placement = placement;
  walkable_pixels = 0;
  read_png_rows(
      in, name,
      [&](const PngSize& s) {
        check_placed_size(name, placement, s, mask);
        g.image_width_px = s.width_px;
        g.image_height_px = s.height_px;
        g.pixels_per_cell = pixels_per_cell_for(s.width_px, s.height_px, max_cells);
        g.width = (s.width_px + g.pixels_per_cell - 1) / g.pixels_per_cell;
        g.height = (s.height_px + g.pixels_per_cell - 1) / g.pixels_per_cell;
        g.blocked.assign(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height), 0);
        if (g.pixels_per_cell > 1) warnings.push_back(downsampled_warning(name, g, max_cells));
      },
      [&](int y, const std::uint8_t* rgba) {
        std::uint8_t* row = g.blocked.data() + static_cast<std::size_t>(y / g.pixels_per_cell) * static_cast<std::size_t>(g.width);
        for (int x = 0; x < g.image_width_px; ++x, rgba += 4) {
          if (blocked_pixel(rgba)) row[x / g.pixels_per_cell] = 1;
          else ++walkable_pixels;
        }
      });
  return g;
}

/// A pixel's colour on white (transparent pixels are the page they were drawn on).
inline void on_white(const std::uint8_t* rgba, double& r, double& g, double& b) {
  const double a = rgba[3] / 255.0, paper = 255.0 * (1.0 - a);
  r = rgba[0] * a + paper;
  g = rgba[1] * a + paper;
  b = rgba[2] * a + paper;
}

}  // namespace headway::wall_raster
