// SPDX-License-Identifier: GPL-3.0-or-later
// The live recording: samples appended as they arrive, duplicates, stale and non-finite samples
// dropped and counted, gaps counted, units checked, and the CSV read back by Headway's reader.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "headway/io/orientation_math.hpp"
#include "headway/io/read_recording.hpp"
#include "headway/live/live_recording.hpp"
#include "test_support.hpp"

using namespace headway;
using headway::test::TempDir;

namespace {

// n samples of a sensor from t0 every dt, with values that change from sample to sample.
SampleChunk chunk(LiveSensor sensor, double t0, double dt, int n) {
  SampleChunk c;
  c.sensor = sensor;
  for (int k = 0; k < n; ++k) {
    const double t = t0 + dt * k;
    LiveSample s{t, {0.1 * std::sin(t), 0.2 + 0.01 * k, 9.81, 0.0}};
    if (sensor == LiveSensor::gyroscope) s.v = {0.01 * k, -0.02, 0.3 * std::cos(t), 0.0};
    if (sensor == LiveSensor::magnetometer) s.v = {20.0 + t, -5.0, -40.0, 0.0};
    if (sensor == LiveSensor::orientation) {
      const auto q = quaternion_from_orientation({t, std::fmod(10.0 * t, 360.0), 5.0, -3.0});
      s.v = q;
    }
    c.samples.push_back(s);
  }
  return c;
}

}  // namespace

TEST(LiveRecording, WritesWhatArrivesAndHeadwaysReaderReadsTheSameSamples) {
  TempDir dir;
  const std::string path = dir.file("recording.csv");
  std::vector<SampleChunk> sent;
  {
    LiveRecording rec(path, "127.0.0.1:8080");
    for (int k = 0; k < 5; ++k) {
      for (LiveSensor s : kLiveSensors) {
        const double dt = s == LiveSensor::magnetometer ? 0.02 : 0.01;
        sent.push_back(chunk(s, 0.003 + k * 0.5, dt, static_cast<int>(0.5 / dt)));
        EXPECT_EQ(rec.add(sent.back(), k * 0.5), sent.back().samples.size());
      }
    }
    EXPECT_EQ(rec.figures()[LiveSensor::accelerometer].written, 250u);
    EXPECT_NEAR(rec.figures()[LiveSensor::accelerometer].rate_hz, 100.0, 1e-6);
    EXPECT_NEAR(rec.figures()[LiveSensor::magnetometer].rate_hz, 50.0, 1e-6);
    EXPECT_EQ(rec.figures()[LiveSensor::gyroscope].gaps, 0u);
    EXPECT_TRUE(rec.warnings().empty()) << rec.warnings().front().to_string();
    // Flushed as it goes: the file already holds every row before the recording closes.
    const Recording partial = read_recording(path);
    EXPECT_EQ(partial.accel.size(), 250u);
  }
  const Recording back = read_recording(path);
  EXPECT_EQ(back.format, RecordingFormat::plain_csv);
  ASSERT_EQ(back.accel.size(), 250u);
  ASSERT_EQ(back.gyro.size(), 250u);
  ASSERT_EQ(back.mag.size(), 125u);
  ASSERT_EQ(back.orientation.size(), 250u);
  std::size_t a = 0, g = 0, m = 0, o = 0;
  for (const auto& c : sent) {
    for (const auto& s : c.samples) {
      if (c.sensor == LiveSensor::accelerometer) {
        const auto& r = back.accel[a++];
        EXPECT_EQ(r.t_s, s.t_s);
        EXPECT_EQ(r.x, s.v[0]);
        EXPECT_EQ(r.y, s.v[1]);
        EXPECT_EQ(r.z, s.v[2]);
      } else if (c.sensor == LiveSensor::gyroscope) {
        EXPECT_EQ(back.gyro[g++].z, s.v[2]);
      } else if (c.sensor == LiveSensor::magnetometer) {
        EXPECT_EQ(back.mag[m++].x, s.v[0]);
      } else {
        const double yaw = orientation_from_quaternion(s.t_s, s.v[0], s.v[1], s.v[2], s.v[3]).yaw_deg;
        EXPECT_NEAR(back.orientation[o].yaw_deg, std::fmod(10.0 * s.t_s, 360.0), 1e-6);
        EXPECT_EQ(back.orientation[o++].yaw_deg, yaw);
      }
    }
  }
}

TEST(LiveRecording, DropsAndCountsDuplicatesAndStaleSamples) {
  TempDir dir;
  LiveRecording rec(dir.file("r.csv"), "phone");
  EXPECT_EQ(rec.add(chunk(LiveSensor::accelerometer, 0.0, 0.01, 100), 0.0), 100u);
  // The last 30 again with 20 new ones: a reply that repeats what was sent.
  SampleChunk again = chunk(LiveSensor::accelerometer, 0.0, 0.01, 120);
  again.samples.erase(again.samples.begin(), again.samples.begin() + 70);
  EXPECT_EQ(rec.add(again, 0.5), 20u);
  EXPECT_EQ(rec.figures()[LiveSensor::accelerometer].duplicates, 30u);
  // Times never written but older than the newest written: stale, dropped.
  EXPECT_EQ(rec.add(chunk(LiveSensor::accelerometer, 0.505, 0.01, 3), 0.6), 0u);
  EXPECT_EQ(rec.figures()[LiveSensor::accelerometer].stale, 3u);
  // A chunk out of order within itself: the sample going back is dropped.
  SampleChunk c = chunk(LiveSensor::accelerometer, 1.20, 0.01, 3);
  std::swap(c.samples[1], c.samples[2]);
  EXPECT_EQ(rec.add(c, 0.7), 2u);
  EXPECT_EQ(rec.figures()[LiveSensor::accelerometer].stale, 4u);
  EXPECT_EQ(rec.figures()[LiveSensor::accelerometer].written, 122u);
  EXPECT_DOUBLE_EQ(rec.last_written_t_s().at(LiveSensor::accelerometer), 1.22);
  EXPECT_EQ(rec.last_written_t_s().count(LiveSensor::gyroscope), 0u);
  bool stale_said = false;
  for (const auto& w : rec.warnings()) stale_said = stale_said || w.message.find("older than the last written") != std::string::npos;
  EXPECT_TRUE(stale_said);
  rec.add(chunk(LiveSensor::gyroscope, 0.0, 0.01, 10), 0.8);  // the reader needs a gyroscope too
  rec.close();
  EXPECT_EQ(read_recording(rec.path()).accel.size(), 122u);
}

TEST(LiveRecording, LateSamplesOfOneSensorStillArriveWhileAnotherMovesOn) {
  TempDir dir;
  LiveRecording rec(dir.file("r.csv"), "phone");
  rec.add(chunk(LiveSensor::accelerometer, 0.0, 0.01, 100), 1.0);
  rec.add(chunk(LiveSensor::accelerometer, 1.0, 0.01, 100), 2.0);
  rec.add(chunk(LiveSensor::gyroscope, 0.0, 0.01, 200), 2.0);  // the gyroscope's first second came late
  EXPECT_EQ(rec.figures()[LiveSensor::gyroscope].written, 200u);
  EXPECT_EQ(rec.figures()[LiveSensor::gyroscope].stale, 0u);
  EXPECT_EQ(rec.figures()[LiveSensor::gyroscope].gaps, 0u);
}

TEST(LiveRecording, CountsGapsAndTheirSeconds) {
  TempDir dir;
  LiveRecording rec(dir.file("r.csv"), "phone");
  rec.add(chunk(LiveSensor::gyroscope, 0.0, 0.01, 100), 0.0);
  rec.add(chunk(LiveSensor::gyroscope, 1.49, 0.01, 100), 1.0);  // 0.99 -> 1.49: half a second missing
  rec.add(chunk(LiveSensor::gyroscope, 2.52, 0.01, 100), 2.0);  // 2.48 -> 2.52: 3 samples missing, not a gap
  const auto& f = rec.figures()[LiveSensor::gyroscope];
  EXPECT_EQ(f.gaps, 1u);
  EXPECT_NEAR(f.gap_s, 0.49, 1e-9);
  ASSERT_EQ(rec.gaps().size(), 1u);
  EXPECT_EQ(rec.gaps()[0].sensor, LiveSensor::gyroscope);
  EXPECT_DOUBLE_EQ(rec.gaps()[0].from_t_s, 0.99);
  EXPECT_DOUBLE_EQ(rec.gaps()[0].to_t_s, 1.49);
  rec.add(chunk(LiveSensor::gyroscope, 3.6, 0.01, 10), 3.0);  // 3.51 -> 3.6
  EXPECT_EQ(f.gaps, 2u);
}

TEST(LiveRecording, NonFiniteSamplesAreDroppedWithAWarning) {
  TempDir dir;
  LiveRecording rec(dir.file("r.csv"), "192.168.1.5:8080");
  SampleChunk c = chunk(LiveSensor::magnetometer, 0.0, 0.02, 5);
  c.samples[1].v[2] = std::numeric_limits<double>::quiet_NaN();
  c.samples[3].t_s = std::numeric_limits<double>::infinity();
  EXPECT_EQ(rec.add(c, 0.0), 3u);
  EXPECT_EQ(rec.figures()[LiveSensor::magnetometer].invalid, 2u);
  const auto w = rec.warnings();
  ASSERT_FALSE(w.empty());
  EXPECT_EQ(w[0].to_string(), "192.168.1.5:8080: warning: magnetometer sample at t = 0.02 s is not finite; dropped");
}

TEST(LiveRecording, ImplausibleUnitsAreSaidOnceAndTheStreamGoesOn) {
  TempDir dir;
  LiveRecording rec(dir.file("r.csv"), "phone");
  SampleChunk in_g = chunk(LiveSensor::accelerometer, 0.0, 0.01, 200);
  for (auto& s : in_g.samples) s.v = {0.0, 0.0, 1.0, 0.0};  // 1 g: an accelerometer in g
  SampleChunk in_dps = chunk(LiveSensor::gyroscope, 0.0, 0.01, 200);
  for (auto& s : in_dps.samples) s.v = {0.0, 0.0, 45.0, 0.0};
  SampleChunk in_gauss = chunk(LiveSensor::magnetometer, 0.0, 0.01, 200);
  for (auto& s : in_gauss.samples) s.v = {0.2, 0.0, -0.4, 0.0};
  EXPECT_EQ(rec.add(in_g, 0.0), 200u);
  rec.add(in_dps, 0.0);
  rec.add(in_gauss, 0.0);
  rec.add(chunk(LiveSensor::orientation, 0.0, 0.01, 100), 0.0);  // unit quaternions: no warning
  const auto w = rec.warnings();
  ASSERT_EQ(w.size(), 3u);
  EXPECT_NE(w[0].message.find("accelerometer: the median magnitude of the first 50 samples, 1, looks like g"), std::string::npos)
      << w[0].message;
  EXPECT_NE(w[1].message.find("gyroscope: the median magnitude of the first 50 samples, 45, looks like deg/s"), std::string::npos);
  EXPECT_NE(w[2].message.find("magnetometer"), std::string::npos);
}

TEST(LiveRecording, DelayIsTheLagBehindTheQuickestChunk) {
  TempDir dir;
  LiveRecording rec(dir.file("r.csv"), "phone");
  rec.add(chunk(LiveSensor::accelerometer, 0.0, 0.01, 10), 100.10);  // newest 0.09 s, at 100.10: offset 100.01
  EXPECT_DOUBLE_EQ(rec.figures().delay_s, 0.0);
  rec.add(chunk(LiveSensor::accelerometer, 0.1, 0.01, 10), 100.35);  // newest 0.19 s: offset 100.16
  EXPECT_NEAR(rec.figures().delay_s, 0.15, 1e-9);
  rec.add(chunk(LiveSensor::accelerometer, 0.2, 0.01, 10), 100.29);  // offset 100.0: the quickest now
  EXPECT_NEAR(rec.figures().delay_s, 0.0, 1e-9);
  EXPECT_NEAR(rec.figures().delay_max_s, 0.15, 1e-9);
}

TEST(LiveRecording, AnUnwritableFileIsAnErrorNamingIt) {
  try {
    LiveRecording rec("/nonexistent-folder/recording.csv", "phone");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/recording.csv: cannot write"), std::string::npos);
  }
}

TEST(OrientationMath, TheQuaternionOfAnOrientationGivesItBack) {
  for (double yaw : {0.0, 37.0, 123.5, 181.0, 359.0}) {
    for (double pitch : {-60.0, -5.0, 0.0, 30.0, 80.0}) {
      for (double roll : {-170.0, -20.0, 0.0, 45.0, 120.0}) {
        const auto q = quaternion_from_orientation({0.0, yaw, pitch, roll});
        EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-12);
        const auto o = orientation_from_quaternion(0.0, q[0], q[1], q[2], q[3]);
        EXPECT_NEAR(o.yaw_deg, yaw, 1e-9) << yaw << " " << pitch << " " << roll;
        EXPECT_NEAR(o.pitch_deg, pitch, 1e-9);
        EXPECT_NEAR(o.roll_deg, roll, 1e-9);
      }
    }
  }
}
