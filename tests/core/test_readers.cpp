// SPDX-License-Identifier: GPL-3.0-or-later
// Readers on small hand-made files of every format.
#include <gtest/gtest.h>

#include "headway/io/read_recording.hpp"
#include "test_support.hpp"

using namespace headway;
using headway::test::TempDir;
using headway::test::write_file;

namespace {
const char* kIpin =
    "% LogFile created by the 'GetSensorData' App for Android.\n"
    "% Model:                   \tSM-A520F\n"
    "ACCE;0.010;100.000;0.1;0.2;9.8;3\n"
    "GYRO;0.011;100.001;0.01;0.02;0.03;3\n"
    "MAGN;0.012;100.002;20;-5;-40;3\n"
    "AHRS;0.013;100.003;1.0;2.0;-30.0;0.1;0.2;0.3;3\n"
    "WIFI;0.2;100.1;eduroam;00:11:22:33:44:55;2412;-70\n"
    "ACCE;0.030;100.020;0.1;0.2;9.7;3\n"
    "GYRO;0.031;100.021;0.01;0.02;0.03;3\n"
    "POSI;0.5;1;49.461282667648;11.111404024309;-2;100\n"
    "POSI;1.5;2;49.461301523533;11.111481467684;-2;100\n";
}  // namespace

TEST(IpinReader, ReadsSensorsOrientationAndTruth) {
  TempDir dir;
  const auto path = write_file(dir.file("log.txt"), kIpin);
  EXPECT_EQ(detect_recording_format(path), RecordingFormat::ipin);
  const Recording r = read_recording(path);
  ASSERT_EQ(r.accel.size(), 2u);
  EXPECT_EQ(r.gyro.size(), 2u);
  EXPECT_EQ(r.mag.size(), 1u);
  ASSERT_EQ(r.orientation.size(), 1u);
  EXPECT_NEAR(r.orientation[0].yaw_deg, 30.0, 1e-12);  // YawZ is counter-clockwise
  // Sensor clock mapped onto the app clock: spacing from SensorTs, offset from AppTs.
  EXPECT_NEAR(r.accel[1].t_s - r.accel[0].t_s, 0.020, 1e-9);
  EXPECT_NEAR(r.accel[0].t_s, 0.010, 1e-9);
  ASSERT_EQ(r.truth.size(), 2u);
  EXPECT_EQ(r.truth_frame, TruthFrame::geodetic);
  EXPECT_DOUBLE_EQ(r.truth[0].x_m, 0.0);
  EXPECT_NEAR(r.truth[1].x_m, 5.61, 0.02);  // east
  EXPECT_NEAR(r.truth[1].y_m, 2.10, 0.02);  // north
  EXPECT_EQ(r.metadata.at("model"), "SM-A520F");
  EXPECT_TRUE(r.warnings.empty());
}

TEST(MsilcReader, ReadsSensorsRotationVectorAndWaypoints) {
  TempDir dir;
  const auto path = write_file(dir.file("trace.txt"),
                               "#\tstartTime:1574567416699\n"
                               "#\tBrand:OPPO\tModel:PBCM10\n"
                               "1574567416710\tTYPE_WAYPOINT\t92.5\t143.5\n"
                               "1574567416839\tTYPE_ACCELEROMETER\t-0.3\t0.79\t5.29\t2\n"
                               "1574567416839\tTYPE_MAGNETIC_FIELD\t23.6\t2.27\t-47.9\t3\n"
                               "1574567416839\tTYPE_GYROSCOPE\t-0.38\t-0.05\t-0.27\t3\n"
                               "1574567416839\tTYPE_ROTATION_VECTOR\t0\t0\t0.7071068\t3\n"
                               "1574567416839\tTYPE_WIFI\tssid\tbssid\t-60\t2412\n"
                               "1574567416859\tTYPE_ACCELEROMETER\t-0.3\t0.79\t5.29\t2\n"
                               "1574567416859\tTYPE_GYROSCOPE\t-0.38\t-0.05\t-0.27\t3\n"
                               "1574567419717\tTYPE_WAYPOINT\t89.5\t144.5\n");
  EXPECT_EQ(detect_recording_format(path), RecordingFormat::msilc);
  const Recording r = read_recording(path);
  EXPECT_EQ(r.accel.size(), 2u);
  EXPECT_NEAR(r.accel[0].t_s, 1574567416.839, 1e-6);
  ASSERT_EQ(r.orientation.size(), 1u);
  // 90° about z (counter-clockwise seen from above): the device y axis points west.
  EXPECT_NEAR(r.orientation[0].yaw_deg, 270.0, 1e-4);
  ASSERT_EQ(r.truth.size(), 2u);
  EXPECT_EQ(r.truth_frame, TruthFrame::planar_map);
  EXPECT_DOUBLE_EQ(r.truth[1].x_m, -3.0);
  EXPECT_DOUBLE_EQ(r.truth[1].y_m, 1.0);
  EXPECT_EQ(r.metadata.at("brand"), "OPPO");
}

TEST(PhyphoxReader, MatchesColumnsByNameWithDecimalComma) {
  TempDir dir;
  // Semicolons, decimal commas, columns in another order, upper/lower case mixed.
  write_file(dir.file("p/Accelerometer.csv"),
             "\"z (m/s^2)\";\"TIME (s)\";\"x (m/s^2)\";\"Y (m/s^2)\"\n9,8;0,01;0,1;0,2\n9,7;0,02;0,1;0,2\n");
  write_file(dir.file("p/Gyroscope.csv"),
             "\"Time (s)\"\t\"X (rad/s)\"\t\"Y (rad/s)\"\t\"Z (rad/s)\"\n0,01\t0\t0\t0,5\n0,02\t0\t0\t0,5");
  write_file(dir.file("p/Magnetometer.csv"),
             "\"Time (s)\",\"X (µT)\",\"Y (µT)\",\"Z (µT)\"\n1.0E-2,20,0,-40\n");
  EXPECT_EQ(detect_recording_format(dir.file("p")), RecordingFormat::phyphox);
  const Recording r = read_recording(dir.file("p"));
  ASSERT_EQ(r.accel.size(), 2u);
  EXPECT_DOUBLE_EQ(r.accel[0].t_s, 0.01);
  EXPECT_DOUBLE_EQ(r.accel[0].x, 0.1);
  EXPECT_DOUBLE_EQ(r.accel[0].z, 9.8);
  ASSERT_EQ(r.gyro.size(), 2u);
  EXPECT_DOUBLE_EQ(r.gyro[1].z, 0.5);
  EXPECT_EQ(r.mag.size(), 1u);
  EXPECT_TRUE(r.truth.empty());
}

TEST(SensorLoggerReader, ReadsZyxColumnsAndOrientation) {
  TempDir dir;
  write_file(dir.file("s/TotalAcceleration.csv"),
             "time,seconds_elapsed,z,y,x\n1700000000000000000,0.00,9.8,0.2,0.1\n1700000000010000000,0.01,9.7,0.2,0.1\n");
  write_file(dir.file("s/Gyroscope.csv"), "time,seconds_elapsed,z,y,x\n1,0.00,0.3,0.2,0.1\n2,0.01,0.3,0.2,0.1\n");
  write_file(dir.file("s/Magnetometer.csv"), "time,seconds_elapsed,z,y,x\n1,0.00,-40,0,20\n");
  write_file(dir.file("s/Orientation.csv"),
             "time,seconds_elapsed,qz,qy,qx,qw,roll,pitch,yaw\n1,0.00,0,0,0,1,0,0,0\n");
  EXPECT_EQ(detect_recording_format(dir.file("s")), RecordingFormat::sensor_logger);
  const Recording r = read_recording(dir.file("s"));
  ASSERT_EQ(r.accel.size(), 2u);
  EXPECT_DOUBLE_EQ(r.accel[0].x, 0.1);
  EXPECT_DOUBLE_EQ(r.accel[0].z, 9.8);
  EXPECT_DOUBLE_EQ(r.gyro[0].x, 0.1);
  ASSERT_EQ(r.orientation.size(), 1u);
  EXPECT_NEAR(r.orientation[0].yaw_deg, 0.0, 1e-9);
}

TEST(PlainCsvReader, StreamsAtDifferentRatesAndTruth) {
  TempDir dir;
  const auto path = write_file(dir.file("walk.csv"),
                               "t_s,acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z,mag_x,mag_y,mag_z,yaw_deg,truth_x_m,truth_y_m\n"
                               "0.00,0.1,0.2,9.8,0,0,0.1,20,0,-40,10,5,6\n"
                               "0.01,0.1,0.2,9.8,0,0,0.1,,,,,,\n"
                               "0.02,0.1,0.2,9.8,0,0,0.1,20,0,-40,-10,7,9\n");
  EXPECT_EQ(detect_recording_format(path), RecordingFormat::plain_csv);
  const Recording r = read_recording(path);
  EXPECT_EQ(r.accel.size(), 3u);
  EXPECT_EQ(r.mag.size(), 2u);
  ASSERT_EQ(r.orientation.size(), 2u);
  EXPECT_DOUBLE_EQ(r.orientation[1].yaw_deg, 350.0);
  ASSERT_EQ(r.truth.size(), 2u);
  EXPECT_DOUBLE_EQ(r.truth[1].x_m, 2.0);
  EXPECT_DOUBLE_EQ(r.truth[1].y_m, 3.0);
}

// A long log read from its file (mapped, its pages handed back as the reader goes, progress
// reported) gives exactly what the reader gives from memory, and a progress callback that throws
// stops the read.
TEST(IpinReader, LongFileMappedEqualsFromMemoryAndProgressIsReported) {
  std::string text = "% LogFile created by the 'GetSensorData' App for Android.\n";
  char line[160];
  for (int i = 0; i < 120000; ++i) {  // 20 minutes at 100 Hz: about 9 MB
    const double t = i * 0.01;
    std::snprintf(line, sizeof line, "GYRO;%.4f;%.4f;%.5f;0.01;-0.02;3\n", t + 0.003, 500.0 + t, 0.001 * (i % 97));
    text += line;
    if (i % 2 == 0) {
      std::snprintf(line, sizeof line, "ACCE;%.4f;%.4f;0.1;%.5f;9.81;3\nMAGN;%.4f;%.4f;20;-5;-40;3\n", t + 0.004,
                    500.0 + t, 0.01 * (i % 13), t + 0.004, 500.0 + t);
      text += line;
    }
    if (i % 7 == 0) text += "WIFI;1.0;500.0;eduroam;00:11:22:33:44:55;2412;-70\n";
  }
  TempDir dir;
  const auto path = write_file(dir.file("long.txt"), text);
  std::vector<std::size_t> done;
  const Recording from_file = read_recording(path, std::nullopt, [&](std::size_t d, std::size_t total) {
    EXPECT_EQ(total, text.size());
    done.push_back(d);
  });
  const Recording from_memory = read_ipin_log(text, path);
  ASSERT_EQ(from_file.accel.size(), 60000u);
  ASSERT_EQ(from_file.gyro.size(), from_memory.gyro.size());
  ASSERT_EQ(from_file.mag.size(), from_memory.mag.size());
  for (std::size_t i = 0; i < from_file.gyro.size(); ++i) {
    ASSERT_EQ(from_file.gyro[i].t_s, from_memory.gyro[i].t_s);
    ASSERT_EQ(from_file.gyro[i].x, from_memory.gyro[i].x);
  }
  for (std::size_t i = 0; i < from_file.accel.size(); ++i) ASSERT_EQ(from_file.accel[i].y, from_memory.accel[i].y);
  EXPECT_NEAR(from_file.accel.front().t_s, 0.004, 1e-9);  // app clock: SensorTs + median(AppTs - SensorTs)
  EXPECT_GE(done.size(), 2u);
  EXPECT_THROW(read_recording(path, std::nullopt, [](std::size_t, std::size_t) { throw std::runtime_error("cancel"); }),
               std::runtime_error);
}
