// SPDX-License-Identifier: GPL-3.0-or-later
// Every kind of bad input gets an InputError naming the file, the line and what is wrong;
// harmless oddities become warnings.
#include <gtest/gtest.h>

#include "headway/io/read_recording.hpp"
#include "test_support.hpp"

using namespace headway;
using headway::test::TempDir;
using headway::test::write_file;

namespace {
const char* kGood =
    "ACCE;0.010;100.000;0.1;0.2;9.8;3\n"
    "GYRO;0.011;100.001;0.01;0.02;0.03;3\n";

// Reads `content` as a file and returns the error message ("" if none).
std::string error_of(const std::string& content, const std::string& name = "log.txt") {
  TempDir dir;
  const auto path = write_file(dir.file(name), content);
  try {
    read_recording(path);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << "message names the file: " << e.what();
    return e.what();
  }
  return {};
}

void expect_error(const std::string& content, const std::string& where, const std::string& what) {
  const std::string msg = error_of(content);
  EXPECT_NE(msg.find(where), std::string::npos) << "expected '" << where << "' in: " << msg;
  EXPECT_NE(msg.find(what), std::string::npos) << "expected '" << what << "' in: " << msg;
}
}  // namespace

TEST(BadInput, EmptyFile) { expect_error("", "log.txt", "empty"); }

TEST(BadInput, UnknownFormat) { expect_error("hello,world\n1,2\n", "log.txt:1", "unknown format"); }

TEST(BadInput, MissingSensor) { expect_error("ACCE;0.010;100.000;0.1;0.2;9.8;3\n", "log.txt", "missing sensor: no gyroscope"); }

TEST(BadInput, NonNumericField) {
  expect_error(std::string(kGood) + "ACCE;0.03;100.02;abc;0.2;9.8;3\n", "log.txt:3", "not a number: 'abc'");
}

TEST(BadInput, NanAndInf) {
  expect_error(std::string(kGood) + "ACCE;0.03;100.02;NaN;0.2;9.8;3\n", "log.txt:3", "not finite");
  expect_error(std::string(kGood) + "GYRO;0.03;100.02;0;Inf;0;3\n", "log.txt:3", "not finite");
  expect_error("t_s,acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z\n0,0,0,nan,0,0,0\n", "log.txt:2", "not finite");
}

TEST(BadInput, TimestampsGoingBackwards) {
  expect_error(std::string(kGood) + "ACCE;5.0;105.0;0.1;0.2;9.8;3\nACCE;1.0;101.0;0.1;0.2;9.8;3\n", "log.txt:4",
               "goes backwards");
  expect_error("1000\tTYPE_ACCELEROMETER\t0\t0\t9.8\n2000\tTYPE_GYROSCOPE\t0\t0\t0\n900\tTYPE_GYROSCOPE\t0\t0\t0\n",
               "log.txt:3", "goes backwards");
}

TEST(BadInput, FewOutOfOrderSamplesAreAWarning) {
  TempDir dir;
  const auto path = write_file(dir.file("log.txt"), std::string(kGood) +
                                                        "ACCE;0.05;100.05;0.1;0.2;9.8;3\n"
                                                        "ACCE;0.04;100.04;0.1;0.2;9.8;3\n");
  const Recording r = read_recording(path);
  ASSERT_EQ(r.accel.size(), 3u);
  EXPECT_LT(r.accel[1].t_s, r.accel[2].t_s);  // sorted
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].to_string().find("log.txt:4"), std::string::npos);
  EXPECT_NE(r.warnings[0].message.find("out of time order"), std::string::npos);
}

TEST(BadInput, TruncatedLastLineIsAWarning) {
  TempDir dir;
  const auto path = write_file(dir.file("log.txt"), std::string(kGood) + "ACCE;0.03;100.02;0.1");
  const Recording r = read_recording(path);
  EXPECT_EQ(r.accel.size(), 1u);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].message.find("truncated last line"), std::string::npos);
  // The same short record in the middle of a file is an error.
  expect_error(std::string(kGood) + "ACCE;0.03;100.02;0.1\nGYRO;0.05;100.05;0;0;0;3\n", "log.txt:3", "ends after");
}

TEST(BadInput, MissingFileAndMissingFolderSensor) {
  EXPECT_THROW(read_recording("/nonexistent/headway.txt"), InputError);
  TempDir dir;
  write_file(dir.file("p/Accelerometer.csv"), "\"Time (s)\",\"X (m/s^2)\",\"Y (m/s^2)\",\"Z (m/s^2)\"\n0,0,0,9.8\n");
  try {
    read_recording(dir.file("p"));
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing sensor: no gyroscope file (Gyroscope.csv)"), std::string::npos)
        << e.what();
  }
}

TEST(BadInput, CsvMissingColumnNamesIt) {
  const std::string msg = error_of("t_s,acc_x,acc_y,acc_z,gyro_x,gyro_y\n0,0,0,9.8,0,0\n");
  EXPECT_NE(msg.find("no 'gyro_z' column"), std::string::npos) << msg;
}

TEST(BadInput, RotationVectorNotUnit) {
  expect_error("1000\tTYPE_ROTATION_VECTOR\t0.9\t0.9\t0.9\n", "log.txt:1", "not a unit quaternion");
}
