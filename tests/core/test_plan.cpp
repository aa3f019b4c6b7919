// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cmath>

#include "headway/plan/plan.hpp"
#include "headway/plan/plan_frame.hpp"
#include "test_support.hpp"

using namespace headway;

TEST(Plan, CorridorDirectionsBothWays) {
  Plan p;
  p.corridors.push_back({"east", 0, 0, 10, 0, true});
  p.corridors.push_back({"north", 0, 0, 0, 5, false});
  p.extra_directions_deg = {270.0, 125.0};
  EXPECT_DOUBLE_EQ(p.corridors[0].direction_deg(), 90.0);
  const auto d = plan_directions_deg(p);
  EXPECT_EQ(d, (std::vector<double>{0.0, 90.0, 125.0, 270.0}));
}

TEST(Plan, JsonRoundTrip) {
  Plan p;
  p.name = "test floor";
  p.up_azimuth_deg = -20.736;
  p.corridors.push_back({"A", 1, 2, 3, 4, true});
  p.image = FloorImage{"floor.png", 0.0123, 100, 200, 5, 640, 480, "floor.walls.png"};
  headway::test::TempDir dir;
  write_plan(dir.file("plan.json"), p);
  const Plan q = read_plan(dir.file("plan.json"));
  EXPECT_EQ(q.name, "test floor");
  EXPECT_DOUBLE_EQ(q.up_azimuth_deg, -20.736);
  ASSERT_EQ(q.corridors.size(), 1u);
  EXPECT_DOUBLE_EQ(q.corridors[0].y1_m, 4.0);
  ASSERT_TRUE(q.image.has_value());
  EXPECT_DOUBLE_EQ(q.image->metres_per_pixel, 0.0123);
  EXPECT_EQ(q.image->width_px, 640);
  EXPECT_EQ(q.image->height_px, 480);
  EXPECT_EQ(q.image->walls_mask, "floor.walls.png");
  p.image = FloorImage{"floor.png", 0.0123, 100, 200, 5, 0, 0, ""};  // neither recorded: neither written
  EXPECT_EQ(plan_to_json(p).find("size_px"), std::string::npos);
  EXPECT_EQ(plan_to_json(p).find("walls_mask"), std::string::npos);
}

TEST(Plan, BadPlansSayWhat) {
  auto msg = [](const std::string& text) {
    try {
      plan_from_json(text, "p.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(msg("{").find("not valid JSON"), std::string::npos);
  EXPECT_NE(msg("{}").find("not a Headway plan"), std::string::npos);
  EXPECT_NE(msg(R"({"format":"headway-plan"})").find("no corridors"), std::string::npos);
  EXPECT_NE(msg(R"({"format":"headway-plan","corridors":[{"from_m":[0,0],"to_m":[0,0]}]})").find("zero length"),
            std::string::npos);
  EXPECT_NE(msg(R"({"format":"headway-plan","extra_directions_deg":[400]})").find("outside"), std::string::npos);
}

TEST(PlanFrame, RotatesHeadingsAndGeodeticTruth) {
  Recording rec;
  rec.truth_frame = TruthFrame::geodetic;
  rec.truth.push_back({0.0, 0.0, 10.0, {}, {}, {}});  // 10 m north
  PdrResult pdr;
  pdr.steps.resize(1);
  pdr.steps[0].heading_raw_deg = 30.0;
  move_to_plan_frame(30.0, rec, pdr);  // the plan's up points 30° east of north
  EXPECT_DOUBLE_EQ(pdr.steps[0].heading_raw_deg, 0.0);
  // north is at azimuth −30° in the plan: up and to the left
  EXPECT_NEAR(rec.truth[0].x_m, -5.0, 1e-12);
  EXPECT_NEAR(rec.truth[0].y_m, 10.0 * std::cos(30.0 * 3.14159265358979 / 180), 1e-9);
}
