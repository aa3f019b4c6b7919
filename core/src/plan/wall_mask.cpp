// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/plan/wall_mask.hpp"

#include <filesystem>
#include <fstream>

#include "headway/io/file_output.hpp"
#include "headway/plan/plan_beside.hpp"
#include "wall_raster.hpp"

namespace headway {
namespace fs = std::filesystem;

std::string wall_mask_path(const FloorImage& image) {
  const fs::path folder = fs::path(image.path).parent_path();
  if (!image.walls_mask.empty()) {
    const fs::path m(image.walls_mask);
    return (m.is_absolute() ? m : folder / m).lexically_normal().string();
  }
  if (image.path.empty()) return {};
  fs::path beside(image.path);
  beside.replace_extension(".walls.png");
  std::error_code ec;
  return fs::exists(beside, ec) ? beside.string() : std::string();
}

WallGridResult read_wall_mask(std::istream& in, const std::string& name, const FloorImage& image, std::size_t max_cells) {
  FloorImage placed = image;
  if ((placed.width_px <= 0 || placed.height_px <= 0) && !image.path.empty()) {
    if (const auto size = png_size(image.path)) std::tie(placed.width_px, placed.height_px) = *size;
  }
  WallGridResult out;
  std::size_t walkable_px = 0;
  auto blocked_pixel = [](const std::uint8_t* rgba) {
    double r = 0.0, g = 0.0, b = 0.0;
    wall_raster::on_white(rgba, r, g, b);
    return 0.299 * r + 0.587 * g + 0.114 * b < 127.5;
  };
  out.grid = wall_raster::rasterise(in, name, placed, true, max_cells, blocked_pixel, walkable_px, out.warnings);
  out.grid.placement = image;
  if (walkable_px == 0) throw InputError(name, 0, "the walls mask has no walkable (white) pixel");
  return out;
}

WallGridResult read_wall_mask(const std::string& mask_path, const FloorImage& image, std::size_t max_cells) {
  std::ifstream in(mask_path, std::ios::binary);
  if (!in) throw InputError(mask_path, 0, "cannot open the walls mask");
  return read_wall_mask(in, mask_path, image, max_cells);
}

std::string encode_wall_mask(const WallGrid& g) {
  const int k = g.pixels_per_cell;
  return encode_png_1bit({g.image_width_px, g.image_height_px}, [&](int y, std::uint8_t* row) {
    for (int x = 0; x < g.image_width_px; ++x) row[x] = g.blocked_at(x / k, y / k) ? 0 : 1;
  });
}

void write_wall_mask(const std::string& path, const WallGrid& grid) { write_file_atomically(path, encode_wall_mask(grid)); }

}  // namespace headway
