// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cmath>

#include "headway/metrics/metrics.hpp"

using namespace headway;

TEST(Metrics, ErrorStatsDefinitions) {
  const ErrorStats s = error_stats({4.0, 1.0, 3.0, 2.0});
  EXPECT_EQ(s.count, 4u);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.rmse, std::sqrt(30.0 / 4.0));
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(1.25));
  EXPECT_DOUBLE_EQ(s.p75, 3.25);  // rank 0.75·3 = 2.25 → 3 + 0.25·(4 − 3)
  EXPECT_EQ(error_stats({}).count, 0u);
}

TEST(Metrics, PositionInterpolatedInTime) {
  PdrResult pdr;
  pdr.start_time_s = 10.0;
  pdr.steps.resize(3);
  pdr.steps[0].t_s = 9.0;  // before the start: not integrated
  pdr.steps[1].t_s = 11.0;
  pdr.steps[2].t_s = 12.0;
  pdr.steps[1].integrated = pdr.steps[2].integrated = true;
  Track tr{{0.0, 1.0, 1.0}, {0.0, 0.0, 2.0}};
  const TimedTrack tt = timed_track(pdr, tr);
  ASSERT_EQ(tt.t_s.size(), 3u);
  auto [x, y] = position_at(tt, 11.5);
  EXPECT_DOUBLE_EQ(x, 1.0);
  EXPECT_DOUBLE_EQ(y, 1.0);
  std::tie(x, y) = position_at(tt, 10.5);
  EXPECT_DOUBLE_EQ(x, 0.5);
  std::tie(x, y) = position_at(tt, 99.0);
  EXPECT_DOUBLE_EQ(y, 2.0);
  std::vector<TruthPoint> truth(3);
  truth[0].t_s = 5.0;  // before the start: ignored
  truth[1].t_s = 11.0;
  truth[1].x_m = 4.0;
  truth[1].y_m = 4.0;
  truth[2].t_s = 12.0;
  truth[2].x_m = 1.0;
  truth[2].y_m = 2.0;
  const auto e = position_errors_m(tt, truth);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_DOUBLE_EQ(e[0], 5.0);
  EXPECT_DOUBLE_EQ(e[1], 0.0);
}

TEST(Metrics, SegmentHeadingErrorsAgainstMatchedDirection) {
  std::vector<double> xi, s(12, 0.0);
  for (int k = 0; k < 12; ++k) xi.push_back(k % 2 ? 4.0 : 356.0);
  const auto r = run_heading_methods(xi, s, std::vector<double>{0.0, 180.0});
  const auto e = segment_heading_errors(r, r.ohd_deg);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_DOUBLE_EQ(e[0].direction_deg, 0.0);
  EXPECT_EQ(e[0].steps, 12u);
  EXPECT_NEAR(e[0].mean_abs_deg, 4.0, 1e-9);
  EXPECT_NEAR(e[0].min_abs_deg, 4.0, 1e-9);
}

TEST(Metrics, HeadingErrorAgainstTheTruthsBearingBetweenMarks) {
  // Marks at t = 0, 10 and 20 s: north 10 m, then east 10 m, then a mark 1 m further (too short).
  const double xy_t[4][3] = {{0.0, 0.0, 0.0}, {3.0, 4.0, 5.0}, {3.0, 10.0, 9.0}, {0.0, 10.0, 12.0}};
  std::vector<TruthPoint> truth(4);
  for (std::size_t i = 0; i < 4; ++i) {
    truth[i].x_m = xy_t[i][0];
    truth[i].y_m = xy_t[i][1];
    truth[i].t_s = xy_t[i][2];
  }
  const std::vector<double> walked = truth_walked_m(truth, 0.0);  // the start point is not scored
  ASSERT_EQ(walked.size(), 3u);
  EXPECT_DOUBLE_EQ(walked[0], 5.0);
  EXPECT_DOUBLE_EQ(walked[1], 11.0);
  EXPECT_DOUBLE_EQ(walked[2], 14.0);
}
