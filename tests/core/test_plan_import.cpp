// SPDX-License-Identifier: GPL-3.0-or-later
// Importing vector floor plans and suggesting corridor directions from geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "headway/base/angles.hpp"
#include "headway/base/diagnostics.hpp"
#include "headway/plan/plan_import.hpp"
#include "headway/io/read_recording.hpp"
#include "headway/simulation/simulator.hpp"
#include "headway/pipeline/analysis.hpp"
#include "headway/io/text_scan.hpp"
#include "test_support.hpp"

using namespace headway;

TEST(SuggestDirections, FindsTheAxesOfARotatedGrid) {
  std::vector<std::array<double, 4>> segs;
  const double a = deg_to_rad(20.0);
  for (int k = 0; k < 10; ++k) {  // a grid of streets at 20° and 110°, with a short diagonal
    const double o = 5.0 * k;
    segs.push_back({o * std::cos(a), -o * std::sin(a), o * std::cos(a) + 50 * std::sin(a), -o * std::sin(a) + 50 * std::cos(a)});
    segs.push_back({o * std::sin(a), o * std::cos(a), o * std::sin(a) + 30 * std::cos(a), o * std::cos(a) - 30 * std::sin(a)});
  }
  segs.push_back({0, 0, 3, 3});
  const auto d = suggest_directions(segs);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_NEAR(d[0].direction_deg, 20.0, 0.01);  // the longer streets first
  EXPECT_NEAR(d[1].direction_deg, 110.0, 0.01);
  EXPECT_DOUBLE_EQ(d[0].strength, 1.0);
}

TEST(SuggestDirections, FromAnImageOfStripes) {
  const int w = 200, h = 200;
  std::vector<std::uint8_t> img(static_cast<std::size_t>(w * h), 255);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if ((x / 20) % 2 == 0) img[static_cast<std::size_t>(y * w + x)] = 0;  // vertical stripes: north-south edges
    }
  const auto d = suggest_directions_from_image(img, w, h);
  ASSERT_FALSE(d.empty());
  EXPECT_NEAR(d[0].direction_deg, 0.0, 0.5);
}

TEST(GeoJsonPlan, ImportsOutlinesAndRejectsBadCoordinates) {
  const std::string fc = R"({"type":"FeatureCollection","features":[{"type":"Feature","geometry":
      {"type":"Polygon","coordinates":[[[11.0,49.0],[11.001,49.0],[11.001,49.001],[11.0,49.0]]]}}]})";
  const auto g = import_geojson_plan(fc, "f.geojson", std::make_pair(49.0, 11.0));
  ASSERT_EQ(g.plan.outlines.size(), 1u);
  EXPECT_NEAR(g.plan.outlines[0].points_m[1].first, 73.1, 0.2);  // 0.001° of longitude at 49° N
  EXPECT_NEAR(g.plan.outlines[0].points_m[2].second, 111.2, 0.2);
  EXPECT_THROW(import_geojson_plan(R"({"type":"FeatureCollection","features":[]})", "e.geojson"), InputError);
  EXPECT_THROW(import_geojson_plan(R"({"type":"LineString","coordinates":[[500,2],[3,4]]})", "b.geojson"), InputError);
  EXPECT_THROW(import_geojson_plan("{", "x.geojson"), InputError);
}

TEST(GeoJsonPlan, MsilcFloorSuggestsItsCorridorDirections) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  const auto g = import_geojson_plan(read_text_file(data + "/msilc2020-site1-f1/geojson_map.json"), "geojson_map.json");
  EXPECT_GT(g.plan.outlines.size(), 170u);
  const auto d = suggest_directions(plan_segments(g.plan));
  ASSERT_GE(d.size(), 2u);
  // The data README: corridors at azimuths of about 11.4° and 101.4° (and their opposites).
  std::vector<double> axes;
  for (const auto& s : d) axes.push_back(s.direction_deg);
  auto near = [&](double want) {
    for (double v : axes) {
      if (std::abs(angle_diff(2 * v, 2 * want)) < 2 * 2.0) return true;
    }
    return false;
  };
  EXPECT_TRUE(near(11.4)) << ::testing::PrintToString(axes);
  EXPECT_TRUE(near(101.4)) << ::testing::PrintToString(axes);
}

TEST(DirectionsFromWalk, TheRectanglesAxesFromItsOwnRawTrack) {
  const SimResult sim = simulate_walk(scenario_by_name("rectangle-3rd-floor"));
  const Analysis a = analyse(read_ipin_log(sim.ipin_log, "walk.txt"), AnalysisOptions{});
  const auto d = directions_from_walk(a.pdr(), a.raw_track);
  ASSERT_EQ(d.size(), 4u);  // two axes, each with its opposite
  // The legs run at 90°, 180°, 270° and 0°; the raw heading is a few degrees off on each.
  for (double want : {0.0, 90.0, 180.0, 270.0}) {
    double best = 180.0;
    for (double v : d) best = std::min(best, std::abs(angle_diff(v, want)));
    EXPECT_LT(best, 8.0) << want;
  }
  AnalysisOptions o;
  o.directions_from_walk = true;
  const Analysis with = analyse(read_ipin_log(sim.ipin_log, "walk.txt"), o);
  EXPECT_EQ(with.directions_deg, d);
  EXPECT_TRUE(with.methods.has_value());
}
