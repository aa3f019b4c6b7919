// SPDX-License-Identifier: GPL-3.0-or-later
// MPF with walls from the plan's floor image (mpf.walls image): a walls mask beside the image is
// taken, a start in a blocked cell is moved to the nearest walkable cell or, with none near, MPF
// does not run and says why; a plan without an image, or with a bad one, gives a warning, never a
// throw.
#include <gtest/gtest.h>

#include "headway/io/read_recording.hpp"
#include "headway/pipeline/analysis.hpp"
#include "headway/plan/png_rows.hpp"
#include "headway/plan/wall_mask.hpp"
#include "headway/simulation/simulator.hpp"
#include "test_support.hpp"

using namespace headway;
using headway::test::TempDir;
using headway::test::write_file;

namespace {

// The rectangle walk (30 m east, 17 m south of its start at the plan's origin) on a 400 × 400 px
// image at 0.25 m/px whose pixel (100, 100) is the start; the mask's pixels walkable where `walkable(x, y)`.
struct ImageWalk {
  SimResult sim = simulate_walk(scenario_by_name("rectangle-3rd-floor"));
  AnalysisOptions options;
  ImageWalk(const TempDir& dir, const std::function<bool(int, int)>& walkable) {
    const std::string mask = write_file(dir.file("floor.walls.png"), encode_png_1bit({400, 400}, [&](int y, std::uint8_t* row) {
                                          for (int x = 0; x < 400; ++x) row[x] = walkable(x, y) ? 1 : 0;
                                        }));
    FloorImage im;
    im.path = dir.file("floor.png");  // the walls come from the mask beside it
    im.metres_per_pixel = 0.25;
    im.origin_x_px = 100.0;
    im.origin_y_px = 100.0;
    options.plan = sim.plan;
    options.plan->image = im;
    options.mpf.walls = WallSource::image;
    EXPECT_EQ(wall_mask_path(im), mask);
  }
  Analysis run() const { return analyse(read_ipin_log(sim.ipin_log, "walk.txt"), options); }
};

bool said(const Analysis& a, const std::string& what) {
  for (const Diagnostic& d : a.warnings) {
    if (d.to_string().find(what) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

TEST(MpfImageWalls, AMaskBesideTheImageGivesMpfItsWalls) {
  TempDir dir;
  // Walkable within 5 m of the walk's rectangle (x 0 to 30 m, y 0 to −17 m), blocked elsewhere.
  const ImageWalk w(dir, [](int x, int y) { return x >= 80 && x < 240 && y >= 80 && y < 190; });
  const Analysis a = w.run();
  ASSERT_TRUE(a.has(Method::mpf)) << (a.warnings.empty() ? "" : a.warnings[0].to_string());
  EXPECT_EQ(a.walls_source, "mask");
  EXPECT_EQ(a.walls_file, dir.file("floor.walls.png"));
  ASSERT_TRUE(a.wall_grid);
  EXPECT_EQ(a.wall_grid->width, 400);
  EXPECT_EQ(a.walls->size(), 4u);  // the walkable box's four sides
  // Outlines asked for: this plan has none, so no MPF.
  ImageWalk outlines(dir, [](int, int) { return true; });
  outlines.options.mpf.walls = WallSource::outlines;
  EXPECT_FALSE(outlines.run().has(Method::mpf));
  outlines.options.mpf.walls = WallSource::automatic;  // auto: the image, as the plan has no outlines
  EXPECT_TRUE(outlines.run().has(Method::mpf));
}

TEST(MpfImageWalls, AStartInABlockedCellMovesToTheNearestWalkableCellOrMpfDoesNotRun) {
  TempDir near_dir, far_dir;
  // Blocked within 0.5 m of the start (pixels 98 to 101): MPF starts from a cell beside it.
  const ImageWalk near(near_dir, [](int x, int y) { return !(x >= 98 && x < 102 && y >= 98 && y < 102); });
  const Analysis a = near.run();
  EXPECT_TRUE(a.has(Method::mpf));
  EXPECT_TRUE(said(a, "floor.walls.png: warning: the walk's start (0.00, 0.00) m lies in a blocked cell"));
  EXPECT_TRUE(said(a, "MPF starts from the nearest walkable cell"));
  // Everything blocked but a far corner: every particle would start in a wall.
  const ImageWalk far(far_dir, [](int x, int y) { return x > 380 && y > 380; });
  const Analysis b = far.run();
  EXPECT_FALSE(b.has(Method::mpf));
  EXPECT_TRUE(b.has(Method::rkhd));
  EXPECT_TRUE(said(b, "no walkable cell is within 2 m: MPF did not run")) << b.warnings.size();
  EXPECT_NE(b.mpf_why_not.find("blocked cell"), std::string::npos) << b.mpf_why_not;
}

TEST(MpfImageWalls, APlanWithoutAnImageOrWithABadOneGivesAWarningNotAnError) {
  TempDir dir;
  ImageWalk w(dir, [](int, int) { return true; });
  w.options.plan->image.reset();
  Analysis a;
  ASSERT_NO_THROW(a = w.run());
  EXPECT_FALSE(a.has(Method::mpf));
  EXPECT_TRUE(said(a, "the plan has no floor image to take walls from (mpf.walls image): MPF did not run"));
  // The mask of another size than the image's recorded one.
  ImageWalk sized(dir, [](int, int) { return true; });
  sized.options.plan->image->width_px = 800;
  sized.options.plan->image->height_px = 400;
  ASSERT_NO_THROW(a = sized.run());
  EXPECT_FALSE(a.has(Method::mpf));
  EXPECT_TRUE(said(a, "floor.walls.png: warning: the walls mask is 400 × 400 px but the floor image is 800 × 400 px"));
}
