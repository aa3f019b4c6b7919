// SPDX-License-Identifier: GPL-3.0-or-later
// Trajectories brought from outside: the TUM and CSV readers, their errors by line, scoring at the
// truth points Headway's methods are scored at, another clock refused, paths, and the names.
#include <gtest/gtest.h>

#include <cmath>

#include "headway/base/diagnostics.hpp"
#include "headway/evaluation/brought_trajectory.hpp"
#include "headway/evaluation/walk_set.hpp"
#include "headway/pipeline/method_registry.hpp"

using namespace headway;

namespace {
std::string error_of(std::string_view text) {
  try {
    parse_brought_track(text, "t.tum");
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}
}  // namespace

TEST(BroughtTrajectory, ReadsTumWithCommentsAndBlankLines) {
  const TimedTrack t = parse_brought_track("# timestamp tx ty tz qx qy qz qw\n\n10.0 1 2 0 0 0 0 1\n11.5\t3 4 0 0 0 0 1\n", "t.tum");
  ASSERT_EQ(t.t_s.size(), 2u);
  EXPECT_DOUBLE_EQ(t.t_s[1], 11.5);
  EXPECT_DOUBLE_EQ(t.x_m[1], 3.0);
  EXPECT_DOUBLE_EQ(t.y_m[0], 2.0);
}

TEST(BroughtTrajectory, ReadsCsvByItsHeaderInAnyOrder) {
  const TimedTrack t = parse_brought_track("y_m,note,t_s,x_m\n2,start,10,1\n4,,11,3\n", "t.csv");
  ASSERT_EQ(t.t_s.size(), 2u);
  EXPECT_DOUBLE_EQ(t.t_s[0], 10.0);
  EXPECT_DOUBLE_EQ(t.x_m[1], 3.0);
  EXPECT_DOUBLE_EQ(t.y_m[1], 4.0);
}

TEST(BroughtTrajectory, ErrorsNameTheFileAndLine) {
  EXPECT_NE(error_of("t,x,y\n1,2,3\n").find("t.tum:1: error: a CSV trajectory needs the columns t_s, x_m and y_m"), std::string::npos);
  EXPECT_NE(error_of("1 2 3 0 0 0 0 1\n2 x 3 0 0 0 0 1\n").find("t.tum:2: error: "), std::string::npos);
  EXPECT_NE(error_of("1 2 3 0 0 0 0 1\n2 nan 3 0 0 0 0 1\n").find("t.tum:2:"), std::string::npos);
  EXPECT_NE(error_of("1 2 3 0 0 0 0 1\n1 2 3 0 0 0 0 1\n").find("t.tum:2: error: the time does not increase"), std::string::npos);
  EXPECT_NE(error_of("1 2 3\n").find("t.tum:1: error: 3 fields where the TUM format has 8"), std::string::npos);
  EXPECT_NE(error_of("# nothing\n").find("no pose"), std::string::npos);
  EXPECT_NE(error_of("t_s,x_m,y_m\n1,2\n").find("t.tum:2: error: 2 fields where the header has 3"), std::string::npos);
}

TEST(BroughtTrajectory, ScoredAtTheTruthPointsAfterTheStart) {
  TimedTrack track{{0.0, 10.0}, {0.0, 10.0}, {0.0, 0.0}};  // 1 m/s east
  std::vector<TruthPoint> truth(3);
  truth[0].t_s = 0.0;  // the start: not scored
  truth[1].t_s = 5.0, truth[1].x_m = 5.0, truth[1].y_m = 3.0;  // 3 m north of the track
  truth[2].t_s = 12.0, truth[2].x_m = 10.0, truth[2].y_m = 4.0;  // after the track's end: its last pose held
  const WalkMethodScore s = score_brought_track(track, truth, 0.0, "t.tum");
  ASSERT_TRUE(s.ran);
  ASSERT_EQ(s.position_errors_m.size(), 2u);
  EXPECT_NEAR(s.position_errors_m[0], 3.0, 1e-12);
  EXPECT_NEAR(s.position_errors_m[1], 4.0, 1e-12);
  ASSERT_TRUE(s.position_m);
  EXPECT_NEAR(s.position_m->mean, 3.5, 1e-12);
}

TEST(BroughtTrajectory, AnotherClockIsRefusedByName) {
  const TimedTrack track{{1e9, 1e9 + 100.0}, {0.0, 1.0}, {0.0, 1.0}};
  std::vector<TruthPoint> truth(3);
  for (std::size_t k = 0; k < 3; ++k) {
    truth[k].t_s = 50.0 * static_cast<double>(k);
    truth[k].x_m = truth[k].y_m = static_cast<double>(k);
  }
  try {
    score_brought_track(track, truth, 0.0, "mine.tum");
    FAIL() << "scored on another clock";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mine.tum: error: its times"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("another clock"), std::string::npos) << e.what();
  }
}

TEST(BroughtTrajectory, PathsFromThePatternOrTheRowsColumn) {
  const BroughtTrajectory b = parse_brought_trajectory("theirs=out/{stem}/{stem}.tum");
  WalkEntry w;
  w.recording = "/data/site1/walk_07.txt";
  w.source = "/sets/walks.csv";
  EXPECT_EQ(brought_path(b, w), "out/walk_07/walk_07.tum");
  w.other_columns[brought_column(b.method)] = "mine/07.csv";
  EXPECT_EQ(brought_path(b, w), "/sets/mine/07.csv");
  w.other_columns[brought_column(b.method)] = "/abs/07.csv";
  EXPECT_EQ(brought_path(b, w), "/abs/07.csv");
}

TEST(BroughtTrajectory, NamesAreRegisteredOnceAndNeverHeadways) {
  const Method a = brought_method("team-a.v2");
  EXPECT_EQ(brought_method("team-a.v2"), a);
  EXPECT_TRUE(is_brought(a));
  EXPECT_FALSE(is_brought(Method::mpf));
  EXPECT_EQ(method_info(a).name, "team-a.v2");
  EXPECT_EQ(method_info(a).label, "team-a.v2");
  EXPECT_NE(method_info(a).rgb, method_info(Method::ohd).rgb);
  EXPECT_EQ(find_brought_method("team-a.v2"), a);
  EXPECT_FALSE(find_brought_method("never-brought"));
  EXPECT_THROW(brought_method("rkhd"), std::invalid_argument);
  EXPECT_THROW(brought_method("with space"), std::invalid_argument);
  EXPECT_THROW(brought_method(""), std::invalid_argument);
  EXPECT_THROW(parse_brought_trajectory("no-equals"), std::invalid_argument);
  EXPECT_THROW(parse_brought_trajectory("x="), std::invalid_argument);
}

TEST(BroughtTrajectory, AWalkScoreKeepsItsBroughtMethodsApart) {
  WalkScore s;
  const Method m = brought_method("kept-apart");
  EXPECT_FALSE(s.score(m).ran);
  EXPECT_TRUE(std::isnan(s.mean_m(m)));
  s.score(m).position_m = error_stats({1.0, 3.0});
  EXPECT_DOUBLE_EQ(s.mean_m(m), 2.0);
  EXPECT_TRUE(std::isnan(s.mean_m(Method::ohd)));
}

TEST(BroughtTrajectory, TheManifestsColumnsBringMethodsAfterTheGivenOnes) {
  std::vector<WalkEntry> walks(2);
  walks[0].other_columns["trajectory_zeta"] = "z.tum";
  walks[1].other_columns["trajectory_alpha"] = "a.tum";
  walks[1].other_columns["notes2"] = "x";
  const auto given = std::vector<BroughtTrajectory>{parse_brought_trajectory("zeta=out/{stem}.tum")};
  const auto all = brought_trajectories(walks, given);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(method_info(all[0].method).name, "zeta");
  EXPECT_EQ(all[0].pattern, "out/{stem}.tum");
  EXPECT_EQ(method_info(all[1].method).name, "alpha");
}
