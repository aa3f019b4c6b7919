// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the walls image fuzz target does with one input: the bytes as a floor image (walls from its
// colours) and as a walls mask; a grid Headway made must write as a mask that reads back the same.
#include <sstream>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "headway/plan/wall_extraction.hpp"
#include "headway/plan/wall_mask.hpp"

namespace headway::fuzz {

inline void walls_image(std::string_view in) {
  FloorImage im;
  im.metres_per_pixel = 0.1;
  WallImageOptions o;
  o.max_cells = 65536;  // a header may claim a million pixels square: the grid stays small
  try {
    std::istringstream image{std::string(in)};
    extract_walls(image, "fuzz.png", im, o);
  } catch (const InputError&) {
  }
  std::istringstream mask{std::string(in)};
  const WallGridResult r = read_wall_mask(mask, "fuzz.walls.png", im, o.max_cells);
  if (r.grid.pixels_per_cell != 1) return;  // a downsampled grid writes back at the image's size, coarser
  std::istringstream back(encode_wall_mask(r.grid));
  if (read_wall_mask(back, "rewritten.walls.png", im, o.max_cells).grid.blocked != r.grid.blocked) {
    throw FuzzFinding("a walls mask written back reads differently");
  }
}

}  // namespace headway::fuzz
