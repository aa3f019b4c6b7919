// SPDX-License-Identifier: GPL-3.0-or-later
// A recording served as phyphox serves it, polled by the client's own query and reply reader into
// a live recording: every sample arrives once, and the faults do what they say.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "headway/live/live_recording.hpp"
#include "headway/live/phyphox_replay.hpp"
#include "test_support.hpp"

using namespace headway;
using headway::test::TempDir;

namespace {

// Ten seconds at 100 Hz (the magnetometer at 50 Hz) starting at t = 1000 s, with an orientation.
Recording walk() {
  Recording r;
  for (int k = 0; k < 1000; ++k) {
    const double t = 1000.0 + 0.01 * k;
    r.accel.push_back({t, 0.1 * k, 0.2, 9.8});
    r.gyro.push_back({t + 0.002, 0.01, -0.01 * k, 0.3});
    if (k % 2 == 0) r.mag.push_back({t + 0.004, 20.0, -5.0 + 0.01 * k, -40.0});
    r.orientation.push_back({t + 0.001, std::fmod(0.5 * k, 360.0), 2.0, 1.0});
  }
  return r;
}

struct Polled {
  LinkFigures figures;
  std::size_t replies = 0, dropped = 0;
};

// Polls every 0.2 s of experiment time until the walk has ended and a reply brings nothing new, as
// the live client does (the reply that says the walk ended may still hold samples back).
Polled poll(PhyphoxReplay& replay, LiveRecording& rec) {
  Polled p;
  for (double now = 0.2;; now += 0.2) {
    const std::string query = phyphox_get_query(headway_phyphox_buffers(), rec.last_written_t_s());
    const ReplayAnswer a = replay.get(query.substr(query.find('?') + 1), now, now < replay.span_s());
    if (a.dropped) {
      ++p.dropped;
      continue;
    }
    ++p.replies;
    const PhyphoxReply reply = parse_phyphox_get_reply(a.body, headway_phyphox_buffers());
    std::size_t written = 0;
    for (const auto& c : reply.chunks) written += rec.add(c, now);
    if (!reply.status.measuring && written == 0) break;
  }
  p.figures = rec.figures();
  return p;
}

}  // namespace

TEST(PhyphoxReplay, ServesEverySampleOnceOnTheExperimentsClock) {
  TempDir dir;
  const Recording r = walk();
  PhyphoxReplay replay(r, {}, "s1");
  EXPECT_DOUBLE_EQ(replay.origin_t_s(), 1000.0);
  EXPECT_NEAR(replay.span_s(), 9.992, 1e-9);
  LiveRecording rec(dir.file("r.csv"), "replay");
  const Polled p = poll(replay, rec);
  EXPECT_EQ(p.figures[LiveSensor::accelerometer].written, 1000u);
  EXPECT_EQ(p.figures[LiveSensor::gyroscope].written, 1000u);
  EXPECT_EQ(p.figures[LiveSensor::magnetometer].written, 500u);
  EXPECT_EQ(p.figures[LiveSensor::orientation].written, 1000u);
  for (LiveSensor s : kLiveSensors) {
    EXPECT_EQ(p.figures[s].duplicates + p.figures[s].stale + p.figures[s].gaps, 0u) << to_string(s);
  }
  EXPECT_NEAR(p.figures[LiveSensor::accelerometer].first_t_s, 0.0, 1e-12);
  EXPECT_NEAR(p.figures[LiveSensor::gyroscope].last_t_s, 9.992, 1e-9);
}

TEST(PhyphoxReplay, AnswersFullThresholdAndSingleAsPhyphoxDoes) {
  PhyphoxReplay replay(walk(), {}, "s1");
  auto buffer = [&](const std::string& query, const std::string& name) {
    return nlohmann::json::parse(replay.get(query, 0.5, true).body)["buffer"][name];
  };
  EXPECT_EQ(buffer("acc_time=full", "acc_time")["buffer"].size(), 51u);  // 0 to 0.5 s
  EXPECT_EQ(buffer("acc_time=full", "acc_time")["updateMode"], "full");
  EXPECT_EQ(buffer("acc_time=0.305", "acc_time")["buffer"].size(), 20u);  // 0.31 to 0.5
  const auto partial = buffer("accX=0.305%7Cacc_time", "accX");  // '|' percent-encoded, as a URL may carry it
  EXPECT_EQ(partial["updateMode"], "partial");
  ASSERT_EQ(partial["buffer"].size(), 20u);
  EXPECT_DOUBLE_EQ(partial["buffer"][0].get<double>(), 3.1);
  const auto single = buffer("accY", "accY");
  EXPECT_EQ(single["updateMode"], "single");
  EXPECT_EQ(single["buffer"].size(), 1u);
  EXPECT_FALSE(nlohmann::json::parse(replay.get("nosuch=full", 0.5, true).body)["buffer"].contains("nosuch"));
  const auto config = nlohmann::json::parse(replay.config());
  EXPECT_TRUE(phyphox_missing_buffers(replay.config(), headway_phyphox_buffers()).empty()) << config.dump();
  EXPECT_EQ(PhyphoxReplay::control_result(true), "{\"result\":true}");
}

TEST(PhyphoxReplay, DroppedRepliesLoseTheirSpanAndTheRecordingCountsTheGaps) {
  TempDir dir;
  PhyphoxReplay replay(walk(), {.drop_every = 10}, "s1");
  LiveRecording rec(dir.file("r.csv"), "replay");
  const Polled p = poll(replay, rec);
  EXPECT_EQ(p.dropped, 5u);  // requests 10, 20, 30, 40 and 50 of 51
  const auto& acc = p.figures[LiveSensor::accelerometer];
  // Each drop lost 0.2 s; the last one, the walk's last 0.2 s, has no sample after it to open a gap.
  EXPECT_EQ(acc.gaps, 4u);
  EXPECT_NEAR(acc.gap_s, 4 * 0.2, 0.05);  // the poll's clock sums 0.2 s steps: a sample either side
  EXPECT_NEAR(static_cast<double>(acc.written), 1000.0 - 5 * 20, 5.0);
  EXPECT_EQ(acc.duplicates + acc.stale, 0u);
}

TEST(PhyphoxReplay, RepeatedSamplesAreDroppedAsDuplicates) {
  TempDir dir;
  PhyphoxReplay replay(walk(), {.duplicate_every = 3}, "s1");
  LiveRecording rec(dir.file("r.csv"), "replay");
  const Polled p = poll(replay, rec);
  for (LiveSensor s : {LiveSensor::accelerometer, LiveSensor::gyroscope}) {
    EXPECT_EQ(p.figures[s].written, 1000u) << to_string(s);
    EXPECT_GT(p.figures[s].duplicates, 100u) << to_string(s);  // 16 replies repeat half a second each
    EXPECT_EQ(p.figures[s].stale + p.figures[s].gaps, 0u);
  }
}

TEST(PhyphoxReplay, LateSamplesOfOneSensorArriveWithTheNextReplyAndNoneIsLost) {
  TempDir dir;
  PhyphoxReplay replay(walk(), {.late_every = 2}, "s1");
  LiveRecording rec(dir.file("r.csv"), "replay");
  const Polled p = poll(replay, rec);
  EXPECT_EQ(p.figures[LiveSensor::accelerometer].written, 1000u);
  EXPECT_EQ(p.figures[LiveSensor::gyroscope].written, 1000u);
  EXPECT_EQ(p.figures[LiveSensor::magnetometer].written, 500u);
  for (LiveSensor s : kLiveSensors) EXPECT_EQ(p.figures[s].gaps + p.figures[s].stale, 0u) << to_string(s);
}

TEST(PercentDecode, DecodesEscapesAndLeavesTheRest) {
  EXPECT_EQ(percent_decode("1.5%7Cacc_time"), "1.5|acc_time");
  EXPECT_EQ(percent_decode("a%2"), "a%2");
  EXPECT_EQ(percent_decode("%zz+"), "%zz+");
}
