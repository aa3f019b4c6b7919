// SPDX-License-Identifier: GPL-3.0-or-later
// Walls painted by hand (plan/wall_paint.hpp): a stroke sets the cells within the brush of its
// path and no others, shares the tiles it does not touch, follows the image's placement; MPF runs
// in painted walls; and a walls mask written again is read again, never served stale from the
// image walls' cache.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "headway/pipeline/mpf_walls.hpp"
#include "headway/plan/png_rows.hpp"
#include "headway/plan/wall_mask.hpp"
#include "headway/plan/wall_paint.hpp"
#include "test_support.hpp"

using namespace headway;
using headway::test::TempDir;

namespace {

// A 300 × 200 cell grid, every cell walkable, 0.1 m a pixel, the origin pixel (100, 50): plan x
// 0 m at pixel column 100, plan y 0 m at pixel row 50, y up.
WallGrid open_grid(int pixels_per_cell = 1) {
  WallGrid g;
  g.pixels_per_cell = pixels_per_cell;
  g.image_width_px = 300 * pixels_per_cell;
  g.image_height_px = 200 * pixels_per_cell;
  g.width = 300;
  g.height = 200;
  g.placement.metres_per_pixel = 0.1;
  g.placement.origin_x_px = 100.0;
  g.placement.origin_y_px = 50.0;
  g.blocked.assign(300 * 200, 0);
  return g;
}

std::size_t blocked_cells(const PaintedWalls& w) {
  std::size_t n = 0;
  for (int y = 0; y < w.height(); ++y) {
    for (int x = 0; x < w.width(); ++x) n += w.blocked_at(x, y) ? 1 : 0;
  }
  return n;
}

}  // namespace

TEST(WallPaint, AStrokeBlocksTheCellsWithinTheBrushOfItsPathAndNoOthers) {
  const PaintedWalls before(open_grid());
  WallStroke s;
  s.points_m = {{0.0, 0.0}, {10.0, 0.0}};  // 10 m east along plan y = 0 (pixel row 50)
  s.brush_radius_m = 0.5;                  // 5 cells
  std::size_t changed = 0;
  const PaintedWalls after = before.painted(s, &changed);
  EXPECT_EQ(changed, blocked_cells(after));
  EXPECT_TRUE(after.blocked_at(150, 50));   // on the path, 5 m east
  EXPECT_TRUE(after.blocked_at(150, 45));   // 0.45 m north of it (the cell's centre)
  EXPECT_FALSE(after.blocked_at(150, 44));  // 0.55 m: outside the brush
  EXPECT_FALSE(after.blocked_at(150, 55));
  EXPECT_TRUE(after.blocked_at(96, 50));    // round ends: 0.35 m before the start
  EXPECT_FALSE(after.blocked_at(94, 50));
  EXPECT_FALSE(before.blocked_at(150, 50));  // the version painted on is unchanged
  EXPECT_EQ(blocked_cells(before), 0u);
  // 10 m × 1 m plus the round ends' disc, about 100 × 10 + π × 25 cells.
  EXPECT_NEAR(static_cast<double>(changed), 1000.0 + 3.14159 * 25.0, 30.0);
  // Erasing along the same path frees them all again.
  s.blocked = false;
  const PaintedWalls erased = after.painted(s, &changed);
  EXPECT_EQ(blocked_cells(erased), 0u);
  EXPECT_TRUE(erased.same_cells(before));
  EXPECT_FALSE(after.same_cells(before));
  // A stroke that changes nothing counts nothing.
  before.painted(s, &changed);
  EXPECT_EQ(changed, 0u);
}

TEST(WallPaint, AStrokeCopiesOnlyTheTilesItTouches) {
  WallGrid big = open_grid();
  big.width = big.image_width_px = 2048;
  big.height = big.image_height_px = 2048;
  big.blocked.assign(2048u * 2048u, 0);
  const PaintedWalls before(big);
  ASSERT_EQ(before.tile_count(), 32u * 32u);
  WallStroke dab;
  dab.points_m = {{0.5, -0.5}};  // cells (105, 55): one tile (1, 0)
  dab.brush_radius_m = 0.3;
  const PaintedWalls after = before.painted(dab);
  EXPECT_EQ(after.tiles_shared_with(before), before.tile_count() - 1);
  EXPECT_TRUE(after.blocked_at(105, 55));
  EXPECT_EQ(after.grid().walkable_cells(), 2048u * 2048u - blocked_cells(after));
}

TEST(WallPaint, TheGridFollowsTheImagesPlacementAndDownsampledCells) {
  // 2 × 2 pixels a cell: the brush's radius is in metres, 0.2 m a cell.
  const PaintedWalls coarse(open_grid(2));
  WallStroke dab;
  dab.points_m = {{0.0, 0.0}};  // pixel (100, 50): cell (50, 25)
  dab.brush_radius_m = 0.15;
  const PaintedWalls painted = coarse.painted(dab);
  EXPECT_TRUE(painted.blocked_at(50, 25));
  EXPECT_TRUE(painted.blocked_at(49, 24));
  EXPECT_FALSE(painted.blocked_at(51, 25));
  EXPECT_FALSE(painted.blocked_at(50, 26));
  EXPECT_TRUE(painted.grid().blocked_at_plan(-0.1, 0.1));  // cell (49, 24)
  // The image moved 5 m east: the same cells, now 5 m further east in the plan.
  FloorImage moved = painted.geometry().placement;
  moved.origin_x_px -= 50.0;
  const WallGrid g = painted.placed(moved).grid();
  EXPECT_TRUE(g.blocked_at_plan(4.9, 0.1));
  EXPECT_FALSE(g.blocked_at_plan(-0.1, 0.1));
  EXPECT_EQ(painted.placed(moved).tiles_shared_with(painted), painted.tile_count());
}

TEST(WallPaint, MpfTakesThePaintedWallsWhereItsWallsComeFromTheImage) {
  TempDir dir;
  const std::string image = dir.file("floor.png");  // the image's size: what the painted walls are checked against
  std::ofstream(image, std::ios::binary) << encode_png_rgba({300, 200}, [](int, std::uint8_t* row) {
    for (int x = 0; x < 300 * 4; ++x) row[x] = 255;
  });
  Plan plan;
  plan.image = open_grid().placement;
  plan.image->path = image;
  MpfOptions o;
  o.walls = WallSource::image;
  auto painted = std::make_shared<const PaintedWalls>(PaintedWalls(open_grid()).painted({{{0.0, -2.0}, {0.0, 2.0}}, 0.3, true}));
  const MpfWalls w = mpf_walls(plan, o, "", painted);
  ASSERT_TRUE(w.index) << w.why_not;
  EXPECT_EQ(w.source, "painted");
  EXPECT_TRUE(w.grid->blocked_at_plan(0.0, 0.0));
  EXPECT_FALSE(w.grid->blocked_at_plan(1.0, 0.0));
  EXPECT_EQ(mpf_walls(plan, o, "", painted).index, w.index);  // built once for these walls
  // Painted over an image of another size: refused, naming the image.
  WallGrid other = open_grid();
  other.image_width_px = 301;
  const MpfWalls refused = mpf_walls(plan, o, "", std::make_shared<const PaintedWalls>(other));
  EXPECT_FALSE(refused.index);
  EXPECT_EQ(refused.why_not_file, image);
  EXPECT_NE(refused.why_not.find("301 x 200 px, the floor image is 300 x 200 px"), std::string::npos) << refused.why_not;
  // Walls from the outlines ignore them.
  o.walls = WallSource::outlines;
  EXPECT_EQ(mpf_walls(plan, o, "", painted).source, "outlines");
}

TEST(WallPaint, AMaskWrittenAgainWithTheSameTimestampIsReadAgain) {
  TempDir dir;
  Plan plan;
  plan.image = open_grid().placement;
  plan.image->path = dir.file("floor.png");
  plan.image->width_px = 300;
  plan.image->height_px = 200;
  plan.image->walls_mask = dir.file("floor.walls.png");
  MpfOptions o;
  o.walls = WallSource::image;
  PaintedWalls walls(open_grid());
  write_wall_mask(plan.image->walls_mask, walls.grid());
  const auto written = std::filesystem::last_write_time(plan.image->walls_mask);
  const MpfWalls first = mpf_walls(plan, o, "");
  ASSERT_TRUE(first.grid) << first.why_not;
  EXPECT_FALSE(first.grid->blocked_at_plan(0.0, 0.0));
  // A wall painted and the mask saved again at once: same size of file, same modification time.
  write_wall_mask(plan.image->walls_mask, walls.painted({{{0.0, -2.0}, {0.0, 2.0}}, 0.3, true}).grid());
  std::filesystem::last_write_time(plan.image->walls_mask, written);
  const MpfWalls second = mpf_walls(plan, o, "");
  ASSERT_TRUE(second.grid) << second.why_not;
  EXPECT_TRUE(second.grid->blocked_at_plan(0.0, 0.0));
}
