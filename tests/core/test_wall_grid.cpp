// SPDX-License-Identifier: GPL-3.0-or-later
// Walls from a floor image: the extraction on a small drawn floor (a corridor kept, text on it
// removed, the outside blocked), the walls mask read back as written, the grid's walls agreeing
// with outline edges of the same floor under a rotated, shifted placement, and bad images refused
// with the file and what is wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "headway/mapmatching/grid_walls.hpp"
#include "headway/mapmatching/seeded_random.hpp"
#include "headway/mapmatching/wall_index.hpp"
#include "headway/plan/png_rows.hpp"
#include "headway/plan/wall_extraction.hpp"
#include "headway/plan/wall_mask.hpp"

using namespace headway;

namespace {

struct Rgba {
  std::uint8_t r, g, b, a;
};
constexpr Rgba kClear{0, 0, 0, 0}, kBlack{0, 0, 0, 255}, kShop{195, 235, 245, 255}, kText{102, 102, 102, 255},
    kOutline{117, 167, 177, 255};

// A drawing on a canvas of w × h pixels, transparent where nothing is drawn (as the MS floors).
struct Canvas {
  int w, h;
  std::vector<Rgba> px;
  Canvas(int width, int height) : w(width), h(height), px(static_cast<std::size_t>(width * height), kClear) {}
  void fill(int x0, int y0, int x1, int y1, Rgba c) {  // [x0, x1) × [y0, y1)
    for (int y = std::max(0, y0); y < std::min(h, y1); ++y)
      for (int x = std::max(0, x0); x < std::min(w, x1); ++x) px[static_cast<std::size_t>(y * w + x)] = c;
  }
  void frame(int x0, int y0, int x1, int y1, Rgba c) {  // a one-pixel line round the box
    fill(x0, y0, x1, y0 + 1, c);
    fill(x0, y1 - 1, x1, y1, c);
    fill(x0, y0, x0 + 1, y1, c);
    fill(x1 - 1, y0, x1, y1, c);
  }
  std::string png() const {
    return encode_png_rgba({w, h}, [&](int y, std::uint8_t* row) {
      for (int x = 0; x < w; ++x) {
        const Rgba& c = px[static_cast<std::size_t>(y * w + x)];
        row[4 * x] = c.r;
        row[4 * x + 1] = c.g;
        row[4 * x + 2] = c.b;
        row[4 * x + 3] = c.a;
      }
    });
  }
};

// A floor of 200 × 120 px at 0.1 m/px: a black outer boundary with a 2-px gap, two shops (light
// blue with grey outlines) above and below a white corridor (y 50 to 70), a word of grey text on
// the corridor, and a kiosk (a 1.6 m square shop, 2.56 m²: larger than a speck) in it.
Canvas drawn_floor() {
  Canvas c(200, 120);
  c.frame(10, 10, 190, 110, kBlack);
  c.fill(10, 59, 11, 61, kClear);  // a 2-px gap in the boundary line, into the corridor
  c.fill(11, 11, 189, 50, kShop);
  c.frame(11, 11, 189, 50, kOutline);
  c.fill(11, 70, 189, 109, kShop);
  c.frame(11, 70, 189, 109, kOutline);
  for (int k = 0; k < 6; ++k) c.fill(40 + 5 * k, 57, 43 + 5 * k, 63, kText);  // letters, 3 × 6 px
  c.fill(40, 60, 70, 61, kText);  // joined by a stroke, as a word's letters are
  c.fill(150, 52, 166, 68, kShop);
  return c;
}

FloorImage placed(double metres_per_pixel = 0.1) {
  FloorImage im;
  im.path = "floor.png";
  im.metres_per_pixel = metres_per_pixel;
  return im;
}

WallGridResult extract(const std::string& png, const FloorImage& im, const WallImageOptions& o = {}) {
  std::istringstream in(png);
  return extract_walls(in, "floor.png", im, o);
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(WallExtraction, TheCorridorIsWalkableTheTextIsRemovedTheShopsAndTheOutsideAreBlocked) {
  WallImageOptions o;
  o.opening_m = 0.4;  // 4 px at 0.1 m/px: the letters' 3-px strokes go, the kiosk's 16 px stay
  const WallGridResult r = extract(drawn_floor().png(), placed(), o);
  const WallGrid& g = r.grid;
  ASSERT_EQ(g.width, 200);
  ASSERT_EQ(g.height, 120);
  EXPECT_EQ(g.pixels_per_cell, 1);
  EXPECT_FALSE(g.blocked_at(20, 60));   // the corridor
  EXPECT_FALSE(g.blocked_at(185, 55));  // by the boundary, inside
  for (int x = 40; x < 70; ++x) EXPECT_FALSE(g.blocked_at(x, 60)) << "text left at x " << x;
  EXPECT_TRUE(g.blocked_at(155, 60));   // the kiosk
  EXPECT_TRUE(g.blocked_at(50, 30));    // a shop
  EXPECT_TRUE(g.blocked_at(50, 90));
  EXPECT_TRUE(g.blocked_at(5, 60));     // outside, left of the boundary
  EXPECT_TRUE(g.blocked_at(5, 59));     // outside, by the boundary's gap: the outside did not come in
  EXPECT_TRUE(g.blocked_at(100, 5));
  EXPECT_TRUE(g.blocked_at(10, 40));    // the boundary line
  // The corridor's cells are walkable (178 × 20 less the kiosk), and the gap's two pixels, the
  // corridor's mouth, which the outside does not reach.
  EXPECT_FALSE(g.blocked_at(10, 59));
  EXPECT_EQ(g.walkable_cells(), static_cast<std::size_t>(178 * 20 - 16 * 16 + 2));
  // Without the cleaning the text is a wall, and without the outside's blocking the outside walkable.
  WallImageOptions raw;
  raw.opening_m = 0.0;
  raw.speck_area_m2 = 0.0;
  raw.outside_blocked = false;
  const WallGrid u = extract(drawn_floor().png(), placed(), raw).grid;
  EXPECT_TRUE(u.blocked_at(41, 60));
  EXPECT_FALSE(u.blocked_at(5, 60));
  // A flood through walkable cells alone (no gap closed) takes the corridor, the only walkable
  // place, for the outside.
  WallImageOptions no_gap = o;
  no_gap.outside_gap_m = 0.0;
  EXPECT_NE(message_of([&] { extract(drawn_floor().png(), placed(), no_gap); }).find("no closed outer boundary"),
            std::string::npos);
}

TEST(WallExtraction, TheDarknessRuleTakesDarkLinesForWalls) {
  WallImageOptions o;
  o.rule = WallRule::darkness;
  o.opening_m = 0.0;
  const WallGrid g = extract(drawn_floor().png(), placed(), o).grid;
  EXPECT_TRUE(g.blocked_at(10, 40));    // the black line
  EXPECT_FALSE(g.blocked_at(50, 30));   // a light shop is walkable: only its outline is dark (117, 167, 177 → 151)
  EXPECT_FALSE(g.blocked_at(20, 60));
}

TEST(WallExtraction, ASmallSpeckIsRemovedByItsAreaAlone) {
  Canvas c = drawn_floor();
  c.fill(120, 58, 124, 62, kText);  // 0.16 m²
  WallImageOptions o;
  o.opening_m = 0.0;
  EXPECT_FALSE(extract(c.png(), placed(), o).grid.blocked_at(121, 60));
  o.speck_area_m2 = 0.1;
  EXPECT_TRUE(extract(c.png(), placed(), o).grid.blocked_at(121, 60));
}

TEST(WallMask, WrittenAndReadBackItIsTheSameGrid) {
  const WallGrid g = extract(drawn_floor().png(), placed()).grid;
  const std::string png = encode_wall_mask(g);
  std::istringstream in(png);
  const WallGridResult back = read_wall_mask(in, "floor.walls.png", g.placement);
  EXPECT_EQ(back.grid.width, g.width);
  EXPECT_EQ(back.grid.height, g.height);
  EXPECT_EQ(back.grid.blocked, g.blocked);
  EXPECT_TRUE(back.warnings.empty());
  // An 8-bit mask (what an image editor saves) of the same walls reads the same.
  const std::string rgba = encode_png_rgba({g.width, g.height}, [&](int y, std::uint8_t* row) {
    for (int x = 0; x < g.width; ++x) {
      const std::uint8_t v = g.blocked_at(x, y) ? 20 : 240;
      row[4 * x] = row[4 * x + 1] = row[4 * x + 2] = v;
      row[4 * x + 3] = 255;
    }
  });
  std::istringstream in8(rgba);
  EXPECT_EQ(read_wall_mask(in8, "floor.walls.png", g.placement).grid.blocked, g.blocked);
}

TEST(WallMask, AMaskOfAnotherSizeThanTheImageIsRefused) {
  FloorImage im = placed();
  im.width_px = 200;
  im.height_px = 120;
  std::istringstream in(encode_png_1bit({100, 60}, [](int, std::uint8_t* row) { std::fill(row, row + 100, 1); }));
  const std::string m = message_of([&] { read_wall_mask(in, "floor.walls.png", im); });
  EXPECT_NE(m.find("floor.walls.png"), std::string::npos) << m;
  EXPECT_NE(m.find("100 × 60 px"), std::string::npos) << m;
  EXPECT_NE(m.find("200 × 120 px"), std::string::npos) << m;
  std::istringstream black(encode_png_1bit({200, 120}, [](int, std::uint8_t* row) { std::fill(row, row + 200, 0); }));
  EXPECT_NE(message_of([&] { read_wall_mask(black, "floor.walls.png", im); }).find("no walkable"), std::string::npos);
}

TEST(GridWalls, TheyAgreeWithTheOutlinesOfTheSameFloorUnderARotatedShiftedPlacement) {
  // Three rectangular rooms on pixel edges, drawn blocked in a 120 × 80 px image at 0.25 m/px,
  // placed with its origin pixel at (37.5, 61.25) and turned 23° clockwise; the same rooms as
  // outlines in the plan. The image's border is a wall too (the grid's edge), so the outlines
  // include the image's frame.
  const double mpp = 0.25, rot = 23.0;
  FloorImage im;
  im.metres_per_pixel = mpp;
  im.origin_x_px = 37.5;
  im.origin_y_px = 61.25;
  im.rotation_deg = rot;
  const int rooms[3][4] = {{10, 10, 40, 30}, {60, 5, 100, 25}, {30, 45, 90, 70}};  // x0, y0, x1, y1 px
  WallGrid g;
  g.width = 120;
  g.height = 80;
  g.placement = im;
  g.image_width_px = 120;
  g.image_height_px = 80;
  g.blocked.assign(120 * 80, 0);
  std::vector<PlanOutline> outlines;
  auto corner = [&](double px, double py) { return g.cell_to_plan(px, py); };
  for (const auto& r : rooms) {
    for (int y = r[1]; y < r[3]; ++y)
      for (int x = r[0]; x < r[2]; ++x) g.blocked[static_cast<std::size_t>(y * 120 + x)] = 1;
    outlines.push_back({{corner(r[0], r[1]), corner(r[2], r[1]), corner(r[2], r[3]), corner(r[0], r[3]), corner(r[0], r[1])}});
  }
  outlines.push_back({{corner(0, 0), corner(120, 0), corner(120, 80), corner(0, 80), corner(0, 0)}});
  const WallIndex from_grid(grid_wall_segments(g)), from_outlines(outlines);
  EXPECT_EQ(from_grid.size(), 16u);  // every side merged into one segment
  // A rotation turns the image's right into the plan's: a pixel step right is mpp along (cos, −sin).
  const auto [ax, ay] = g.cell_to_plan(0, 0);
  const auto [bx, by] = g.cell_to_plan(1, 0);
  EXPECT_NEAR(bx - ax, mpp * std::cos(rot * M_PI / 180.0), 1e-12);
  EXPECT_NEAR(by - ay, -mpp * std::sin(rot * M_PI / 180.0), 1e-12);
  SeededRandom rng(5);
  int agreed = 0, crossings = 0;
  for (int k = 0; k < 20000; ++k) {
    const double cx = 120.0 * rng.uniform(), cy = 80.0 * rng.uniform();
    if (g.blocked_at(static_cast<long>(cx), static_cast<long>(cy))) continue;
    const auto [x0, y0] = g.cell_to_plan(cx, cy);
    const double h = 2.0 * M_PI * rng.uniform(), l = 8.0 * rng.uniform();
    const double x1 = x0 + l * std::sin(h), y1 = y0 + l * std::cos(h);
    const bool a = from_grid.crosses(x0, y0, x1, y1), b = from_outlines.crosses(x0, y0, x1, y1);
    EXPECT_EQ(a, b) << "move from cell (" << cx << ", " << cy << ")";
    agreed += a == b;
    crossings += a;
  }
  EXPECT_GT(agreed, 10000);
  EXPECT_GT(crossings, 2000);  // both kinds of move were tried
}

TEST(WallExtraction, AnImageOfAnotherSizeThanItsPlacementIsRefusedNamingTheFile) {
  FloorImage im = placed();
  im.width_px = 200;
  im.height_px = 100;
  const std::string m = message_of([&] { extract(drawn_floor().png(), im); });
  EXPECT_NE(m.find("floor.png"), std::string::npos) << m;
  EXPECT_NE(m.find("200 × 120 px"), std::string::npos) << m;
  EXPECT_NE(m.find("placed one of 200 × 100 px"), std::string::npos) << m;
}

TEST(WallExtraction, AnImageWithoutTheWalkableColourIsRefused) {
  Canvas c(50, 40);
  c.fill(0, 0, 50, 40, kShop);
  const std::string m = message_of([&] { extract(c.png(), placed()); });
  EXPECT_NE(m.find("floor.png"), std::string::npos) << m;
  EXPECT_NE(m.find("no walkable colour found"), std::string::npos) << m;
  EXPECT_NE(m.find("rgb(255, 255, 255)"), std::string::npos) << m;
  // White only outside an open floor: nothing is left inside.
  Canvas open(50, 40);
  open.fill(10, 10, 40, 30, kShop);
  EXPECT_NE(message_of([&] { extract(open.png(), placed()); }).find("no closed outer boundary"), std::string::npos);
}

TEST(WallExtraction, WhatIsNotAWholePngIsRefused) {
  EXPECT_NE(message_of([&] { extract("GIF89a not a png", placed()); }).find("floor.png: error: not a PNG image"), std::string::npos);
  const std::string png = drawn_floor().png();
  const std::string m = message_of([&] { extract(png.substr(0, png.size() / 2), placed()); });
  EXPECT_NE(m.find("floor.png"), std::string::npos) << m;
  EXPECT_NE(m.find("not a readable PNG"), std::string::npos) << m;
}

TEST(WallExtraction, AHugeImageIsDownsampledWithAWarningAndItsWallsKept) {
  // 20,000 × 20,000 px (400 million pixels, 0.05 m/px): a floor with a wall one pixel thick across it.
  // The grid holds at most 16 million cells: 5 × 5 px a cell, a cell blocked where any pixel is.
  const int n = 20000;
  const std::string png = encode_png_1bit({n, n}, [&](int y, std::uint8_t* row) {
    const bool edge = y == 0 || y == n - 1;
    for (int x = 0; x < n; ++x) row[x] = (edge || x == 0 || x == n - 1 || x == 12345) ? 0 : 1;
  });
  WallImageOptions o;
  o.outside_blocked = false;
  o.opening_m = 0.0;  // the wall is thinner than a default opening
  const WallGridResult r = extract(png, placed(0.05), o);
  EXPECT_EQ(r.grid.pixels_per_cell, 5);
  EXPECT_EQ(r.grid.width, 4000);
  EXPECT_LE(r.grid.blocked.size(), o.max_cells);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].to_string().find("floor.png: warning: 20000 × 20000 px is more than 16000000 cells"), std::string::npos)
      << r.warnings[0].to_string();
  EXPECT_NE(r.warnings[0].message.find("5 × 5 px (0.25 m)"), std::string::npos) << r.warnings[0].message;
  EXPECT_TRUE(r.grid.blocked_at(12345 / 5, 2000));  // the thin wall survives the downsampling
  EXPECT_FALSE(r.grid.blocked_at(1000, 2000));
  EXPECT_DOUBLE_EQ(r.grid.metres_per_cell(), 0.25);
}
