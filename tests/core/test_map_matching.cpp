// SPDX-License-Identifier: GPL-3.0-or-later
// MPF, the map-matched particle filter: the walls' index, the seeded random source, the filter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "headway/base/angles.hpp"
#include "headway/mapmatching/particle_filter.hpp"
#include "headway/mapmatching/seeded_random.hpp"
#include "headway/mapmatching/wall_index.hpp"

using namespace headway;

namespace {

// A corridor along +y from y = -1 to y = length, `half_width` either side of x = 0, closed at both ends.
std::vector<PlanOutline> corridor(double half_width, double length) {
  PlanOutline o;
  o.points_m = {{-half_width, -1.0}, {half_width, -1.0}, {half_width, length}, {-half_width, length}, {-half_width, -1.0}};
  return {o};
}

struct Walk {
  std::vector<double> length_m, heading_deg;
  std::vector<bool> integrated;
};
Walk straight(std::size_t steps, double length_m, double heading_deg) {
  return {std::vector<double>(steps, length_m), std::vector<double>(steps, heading_deg), std::vector<bool>(steps, true)};
}

}  // namespace

TEST(WallIndex, FindsTheEdgesAStepCrosses) {
  EXPECT_TRUE(segments_intersect(0, 0, 2, 2, 0, 2, 2, 0));
  EXPECT_FALSE(segments_intersect(0, 0, 1, 1, 2, 0, 3, 1));
  EXPECT_TRUE(segments_intersect(0, 0, 1, 0, 1, -1, 1, 1));   // an end on the other: touching counts
  EXPECT_TRUE(segments_intersect(0, 0, 2, 0, 1, 0, 3, 0));    // collinear, overlapping
  EXPECT_FALSE(segments_intersect(0, 0, 1, 0, 2, 0, 3, 0));   // collinear, apart
  const WallIndex walls(corridor(2.0, 50.0));
  EXPECT_EQ(walls.size(), 4u);
  EXPECT_FALSE(walls.crosses(0, 0, 1.5, 10));
  EXPECT_TRUE(walls.crosses(1.5, 10, 2.5, 10.5));  // through the east wall
  EXPECT_TRUE(walls.crosses(0, 49, 0, 51));        // through the far end
  EXPECT_FALSE(walls.crosses(3, 0, 3, 60));        // outside, along the wall
  const WallIndex none(std::vector<PlanOutline>{});
  EXPECT_TRUE(none.empty());
  EXPECT_FALSE(none.crosses(0, 0, 10, 10));
}

TEST(SeededRandom, NormalsHaveTheRightMomentsAndTails) {
  SeededRandom r(42);
  const int n = 200000;
  double s = 0, s2 = 0;
  int beyond3 = 0, beyond1 = 0;
  for (int i = 0; i < n; ++i) {
    const double v = r.normal();
    s += v;
    s2 += v * v;
    beyond1 += std::abs(v) > 1.0;
    beyond3 += std::abs(v) > 3.0;
  }
  EXPECT_NEAR(s / n, 0.0, 0.01);
  EXPECT_NEAR(std::sqrt(s2 / n), 1.0, 0.01);
  EXPECT_NEAR(beyond1 / double(n), 0.3173, 0.005);
  EXPECT_NEAR(beyond3 / double(n), 0.0027, 0.0006);
  SeededRandom a(7), b(7), c(8);
  EXPECT_EQ(a.next_u64(), b.next_u64());
  EXPECT_NE(a.next_u64(), c.next_u64());
  for (int i = 0; i < 1000; ++i) {
    const double u = a.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

TEST(MapMatching, AStraightCorridorWalkWithAHeadingBiasStaysInTheCorridor) {
  // 100 steps of 0.7 m due north in a 4 m wide corridor, but the heading source says 6°: dead
  // reckoning ends 7.3 m east of the axis, through the wall. The filter keeps the walk inside.
  const WallIndex walls(corridor(2.0, 120.0));
  const Walk w = straight(100, 0.7, 6.0);
  MapMatchingOptions o;
  const MapMatchingResult r = run_map_matching(walls, w.length_m, w.heading_deg, w.integrated, 0.0, 0.0, o);
  ASSERT_EQ(r.x_m.size(), 100u);
  for (std::size_t i = 0; i < r.x_m.size(); ++i) {
    ASSERT_LT(std::abs(r.x_m[i]), 2.0) << "step " << i;
  }
  EXPECT_NEAR(r.y_m.back(), 70.0, 7.0);
  EXPECT_EQ(r.walls_ignored_steps, 0u);
  const double dead_reckoned_x = 70.0 * std::sin(6.0 * 3.14159265358979 / 180.0);
  EXPECT_GT(dead_reckoned_x, 2.0);
  // The particles that survive are those whose offset cancels the bias: the heading estimate turns north.
  EXPECT_LT(std::abs(angle_diff(r.heading_deg.back(), 0.0)), 4.0);
}

TEST(MapMatching, AWalkToACorridorsEndTurnsAtTheEndNotShortOfIt) {
  // 112 steps of 0.7 m north, 78.4 m, up to 1.6 m from the end cap of an 80 m corridor, then 20 back.
  // The cap cuts the cloud from the front only; with a step scale free to vary (a wide prior,
  // sd 0.05 and 0.005 a step: ±5 m along the corridor by then) the cut leaves the survivors' mean
  // metres short of where the walker turned, and the smoother carries that back over the walk. The
  // default holds the scale at the step-length model's and turns within a metre of the truth.
  const WallIndex walls(corridor(2.0, 80.0));
  Walk w = straight(132, 0.7, 0.0);
  std::fill(w.heading_deg.begin() + 112, w.heading_deg.end(), 180.0);
  const std::size_t turn = 111;
  const double truth_y = 112 * 0.7;
  double default_short = 0.0, free_short = 0.0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    MapMatchingOptions o;
    o.seed = seed;
    const MapMatchingResult r = run_map_matching(walls, w.length_m, w.heading_deg, w.integrated, 0.0, 0.0, o);
    EXPECT_NEAR(r.y_m[turn], truth_y, 1.0) << "seed " << seed;
    default_short += (truth_y - r.y_m[turn]) / 4.0;
    MapMatchingOptions free_scale = o;
    free_scale.length_scale_sd = 0.05;
    free_scale.length_scale_drift = 0.005;
    const MapMatchingResult f = run_map_matching(walls, w.length_m, w.heading_deg, w.integrated, 0.0, 0.0, free_scale);
    free_short += (truth_y - f.y_m[turn]) / 4.0;
  }
  EXPECT_LT(std::abs(default_short), 0.5);
  EXPECT_GT(free_short, 1.5) << "the free scale's one-sided cut (what the default avoids) did not show";
}

TEST(MapMatching, AParticleWhoseStepCrossesAWallDies) {
  // A wall ahead of the east half of the start: without noise, the particles east of x = 0 walk into it.
  const WallIndex walls(std::vector<std::array<double, 4>>{{0.0, 1.0, 10.0, 1.0}});
  MapMatchingOptions o;
  o.particle_count = 400;
  o.heading_jitter_sd_deg = o.heading_offset_sd_deg = o.heading_drift_sd_deg = 0.0;
  o.length_scale_sd = o.length_scale_drift = o.length_jitter = 0.0;
  const Walk w = straight(1, 2.0, 0.0);
  MapMatchingFilter f(walls, w.length_m, w.heading_deg, w.integrated, 0.0, 0.0, o);
  const MapMatchingStepInfo info = f.advance();
  EXPECT_EQ(info.alive_before, 400u);
  EXPECT_GT(info.died, 120u);  // about half
  EXPECT_LT(info.died, 280u);
  EXPECT_EQ(info.alive_after, 400u - info.died);
  EXPECT_EQ(f.killed_moves().size(), info.died);
  for (const auto& k : f.killed_moves()) EXPECT_GE(k[0], 0.0);  // every killed one started east of x = 0
  EXPECT_EQ(info.recovery, 0);
  EXPECT_NEAR(info.ess, info.alive_after, 1e-6);  // equal weights: the ESS is the number alive
  EXPECT_TRUE(info.resampled == (info.alive_after < 200u));
  // After the step every particle (resampled or not) that lives is west of the wall's end, or
  // started more than a step south of it.
  for (const Particle& p : f.particles()) {
    if (p.weight > 0.0) {
      EXPECT_TRUE(p.x_m < 0.0 || p.y_m < 1.0) << p.x_m << ", " << p.y_m;
    }
  }
  EXPECT_LT(f.estimate_x_m(), 0.0);
}

TEST(MapMatching, WhenEveryParticleDiesTheFilterRecoversAndSaysSo) {
  // A 1.2 m wall 0.5 m ahead of a cloud that starts at one point: with 10° of jitter every step hits
  // it (it covers ±50°), with the jitter doubled about 1 % pass beside it.
  const WallIndex walls(std::vector<std::array<double, 4>>{{-0.6, 0.5, 0.6, 0.5}});
  MapMatchingOptions o;
  o.start_sd_m = 0.0;
  o.heading_jitter_sd_deg = 10.0;
  o.heading_offset_sd_deg = o.heading_drift_sd_deg = 0.0;
  o.length_scale_sd = o.length_scale_drift = o.length_jitter = 0.0;  // every step reaches the wall
  const Walk w = straight(3, 1.0, 0.0);
  const MapMatchingResult r = run_map_matching(walls, w.length_m, w.heading_deg, w.integrated, 0.0, 0.0, o);
  ASSERT_EQ(r.steps.size(), 3u);
  EXPECT_EQ(r.steps[0].died, r.steps[0].alive_before);
  EXPECT_EQ(r.steps[0].recovery, 1);
  EXPECT_GT(r.steps[0].alive_after, 0u);
  EXPECT_TRUE(r.steps[0].resampled);
  EXPECT_EQ(r.recovered_steps, 1u);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].message.find("recovered"), std::string::npos) << r.warnings[0].message;
  EXPECT_EQ(r.steps[1].recovery, 0);

  // A wall across the whole way (a door the plan lacks): nothing saves a particle, the survivors
  // move ignoring the wall, and the warning says so; the walk goes on. (Without noise: with it, the
  // particles that step short or sideways survive the widening and the cloud stalls at the wall.)
  const WallIndex door(std::vector<std::array<double, 4>>{{-50.0, 3.2, 50.0, 3.2}});
  MapMatchingOptions exact;
  exact.length_scale_sd = exact.length_scale_drift = exact.length_jitter = 0.0;
  exact.start_sd_m = exact.heading_jitter_sd_deg = exact.heading_offset_sd_deg = exact.heading_drift_sd_deg = 0.0;
  // The re-seeding draws a cloud back from the wall a few times (recovery_patience) before that.
  const MapMatchingResult d = run_map_matching(door, std::vector<double>(40, 0.7), std::vector<double>(40, 0.0),
                                               std::vector<bool>(40, true), 0.0, 0.0, exact);
  EXPECT_GE(d.walls_ignored_steps, 1u);
  EXPECT_GT(d.y_m.back(), 10.0);
  EXPECT_GT(d.filtered_y_m.back(), 10.0);
  bool said = false;
  for (const auto& m : d.warnings) said = said || m.message.find("ignoring the walls") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST(MapMatching, TheSameSeedGivesTheSameOutput) {
  const WallIndex walls(corridor(2.0, 120.0));
  const Walk w = straight(80, 0.7, 4.0);
  MapMatchingOptions o;
  o.seed = 12345;
  const MapMatchingResult a = run_map_matching(walls, w.length_m, w.heading_deg, w.integrated, 0.0, 0.0, o);
  const MapMatchingResult b = run_map_matching(walls, w.length_m, w.heading_deg, w.integrated, 0.0, 0.0, o);
  EXPECT_EQ(a.x_m, b.x_m);
  EXPECT_EQ(a.y_m, b.y_m);
  EXPECT_EQ(a.heading_deg, b.heading_deg);
  o.seed = 54321;
  const MapMatchingResult c = run_map_matching(walls, w.length_m, w.heading_deg, w.integrated, 0.0, 0.0, o);
  EXPECT_NE(a.x_m, c.x_m);
}

TEST(MapMatching, APlanWithoutOutlinesIsRefusedWithAWarning) {
  Plan plan;
  plan.corridors.push_back({"a", 0, 0, 0, 10, true});
  const WallIndex walls(plan.outlines);
  const Walk w = straight(5, 0.7, 0.0);
  MapMatchingResult r;
  ASSERT_NO_THROW(r = run_map_matching(walls, w.length_m, w.heading_deg, w.integrated, 0.0, 0.0));
  EXPECT_TRUE(r.x_m.empty());
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].message.find("no outlines"), std::string::npos);
}

TEST(MapMatching, StepsBeforeTheStartKeepTheStartAndBadInputsThrow) {
  const WallIndex walls(corridor(2.0, 50.0));
  Walk w = straight(6, 0.7, 0.0);
  w.integrated[0] = w.integrated[1] = false;
  const MapMatchingResult r = run_map_matching(walls, w.length_m, w.heading_deg, w.integrated, 0.0, 0.0);
  EXPECT_EQ(r.x_m[1], 0.0);
  EXPECT_EQ(r.y_m[1], 0.0);
  EXPECT_GT(r.y_m[5], 2.0);
  EXPECT_THROW(run_map_matching(walls, std::vector<double>(3, 0.7), std::vector<double>(2, 0.0), std::vector<bool>(3, true), 0, 0),
               std::invalid_argument);
  MapMatchingOptions o;
  o.particle_count = 0;
  EXPECT_THROW(run_map_matching(walls, w.length_m, w.heading_deg, w.integrated, 0, 0, o), std::invalid_argument);
}

TEST(MapMatching, ACloudSplitByAWallIsEstimatedByItsHeavierCluster) {
  // A 6 m block ahead, in a wide hall, splits the cloud: the particles that start west of it (9 %)
  // and east of it (25 %) walk on either side; those ahead of it die. The weighted mean of the whole
  // cloud would lie inside the block; the heavier cluster's mean lies east of it.
  PlanOutline hall;
  hall.points_m = {{-20, -10}, {20, -10}, {20, 60}, {-20, 60}, {-20, -10}};
  PlanOutline block;
  block.points_m = {{-3, 3}, {3, 3}, {3, 60}, {-3, 60}, {-3, 3}};
  const WallIndex walls(std::vector<PlanOutline>{hall, block});
  MapMatchingOptions o;
  o.start_sd_m = 3.0;
  o.heading_offset_sd_deg = 0.0;
  const Walk w = straight(30, 0.7, 0.0);
  const MapMatchingResult r = run_map_matching(walls, w.length_m, w.heading_deg, w.integrated, 1.0, -2.0, o);
  EXPECT_GE(r.steps.back().clusters, 2u);
  EXPECT_GT(r.x_m.back(), 3.0);
  EXPECT_GT(r.y_m.back(), 10.0);
}

namespace {
// An L: a corridor north along x = 0 (4 m wide, 30 m), then east along y = 30 (4 m wide, 30 m).
WallIndex l_corridor() {
  PlanOutline o;
  o.points_m = {{-2, -1}, {2, -1}, {2, 28}, {30, 28}, {30, 32}, {-2, 32}, {-2, -1}};
  return WallIndex(std::vector<PlanOutline>{o});
}
Walk l_walk(double bias_deg) {  // 0.7 m steps: 40 north, then 40 east, the heading source off by bias_deg
  Walk w;
  for (int i = 0; i < 80; ++i) {
    w.length_m.push_back(0.7);
    w.heading_deg.push_back((i < 40 ? 0.0 : 90.0) + bias_deg);
    w.integrated.push_back(true);
  }
  return w;
}
}  // namespace

TEST(MapMatching, TheSmoothedTrackIsOneLineageThatNeverCrossesAWall) {
  const WallIndex walls = l_corridor();
  const Walk w = l_walk(5.0);
  MapMatchingOptions o;
  ASSERT_TRUE(set_track(o, "lineage"));
  ASSERT_TRUE(o.smoother);
  ASSERT_FALSE(o.smoother_mean);
  const MapMatchingResult r = run_map_matching(walls, w.length_m, w.heading_deg, w.integrated, 0.0, 0.0, o);
  ASSERT_EQ(r.x_m.size(), 80u);
  ASSERT_EQ(r.filtered_x_m.size(), 80u);
  EXPECT_EQ(r.walls_ignored_steps, 0u);
  double px = 0.0, py = 0.0;
  for (std::size_t i = 0; i < r.x_m.size(); ++i) {
    if (i > 0) {  // the lineage's own steps (the first from a start drawn around the start point)
      ASSERT_FALSE(walls.crosses(px, py, r.x_m[i], r.y_m[i])) << "step " << i;
      EXPECT_LT(std::hypot(r.x_m[i] - px, r.y_m[i] - py), 0.7 * 1.5) << "step " << i;  // a step, not a jump
    }
    px = r.x_m[i];
    py = r.y_m[i];
  }
  EXPECT_GT(r.x_m.back(), 15.0);  // round the corner and along the east leg
  EXPECT_NEAR(r.y_m.back(), 30.0, 2.0);
  // The heading is the forward estimate's (the particles' mean step heading); the filtered track is kept beside.
  EXPECT_LT(std::abs(angle_diff(r.heading_deg[20], 0.0)), 6.0);
  EXPECT_NE(r.x_m, r.filtered_x_m);
  // Off: the result is the forward estimate, as the teaching mode's filter gives step by step.
  o.smoother = false;
  const MapMatchingResult f = run_map_matching(walls, w.length_m, w.heading_deg, w.integrated, 0.0, 0.0, o);
  EXPECT_EQ(f.x_m, f.filtered_x_m);
  EXPECT_EQ(f.filtered_x_m, r.filtered_x_m);  // the smoother changes nothing in the filter itself
  MapMatchingFilter step(walls, w.length_m, w.heading_deg, w.integrated, 0.0, 0.0, o);
  for (std::size_t i = 0; !step.done(); ++i) {
    step.advance();
    ASSERT_EQ(step.estimate_x_m(), f.x_m[i]);
  }
  std::vector<double> sx, sy;
  step.smoothed_track(sx, sy);
  EXPECT_TRUE(sx.empty());
}

TEST(MapMatching, TheMeanTrackIsAtEachStepAMeanOfThatStepsLiveParticles) {
  // The default track: at each step the weighted mean of the positions there of the final cluster's
  // ancestors. Those are live particles of that step, so the mean lies within their bounding box;
  // at the last step the ancestors are the final particles themselves: the forward estimate.
  const WallIndex walls = l_corridor();
  const Walk w = l_walk(5.0);
  MapMatchingOptions o;
  EXPECT_STREQ(track_name(o), "mean");
  MapMatchingFilter f(walls, w.length_m, w.heading_deg, w.integrated, 0.0, 0.0, o);
  std::vector<std::array<double, 4>> box;  // lo x, hi x, lo y, hi y of the live particles after each step
  while (!f.done()) {
    f.advance();
    std::array<double, 4> b{INFINITY, -INFINITY, INFINITY, -INFINITY};
    for (const Particle& p : f.particles()) {
      if (!(p.weight > 0.0)) continue;
      b = {std::min(b[0], p.x_m), std::max(b[1], p.x_m), std::min(b[2], p.y_m), std::max(b[3], p.y_m)};
    }
    box.push_back(b);
  }
  std::vector<double> x, y;
  f.smoothed_track(x, y);
  ASSERT_EQ(x.size(), w.length_m.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    ASSERT_GE(x[i], box[i][0] - 1e-4) << "step " << i;  // the history keeps positions as float
    ASSERT_LE(x[i], box[i][1] + 1e-4) << "step " << i;
    ASSERT_GE(y[i], box[i][2] - 1e-4) << "step " << i;
    ASSERT_LE(y[i], box[i][3] + 1e-4) << "step " << i;
  }
  EXPECT_NEAR(x.back(), f.estimate_x_m(), 1e-4);
  EXPECT_NEAR(y.back(), f.estimate_y_m(), 1e-4);
  // The run gives the same track, round the corner and along the east leg.
  const MapMatchingResult r = run_map_matching(walls, w.length_m, w.heading_deg, w.integrated, 0.0, 0.0, o);
  EXPECT_EQ(r.x_m, x);
  EXPECT_GT(r.x_m.back(), 15.0);
  EXPECT_NEAR(r.y_m.back(), 30.0, 2.0);
  // The names: mean, lineage, filtered; anything else leaves the options as they were.
  for (const char* name : {"lineage", "filtered", "mean"}) {
    ASSERT_TRUE(set_track(o, name));
    EXPECT_STREQ(track_name(o), name);
  }
  EXPECT_FALSE(set_track(o, "median"));
  EXPECT_STREQ(track_name(o), "mean");
}

TEST(MapMatching, WhereTheSourcesHeadingIsWrongTheParticlesWalkingTheAlternativeSurvive) {
  // Up the L's first leg the heading source is 25° off (its correction is wrong there: 28 m at 25°
  // leaves a 4 m corridor, past what a 5° offset prior can take back); the alternative, the raw
  // heading, is right. A tenth of the particles walk it; the walls choose them.
  const WallIndex walls = l_corridor();
  const Walk right = l_walk(0.0);
  Walk source = right;
  for (int i = 0; i < 40; ++i) source.heading_deg[i] += 25.0;
  MapMatchingOptions o;
  ASSERT_DOUBLE_EQ(o.alternative_share, 0.1);
  const MapMatchingResult r = run_map_matching(walls, source.length_m, source.heading_deg, source.integrated, 0.0, 0.0, o,
                                               right.heading_deg);
  EXPECT_NEAR(r.steps.front().alternative_weight, 0.1, 0.05);  // the share at the start
  EXPECT_GT(r.steps[39].alternative_weight, 0.95);             // the walls chose the alternative
  EXPECT_EQ(r.walls_ignored_steps, 0u);
  EXPECT_NEAR(r.x_m[39], 0.0, 1.5);  // up the first leg
  EXPECT_GT(r.x_m.back(), 15.0);     // round the corner and along the east leg
  EXPECT_NEAR(r.y_m.back(), 30.0, 2.0);
  // Without the alternative the same source's cloud cannot follow the first leg without dying.
  const MapMatchingResult alone = run_map_matching(walls, source.length_m, source.heading_deg, source.integrated, 0.0, 0.0, o);
  EXPECT_GT(alone.recovered_steps + alone.walls_ignored_steps, 0u);
  EXPECT_EQ(alone.steps.back().alternative_weight, 0.0);
  // A share of 0 draws no number for it: the run is the one without an alternative.
  o.alternative_share = 0.0;
  const MapMatchingResult none = run_map_matching(walls, source.length_m, source.heading_deg, source.integrated, 0.0, 0.0, o,
                                                  right.heading_deg);
  EXPECT_EQ(none.x_m, alone.x_m);
  o.alternative_share = 1.5;
  EXPECT_THROW(run_map_matching(walls, source.length_m, source.heading_deg, source.integrated, 0.0, 0.0, o, right.heading_deg),
               std::invalid_argument);
  o.alternative_share = 0.1;
  const std::vector<double> short_alternative(10, 0.0);
  EXPECT_THROW(run_map_matching(walls, source.length_m, source.heading_deg, source.integrated, 0.0, 0.0, o, short_alternative),
               std::invalid_argument);
}

TEST(MapMatching, TheSmootherPrunesItsHistoryOnALongWalkAndStaysInside) {
  // 2,000 steps up and down a 4 m × 100 m corridor (heading 3° off): the lineages coalesce, the
  // settled past is kept as one path, and that path is the same as the unpruned lineage would be:
  // every step inside the corridor.
  const WallIndex walls(corridor(2.0, 100.0));
  Walk w;
  for (int i = 0; i < 2000; ++i) {
    w.length_m.push_back(0.7);
    w.heading_deg.push_back(((i / 120) % 2 == 0 ? 0.0 : 180.0) + 3.0);
    w.integrated.push_back(true);
  }
  MapMatchingOptions o;
  o.particle_count = 300;
  const MapMatchingResult r = run_map_matching(walls, w.length_m, w.heading_deg, w.integrated, 0.0, 5.0, o);
  ASSERT_EQ(r.x_m.size(), 2000u);
  for (std::size_t i = 1; i < r.x_m.size(); ++i) {
    ASSERT_LT(std::abs(r.x_m[i]), 2.0) << "step " << i;
    ASSERT_FALSE(walls.crosses(r.x_m[i - 1], r.y_m[i - 1], r.x_m[i], r.y_m[i])) << "step " << i;
  }
}

TEST(MapMatching, WhenEveryParticleDiesTheCloudIsDrawnAgainAroundTheSurvivors) {
  // No noise at all: every particle steps from (0, 0) straight into a 1.2 m wall. Widening zero
  // noise changes nothing, so without the re-seeding the cloud walks through the wall; re-seeded
  // around the survivors (1 m spread, offsets spread 5°), those drawn beside the wall pass it.
  const WallIndex walls(std::vector<std::array<double, 4>>{{-0.6, 0.5, 0.6, 0.5}});
  MapMatchingOptions o;
  o.start_sd_m = o.heading_jitter_sd_deg = o.heading_offset_sd_deg = o.heading_drift_sd_deg = 0.0;
  o.length_scale_sd = o.length_scale_drift = o.length_jitter = 0.0;
  const Walk w = straight(3, 1.0, 0.0);
  MapMatchingFilter f(walls, w.length_m, w.heading_deg, w.integrated, 0.0, 0.0, o);
  const MapMatchingStepInfo info = f.advance();
  EXPECT_EQ(info.died, info.alive_before);
  EXPECT_GE(info.recovery, 1);
  EXPECT_LE(info.recovery, 3);
  for (const Particle& p : f.particles()) {
    if (!(p.weight > 0.0)) continue;
    EXPECT_FALSE(walls.crosses(0.0, 0.0, p.x_m, p.y_m)) << p.x_m << ", " << p.y_m;  // not through the wall
    EXPECT_TRUE(std::abs(p.x_m) > 0.6 || p.y_m < 0.5) << p.x_m << ", " << p.y_m;  // beside the wall, or short of it
  }
  const MapMatchingResult r = run_map_matching(walls, w.length_m, w.heading_deg, w.integrated, 0.0, 0.0, o);
  EXPECT_EQ(r.recovered_steps, 1u);
  EXPECT_EQ(r.walls_ignored_steps, 0u);
  o.recovery_spread_m = 0.0;  // only widening: nothing saves a particle
  const MapMatchingResult old = run_map_matching(walls, w.length_m, w.heading_deg, w.integrated, 0.0, 0.0, o);
  EXPECT_EQ(old.walls_ignored_steps, 1u);
}

TEST(MapMatching, TheStepScaleStaysWithinItsBoundsAndTheSameSeedGivesTheSameSmoothedTrack) {
  const WallIndex walls = l_corridor();
  const Walk w = l_walk(4.0);
  MapMatchingOptions o;
  o.length_scale_sd = 0.1;
  o.length_scale_drift = 0.05;  // a fast drift, held by the bound
  MapMatchingFilter f(walls, w.length_m, w.heading_deg, w.integrated, 0.0, 0.0, o);
  while (!f.done()) {
    f.advance();
    for (const Particle& p : f.particles()) {
      ASSERT_GE(p.scale, o.length_scale_mean - 3.0 * 0.1 - 1e-12);  // around the prior's centre
      ASSERT_LE(p.scale, o.length_scale_mean + 3.0 * 0.1 + 1e-12);
    }
  }
  MapMatchingOptions s;
  s.seed = 99;
  const MapMatchingResult a = run_map_matching(walls, w.length_m, w.heading_deg, w.integrated, 0.0, 0.0, s);
  const MapMatchingResult b = run_map_matching(walls, w.length_m, w.heading_deg, w.integrated, 0.0, 0.0, s);
  EXPECT_EQ(a.x_m, b.x_m);
  EXPECT_EQ(a.y_m, b.y_m);
  EXPECT_EQ(a.heading_deg, b.heading_deg);
  s.smoother_mean = true;
  const MapMatchingResult m = run_map_matching(walls, w.length_m, w.heading_deg, w.integrated, 0.0, 0.0, s);
  EXPECT_EQ(m.filtered_x_m, a.filtered_x_m);
  ASSERT_EQ(m.x_m.size(), a.x_m.size());
}
