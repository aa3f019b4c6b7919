// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A walls grid (plan/wall_grid.hpp) as wall segments for MPF's WallIndex: every side between a
// walkable and a blocked cell (the grid's own edge counts as blocked), consecutive sides along one
// grid line merged into one segment, placed in the plan through the image's placement. A move that
// starts in a walkable cell and enters a blocked one crosses such a side, so the test is exact for
// particles in walkable cells, and the filter's R-tree works on the grid as on outlines.
#include <array>
#include <vector>

#include "headway/plan/wall_grid.hpp"

namespace headway {

std::vector<std::array<double, 4>> grid_wall_segments(const WallGrid& grid);

}  // namespace headway
