// SPDX-License-Identifier: GPL-3.0-or-later
// The live analysis against the recorded one: a walk replayed as phyphox serves it, written to a
// live recording and analysed step by step as it comes, gives at every step what the recorded
// analysis with the real-time options gives on the saved recording.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "headway/io/read_recording.hpp"
#include "headway/live/live_analysis.hpp"
#include "headway/live/live_recording.hpp"
#include "headway/live/phyphox_replay.hpp"
#include "headway/pipeline/method_registry.hpp"
#include "headway/plan/plan_beside.hpp"
#include "headway/simulation/simulator.hpp"
#include "test_support.hpp"

using namespace headway;
using headway::test::TempDir;

namespace {

struct LiveRun {
  std::vector<double> step_seen_at_s;  ///< the replay's time when each step came out
  std::size_t mpf_clouds = 0;          ///< steps after which MPF's cloud was looked at and alive
};

// Polls the replay every 0.2 s of experiment time as the live client does, writes what is new to a
// live recording and gives the accepted samples to the live analysis, advanced after every reply.
LiveRun walk_live(PhyphoxReplay& replay, LiveRecording& rec, LiveAnalysis& live) {
  LiveRun run;
  SampleChunk accepted;
  for (double now = 0.2;; now += 0.2) {
    const std::string query = phyphox_get_query(headway_phyphox_buffers(), rec.last_written_t_s());
    const ReplayAnswer a = replay.get(query.substr(query.find('?') + 1), now, now < replay.span_s());
    if (a.dropped) continue;
    const PhyphoxReply reply = parse_phyphox_get_reply(a.body, headway_phyphox_buffers());
    std::size_t written = 0;
    for (const auto& c : reply.chunks) {
      written += rec.add(c, now, &accepted);
      live.add(accepted);
    }
    const std::size_t added = live.advance();
    for (std::size_t k = 0; k < added; ++k) run.step_seen_at_s.push_back(now);
    if (added > 0 && live.mpf_filter()) {
      const auto& cloud = live.mpf_filter()->particles();
      run.mpf_clouds += std::any_of(cloud.begin(), cloud.end(), [](const Particle& p) { return p.weight > 0.0; }) ? 1 : 0;
    }
    if (!reply.status.measuring && written == 0) break;
  }
  const std::size_t added = live.advance(true);
  for (std::size_t k = 0; k < added; ++k) run.step_seen_at_s.push_back(replay.span_s());
  rec.close();
  return run;
}

// Every step and every method's heading and position equal, step by step.
void expect_same(const LiveAnalysis& live, const Analysis& a) {
  const auto& ls = live.pdr().steps;
  const auto& rs = a.pdr().steps;
  ASSERT_EQ(ls.size(), rs.size());
  ASSERT_GT(ls.size(), 50u);
  for (std::size_t i = 0; i < ls.size(); ++i) {
    SCOPED_TRACE("step " + std::to_string(i));
    ASSERT_EQ(ls[i].t_s, rs[i].t_s);
    ASSERT_EQ(ls[i].t_start_s, rs[i].t_start_s);
    ASSERT_EQ(ls[i].length_m, rs[i].length_m);
    ASSERT_EQ(ls[i].heading_raw_deg, rs[i].heading_raw_deg);
    ASSERT_EQ(ls[i].gyro_z_sum_deg, rs[i].gyro_z_sum_deg);
    ASSERT_EQ(ls[i].integrated, rs[i].integrated);
    ASSERT_EQ(ls[i].hurried, rs[i].hurried);
  }
  for (Method m : a.methods_run()) {
    SCOPED_TRACE(to_string(m));
    ASSERT_TRUE(live.has(m));
    const std::vector<double>& h = live.heading_deg(m);
    ASSERT_EQ(h.size(), rs.size());
    for (std::size_t i = 0; i < h.size(); ++i) {
      ASSERT_EQ(h[i], a.result(m).heading_deg[i]) << "step " << i;
      ASSERT_EQ(live.track(m).x_m[i], a.result(m).track.x_m[i]) << "step " << i;
      ASSERT_EQ(live.track(m).y_m[i], a.result(m).track.y_m[i]) << "step " << i;
    }
  }
  ASSERT_TRUE(a.robust);
  ASSERT_EQ(live.rkhd_steps().size(), a.robust->variance_deg2.size());
  for (std::size_t i = 0; i < live.rkhd_steps().size(); ++i) {
    ASSERT_EQ(live.rkhd_steps()[i].variance_deg2, a.robust->variance_deg2[i]) << "step " << i;
  }
}

AnalysisOptions real_time(AnalysisOptions o) {
  static_cast<Parameters&>(o) = real_time_parameters(o);
  return o;
}

}  // namespace

TEST(LiveAnalysis, RealTimeParametersAreTheLiveOnes) {
  const Parameters p = real_time_parameters({});
  EXPECT_TRUE(p.pdr.real_time);
  EXPECT_FALSE(p.robust.smoother);
  EXPECT_FALSE(p.mpf.filter.smoother);
  EXPECT_FALSE(p.mpf.jitter_from_data);
  EXPECT_TRUE(is_real_time(p));
  EXPECT_FALSE(is_real_time(Parameters{}));
}

TEST(LiveAnalysis, ASimulatedWalkInChunksGivesTheRecordedRealTimeSteps) {
  const SimResult sim = simulate_walk(scenario_by_name("rectangle-3rd-floor"));
  const Recording rec = read_ipin_log(sim.ipin_log, "walk.txt");
  AnalysisOptions o;
  o.plan = sim.plan;
  o.pdr.start_time_s = rec.truth.front().t_s;
  o.pdr.start_x_m = rec.truth.front().x_m;
  o.pdr.start_y_m = rec.truth.front().y_m;
  LiveAnalysis live(o, "simulated");
  // Chunks of 37 samples of each sensor in turn: the streams arrive out of step with each other.
  const std::size_t n = std::max({rec.accel.size(), rec.gyro.size(), rec.mag.size(), rec.orientation.size()});
  std::size_t steps_midway = 0;
  for (std::size_t k = 0; k < n; k += 37) {
    auto chunk = [&](LiveSensor s, auto const& v) {
      SampleChunk c{s, {}};
      for (std::size_t i = k; i < std::min(v.size(), k + 37); ++i) {
        if constexpr (std::is_same_v<std::decay_t<decltype(v[i])>, Vec3Sample>) c.samples.push_back({v[i].t_s, {v[i].x, v[i].y, v[i].z, 0.0}});
      }
      live.add(c);
    };
    chunk(LiveSensor::accelerometer, rec.accel);
    chunk(LiveSensor::gyroscope, rec.gyro);
    chunk(LiveSensor::magnetometer, rec.mag);
    live.advance();
    if (k < n / 2) steps_midway = live.steps();
  }
  live.advance(true);
  EXPECT_GT(steps_midway, 10u) << "steps come out while the walk goes on";
  AnalysisOptions ro = real_time(o);
  ro.pdr.heading_source = HeadingSource::fused;  // the chunks above carry no orientation
  Recording no_orientation = rec;
  no_orientation.orientation.clear();
  expect_same(live, analyse(no_orientation, ro));
}

TEST(LiveAnalysis, ARealWalkReplayedLiveGivesTheRecordedRealTimeAnalysisStepByStep) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  const std::string trace = data + "/msilc2020-site1-f1/5dda0214c5b77e0006b17406.txt";
  const Recording original = read_recording(trace);
  const PlanBeside found = find_plan_beside(trace, original);
  ASSERT_TRUE(found.plan);
  TempDir dir;
  PhyphoxReplay replay(original, {}, "s1");
  AnalysisOptions o;
  o.plan = *found.plan;
  o.pdr.start_time_s = original.truth.front().t_s - replay.origin_t_s();
  o.pdr.start_x_m = original.truth.front().x_m;
  o.pdr.start_y_m = original.truth.front().y_m;
  LiveAnalysis live(o, "replay");
  LiveRecording rec(dir.file("recording.csv"), "replay");
  const LiveRun run = walk_live(replay, rec, live);
  ASSERT_TRUE(live.has(Method::mpf)) << live.mpf_why_not();
  EXPECT_GT(run.mpf_clouds, 50u);
  // Causal: steps came out during the walk, most within 2 s of their end (the gravity window's and
  // the low-pass's half lengths, the detector's wait for the rise after the closing valley, a poll).
  const auto& steps = live.pdr().steps;
  std::vector<double> delay_s;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (run.step_seen_at_s[i] < replay.span_s()) delay_s.push_back(run.step_seen_at_s[i] - steps[i].t_s);  // not the end's
  }
  ASSERT_GT(delay_s.size(), steps.size() - 5);
  std::sort(delay_s.begin(), delay_s.end());
  EXPECT_GT(delay_s.front(), 1.0) << "no step before the low-pass has its samples";
  EXPECT_LT(delay_s[delay_s.size() / 2], 1.8);
  EXPECT_LT(delay_s[delay_s.size() * 95 / 100], 2.5);
  std::printf("step delay after its end: median %.2f s, p95 %.2f s, most %.2f s\n", delay_s[delay_s.size() / 2],
              delay_s[delay_s.size() * 95 / 100], delay_s.back());
  const Analysis recorded = analyse(read_recording(dir.file("recording.csv")), real_time(o));
  ASSERT_TRUE(recorded.has(Method::mpf));
  expect_same(live, recorded);
  // The smoothed analysis differs: the comparison above can tell them apart.
  const Analysis smoothed = analyse(read_recording(dir.file("recording.csv")), o);
  EXPECT_NE(smoothed.rkhd.heading_deg, live.heading_deg(Method::rkhd));
}

TEST(LiveAnalysis, APhyphoxWalkWithoutOrientationGivesTheRecordedRealTimeAnalysis) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  const Recording original = read_recording(data + "/phyphox-hallway-loop");
  TempDir dir;
  PhyphoxReplay replay(original, {.late_every = 3}, "s1");
  AnalysisOptions o;
  o.directions_deg = std::vector<double>{0.0, 90.0, 180.0, 270.0};
  LiveAnalysis live(o, "replay");
  LiveRecording rec(dir.file("recording.csv"), "replay");
  walk_live(replay, rec, live);
  EXPECT_EQ(live.pdr().heading_source, HeadingSource::fused);
  expect_same(live, analyse(read_recording(dir.file("recording.csv")), real_time(o)));
}

TEST(LiveAnalysis, TheLiveChainRefusesOptionsThatAreNotRealTime) {
  PdrOptions o;
  EXPECT_THROW(CausalPdr(o, 0.0, "x"), std::invalid_argument);
  RobustHeadingOptions r;
  EXPECT_THROW(RobustHeadingFilter({0.0, 90.0}, r), std::invalid_argument);
}
