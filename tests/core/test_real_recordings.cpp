// SPDX-License-Identifier: GPL-3.0-or-later
// The shared third-party recordings (../shared/data): they load, and the PDR chain agrees with
// their ground truth. Skipped with a message in a clone without them; failing under CI=true.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "headway/pdr/pdr.hpp"
#include "headway/io/read_recording.hpp"
#include "test_support.hpp"

using namespace headway;

namespace {
double truth_path_length_m(const Recording& r) {
  double d = 0.0;
  for (std::size_t i = 1; i < r.truth.size(); ++i) {
    d += std::hypot(r.truth[i].x_m - r.truth[i - 1].x_m, r.truth[i].y_m - r.truth[i - 1].y_m);
  }
  return d;
}
double walked_m(const PdrResult& p, double t_end_s) {
  double d = 0.0;
  for (const auto& s : p.steps) {
    if (s.integrated && s.t_s <= t_end_s) d += s.length_m;
  }
  return d;
}
}  // namespace

TEST(RealRecordings, PhyphoxHallwayLoopStepsAndDistance) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  const Recording r = read_recording(data + "/phyphox-hallway-loop");
  EXPECT_EQ(r.format, RecordingFormat::phyphox);
  EXPECT_GT(r.accel.size(), 10000u);
  const PdrResult p = run_pdr(r);
  EXPECT_EQ(p.heading_source, HeadingSource::fused);
  // The author's statement: one closed loop, 116 m, 168 steps.
  EXPECT_NEAR(static_cast<double>(p.steps.size()), 168.0, 5.0);
  // A walker outside the benchmark set that K was chosen on. The default model (excursion, K 0.38)
  // measures the loop at 107 m (−8 %); Weinberg's with the same K at 96 m (−17 %): this walker's
  // slower steps cover more ground for the same bounce, which the step's period carries. With the
  // walker's own Weinberg K the distance holds.
  const double excursion_m = walked_m(p, 1e300);
  PdrOptions weinberg;
  weinberg.step_length_model = StepLengthModel::weinberg;
  const double weinberg_m = walked_m(run_pdr(r, weinberg), 1e300);
  EXPECT_NEAR(excursion_m, 116.0, 0.10 * 116.0);
  EXPECT_LT(std::abs(excursion_m - 116.0), std::abs(weinberg_m - 116.0) - 5.0);
  PdrOptions own;
  own.step_length_model = StepLengthModel::weinberg;
  own.step_k = 0.457;
  EXPECT_NEAR(walked_m(run_pdr(r, own), 1e300), 116.0, 0.03 * 116.0);
}

TEST(RealRecordings, Ipin2023Trial22LoadsAndMatchesTruth) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  const Recording r = read_recording(data + "/ipin2023-t3/IPIN2023_T3_TrainingTrial22_repetition01.txt");
  EXPECT_EQ(r.format, RecordingFormat::ipin);
  EXPECT_EQ(r.accel.size(), 7976u);
  EXPECT_EQ(r.gyro.size(), 15956u);
  EXPECT_EQ(r.mag.size(), 7976u);
  EXPECT_EQ(r.orientation.size(), 7976u);
  ASSERT_EQ(r.truth.size(), 12u);
  EXPECT_EQ(r.truth_frame, TruthFrame::geodetic);
  // The walk returns to its first reference point.
  EXPECT_NEAR(r.truth.back().x_m, 0.0, 1e-6);
  const PdrResult p = run_pdr(r);
  EXPECT_EQ(p.heading_source, HeadingSource::device);
  EXPECT_DOUBLE_EQ(p.start_time_s, r.truth.front().t_s);
  const double truth_m = truth_path_length_m(r);  // about 65 m between the marks
  EXPECT_NEAR(truth_m, 64.6, 0.5);
  EXPECT_NEAR(walked_m(p, r.truth.back().t_s), truth_m, 0.15 * truth_m);
}

TEST(RealRecordings, StandingAtAMarkWalksLittle) {
  // IPIN trial 27 rep. 4: the walker stands at a mark from 86.1 s to 118.9 s (the truth does not
  // move), turning on the spot; the detector finds 22 "steps" there. Counted as strides they walk
  // 11.2 m; half of that is below 0.6 of the walk's median amplitude, no stride. The shuffles of
  // the turn on the spot are nearly as strong as strides, which amplitude cannot tell; their
  // hurried periods can (kDefaultMinStridePeriodRatio): 1.1 m are left.
  HEADWAY_REQUIRE_SHARED_DATA(data);
  const Recording r = read_recording(data + "/bench/ipin2023-t3/IPIN2023_T3_TrainingTrial27_repetition04.txt");
  const auto walked_between = [](const PdrResult& p, double a_s, double b_s) {
    double d = 0.0;
    for (const auto& s : p.steps) d += s.t_s > a_s && s.t_s <= b_s ? s.length_m : 0.0;
    return d;
  };
  PdrOptions every;
  every.min_stride_amplitude_ratio = 0.0;
  every.min_stride_period_ratio = 0.0;
  PdrOptions amplitude_only;
  amplitude_only.min_stride_period_ratio = 0.0;
  const PdrResult all = run_pdr(r, every);
  const PdrResult weak_out = run_pdr(r, amplitude_only);
  const PdrResult strides = run_pdr(r);
  const double at_mark = walked_between(all, 86.2, 118.8);
  EXPECT_GT(at_mark, 8.0);
  EXPECT_LT(walked_between(weak_out, 86.2, 118.8), 0.6 * at_mark);
  EXPECT_LT(walked_between(strides, 86.2, 118.8), 0.15 * at_mark);
  // The walking legs keep (nearly) every step: 9 m from 118.9 s to 127.5 s.
  EXPECT_GT(walked_between(strides, 118.9, 127.5), 0.9 * walked_between(all, 118.9, 127.5));
  std::size_t hurried = 0;
  for (const auto& s : strides.steps) hurried += s.hurried ? 1 : 0;
  std::printf("at the mark: %.2f m every step, %.2f m without the weak ones, %.2f m without the hurried too (%zu hurried in the walk)\n",
              at_mark, walked_between(weak_out, 86.2, 118.8), walked_between(strides, 86.2, 118.8), hurried);
}

TEST(RealRecordings, MsilcSite1F1LoadsAndMatchesTruth) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  const Recording r = read_recording(data + "/msilc2020-site1-f1/5dda0214c5b77e0006b17406.txt");
  EXPECT_EQ(r.format, RecordingFormat::msilc);
  EXPECT_EQ(r.accel.size(), 4437u);
  EXPECT_EQ(r.orientation.size(), 4437u);
  ASSERT_EQ(r.truth.size(), 15u);
  EXPECT_EQ(r.truth_frame, TruthFrame::planar_map);
  EXPECT_DOUBLE_EQ(r.truth.front().x_m, 0.0);
  const PdrResult p = run_pdr(r);
  const double truth_m = truth_path_length_m(r);  // about 100 m between the waypoints
  EXPECT_NEAR(truth_m, 100.3, 0.5);
  // This walker's steps are longer for their acceleration than the default K assumes (+22 %).
  EXPECT_NEAR(walked_m(p, r.truth.back().t_s), truth_m, 0.25 * truth_m);
}

TEST(RealRecordings, HeadingSourcesAgreeOnTheIpinWalk) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  const Recording r = read_recording(data + "/ipin2023-t3/IPIN2023_T3_TrainingTrial22_repetition01.txt");
  PdrOptions o;
  const PdrResult device = run_pdr(r, o);
  o.heading_source = HeadingSource::fused;
  const PdrResult fused = run_pdr(r, o);
  ASSERT_EQ(device.steps.size(), fused.steps.size());
  // Same turning direction: over every stretch of ten steps of the walk (after the start, turns
  // of 30° to 150° so that the sense is unambiguous), the device azimuth and the fused
  // compass+gyro heading turn the same way (both clockwise-positive).
  int agree = 0, total = 0;
  for (std::size_t i = 10; i < device.steps.size(); i += 10) {
    const double dd = std::remainder(device.steps[i].heading_raw_deg - device.steps[i - 10].heading_raw_deg, 360.0);
    const double df = std::remainder(fused.steps[i].heading_raw_deg - fused.steps[i - 10].heading_raw_deg, 360.0);
    if (!device.steps[i - 10].integrated || std::abs(dd) < 30.0 || std::abs(dd) > 150.0) continue;
    ++total;
    agree += (dd > 0) == (df > 0);
  }
  EXPECT_GE(total, 3);
  EXPECT_EQ(agree, total);
}
