// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Walls from a floor image's colours: each pixel walkable or wall (the walkable colour within a
// tolerance, or a darkness threshold); everything outside the floor's outer boundary (walkable
// pixels connected to the image's border) blocked; then thin walls (text strokes, hairlines) opened
// and small wall specks (what is left of a label, a stray mark) removed. The outside is blocked
// first so that a thin outer boundary line, backed by the blocked outside, survives the opening. Transparent pixels count as white, the page they were drawn on.
// How the options were chosen and their figures: docs/map_matching.md, "Walls from a floor image".
#include <cstddef>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "headway/base/diagnostics.hpp"
#include "headway/plan/wall_grid.hpp"

namespace headway {

enum class WallRule {
  colour,    ///< walkable where the colour is within the tolerance of the walkable colour
  darkness,  ///< wall where the luminance is below the threshold (a drawing of walls as lines)
};
const char* to_string(WallRule r);
/// "colour" or "darkness"; false, `r` untouched, for anything else.
bool parse_wall_rule(std::string_view name, WallRule& r);

struct WallImageOptions {
  WallRule rule = WallRule::colour;
  int walkable_red = 255, walkable_green = 255, walkable_blue = 255;  ///< the walkable colour, 0–255
  double colour_tolerance = 40.0;  ///< largest RGB distance (0–442) from it that is still walkable
  double dark_below = 128.0;       ///< luminance (0–255) under which a pixel is wall, rule darkness
  double opening_m = 1.2;          ///< walls thinner than this become walkable (opening by a square this wide); 0: none
  double speck_area_m2 = 2.0;      ///< blocked regions smaller than this, not touching the border, become walkable
  bool outside_blocked = true;     ///< walkable regions reached from the image's border are outside the floor
  double outside_gap_m = 3.0;      ///< gaps in the outer boundary up to this wide do not let the outside in
  std::size_t max_cells = 16'000'000;  ///< beyond this the grid is downsampled (k × k pixels a cell)
  bool operator==(const WallImageOptions&) const = default;
};

struct WallGridResult {
  WallGrid grid;
  std::vector<Diagnostic> warnings;  ///< downsampling, specks removed
};

/// The walls of `image` (its file, placed as given). Throws InputError naming the file when it is
/// no readable PNG, when its size differs from the placement's recorded size, or when no walkable
/// cell is left (no pixel of the walkable colour, or every one outside the floor).
WallGridResult extract_walls(const FloorImage& image, const WallImageOptions& options);
/// The same from an image's bytes in `in`, reported under `name`.
WallGridResult extract_walls(std::istream& in, const std::string& name, const FloorImage& image,
                             const WallImageOptions& options);

/// The pixels of a cell side so that the image fits in `max_cells` cells (1 when it does).
int pixels_per_cell_for(int width_px, int height_px, std::size_t max_cells);

/// Blocked regions (8-connected) of fewer than `max_cells_area` cells that do not touch the grid's
/// border become walkable. Returns how many regions were removed.
std::size_t remove_specks(WallGrid& grid, std::size_t max_cells_area);
/// The outside of the floor blocked: the walkable cells a square of side 2 × gap_cells + 1 reaches
/// from beyond the grid's border, moving through walkable cells (4-connected), so that a gap in
/// the outer boundary narrower than the square does not let the outside in. Returns the cells blocked.
std::size_t block_outside(WallGrid& grid, int gap_cells);
/// Morphological opening of the blocked cells by a square of `side_cells` (erosion, then dilation):
/// walls thinner than the square (text strokes, hairlines) become walkable, thicker ones keep their
/// shape. Cells off the grid count as blocked. Returns the cells freed; a side under 2 changes nothing.
std::size_t open_walls(WallGrid& grid, int side_cells);

}  // namespace headway
