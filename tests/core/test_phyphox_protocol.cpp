// SPDX-License-Identifier: GPL-3.0-or-later
// phyphox's /get query as the live client builds it, and its replies read, good and bad.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "headway/live/phyphox_protocol.hpp"

using namespace headway;

namespace {

const auto& kBuffers = headway_phyphox_buffers();

// A reply with the three required sensors' buffers holding `n` samples from t0 (acc, gyro, mag alike).
std::string reply_with(int n, double t0, bool measuring = true, const std::string& extra = "") {
  auto arr = [&](double base, double step) {
    std::string a = "[";
    for (int k = 0; k < n; ++k) a += (k ? "," : "") + shortest_decimal(base + step * k);
    return a + "]";
  };
  std::string b;
  for (const char* s : {"acc", "gyr", "mag"}) {
    b += std::string(b.empty() ? "" : ",") + "\"" + s + "_time\":{\"size\":0,\"updateMode\":\"partial\",\"buffer\":" +
         arr(t0, 0.01) + "}";
    for (const char* c : {"X", "Y", "Z"}) {
      b += std::string(",\"") + s + c + "\":{\"size\":0,\"updateMode\":\"partial\",\"buffer\":" + arr(1.0, 0.5) + "}";
    }
  }
  return "{\"buffer\":{" + b + extra + "},\"status\":{\"session\":\"ab12\",\"measuring\":" +
         (measuring ? "true" : "false") + ",\"timedRun\":false,\"countDown\":0}}";
}

std::string error_of(const std::string& reply) {
  try {
    parse_phyphox_get_reply(reply, kBuffers);
  } catch (const PhyphoxReplyError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(PhyphoxQuery, AsksForWholeBuffersBeforeAnySampleIsSeen) {
  const std::string q = phyphox_get_query(kBuffers, {});
  EXPECT_EQ(q.rfind("/get?acc_time=full&accX=full&accY=full&accZ=full&gyr_time=full", 0), 0u) << q;
  EXPECT_NE(q.find("&att_time=full&attW=full&attX=full&attY=full&attZ=full"), std::string::npos) << q;
}

TEST(PhyphoxQuery, AsksEachSensorForWhatIsNewSinceItsOwnLastTime) {
  const std::string q = phyphox_get_query(kBuffers, {{LiveSensor::accelerometer, 12.345}, {LiveSensor::gyroscope, 0.1}});
  EXPECT_NE(q.find("acc_time=12.345&accX=12.345|acc_time&accY=12.345|acc_time&accZ=12.345|acc_time&"), std::string::npos) << q;
  EXPECT_NE(q.find("gyr_time=0.1&gyrX=0.1|gyr_time&"), std::string::npos) << q;
  EXPECT_NE(q.find("mag_time=full&magX=full&"), std::string::npos) << q;  // not seen yet
}

TEST(PhyphoxQuery, ThresholdsReadBackToTheSameTime) {
  const double t = 0.1 + 0.2;  // 0.30000000000000004
  const std::string text = shortest_decimal(t);
  EXPECT_EQ(std::stod(text), t) << text;
  EXPECT_NE(phyphox_get_query(kBuffers, {{LiveSensor::accelerometer, t}}).find("acc_time=" + text + "&"), std::string::npos);
}

TEST(PhyphoxReply, ReadsChunksPerSensorAndTheStatus) {
  const auto r = parse_phyphox_get_reply(reply_with(3, 2.0, false), kBuffers);
  EXPECT_EQ(r.status.session, "ab12");
  EXPECT_FALSE(r.status.measuring);
  ASSERT_EQ(r.chunks.size(), 3u);  // no orientation buffers in the reply: that sensor is optional
  EXPECT_EQ(r.chunks[1].sensor, LiveSensor::gyroscope);
  ASSERT_EQ(r.chunks[1].samples.size(), 3u);
  EXPECT_DOUBLE_EQ(r.chunks[1].samples[2].t_s, 2.02);
  EXPECT_DOUBLE_EQ(r.chunks[1].samples[2].v[0], 2.0);
  EXPECT_DOUBLE_EQ(r.chunks[1].samples[2].v[2], 2.0);
}

TEST(PhyphoxReply, EmptyBuffersGiveNoChunkAndNullIsNaN) {
  EXPECT_TRUE(parse_phyphox_get_reply(reply_with(0, 0.0), kBuffers).chunks.empty());
  std::string r = reply_with(2, 0.0);
  const std::size_t at = r.find("\"accY\":{\"size\":0,\"updateMode\":\"partial\",\"buffer\":[1,");
  ASSERT_NE(at, std::string::npos);
  r.replace(r.find("[1,", at), 3, "[null,");
  const auto chunks = parse_phyphox_get_reply(r, kBuffers).chunks;
  EXPECT_TRUE(std::isnan(chunks[0].samples[0].v[1]));
  EXPECT_DOUBLE_EQ(chunks[0].samples[1].v[1], 1.5);
}

TEST(PhyphoxReply, ReadsTheOrientationQuaternionWhereThePhoneHasOne) {
  const std::string att =
      ",\"att_time\":{\"buffer\":[0.5]},\"attW\":{\"buffer\":[1]},\"attX\":{\"buffer\":[0]},"
      "\"attY\":{\"buffer\":[0]},\"attZ\":{\"buffer\":[0.25]}";
  const auto r = parse_phyphox_get_reply(reply_with(1, 0.0, true, att), kBuffers);
  ASSERT_EQ(r.chunks.size(), 4u);
  EXPECT_EQ(r.chunks[3].sensor, LiveSensor::orientation);
  EXPECT_DOUBLE_EQ(r.chunks[3].samples[0].v[0], 1.0);
  EXPECT_DOUBLE_EQ(r.chunks[3].samples[0].v[3], 0.25);
}

TEST(PhyphoxReply, MalformedRepliesSayWhatAndWhere) {
  EXPECT_NE(error_of("{\"buffer\":").find("the /get reply is not JSON (at byte"), std::string::npos);
  EXPECT_NE(error_of("[1,2]").find("the /get reply is array, not an object"), std::string::npos);
  EXPECT_NE(error_of("{\"status\":{\"measuring\":true}}").find("no \"buffer\" object"), std::string::npos);
  std::string r = reply_with(2, 0.0);
  EXPECT_NE(error_of(r.substr(0, r.find(",\"status\"")) + "}").find("no \"status\" object"), std::string::npos);
  std::string no_measuring = r;
  no_measuring.replace(no_measuring.find("\"measuring\":true"), 16, "\"measuring\":1");
  EXPECT_NE(error_of(no_measuring).find("no boolean \"measuring\""), std::string::npos);
  std::string no_gyr_y = r;
  no_gyr_y.replace(no_gyr_y.find("\"gyrY\""), 6, "\"gyrQ\"");
  EXPECT_NE(error_of(no_gyr_y).find("the reply has no buffer 'gyrY'"), std::string::npos) << error_of(no_gyr_y);
  std::string short_mag = r;
  short_mag.replace(short_mag.find("[1,1.5]", short_mag.find("\"magZ\"")), 7, "[1]");
  EXPECT_NE(error_of(short_mag).find("buffer 'magZ' has 1 values but its time buffer 'mag_time' has 2"), std::string::npos)
      << error_of(short_mag);
  std::string text_value = r;
  text_value.replace(text_value.find("[1,1.5]", text_value.find("\"accX\"")), 7, "[1,\"x\"]");
  EXPECT_NE(error_of(text_value).find("buffer 'accX' element 1 is string, not a number"), std::string::npos);
  std::string not_array = r;
  const std::size_t acc_z = not_array.find("\"accZ\":");
  not_array.replace(not_array.find("\"buffer\":", acc_z), 9, "\"values\":");
  EXPECT_NE(error_of(not_array).find("buffer 'accZ' has no \"buffer\" array"), std::string::npos);
  std::string not_object = "{\"buffer\":{\"acc_time\":[1]},\"status\":{\"measuring\":true}}";
  EXPECT_NE(error_of(not_object).find("buffer 'acc_time' is not an object"), std::string::npos);
  EXPECT_NE(error_of(r.replace(r.find("\"ab12\""), 6, "[]")).find("status \"session\" is array"), std::string::npos);
  // A number beyond a double's range (found by fuzz_phyphox_reply): refused as the others are.
  std::string huge = reply_with(2, 0.0);
  huge.replace(huge.find("[1,1.5]", huge.find("\"accX\"")), 7, "[1,0.1e3080]");
  EXPECT_NE(error_of(huge).find("the /get reply is not JSON that phyphox sends"), std::string::npos) << error_of(huge);
}

TEST(PhyphoxConfig, NamesTheRequiredBuffersTheExperimentLacks) {
  EXPECT_TRUE(phyphox_missing_buffers(
                  "{\"buffers\":[{\"name\":\"acc_time\"},{\"name\":\"accX\"},{\"name\":\"accY\"},{\"name\":\"accZ\"},"
                  "{\"name\":\"gyr_time\"},{\"name\":\"gyrX\"},{\"name\":\"gyrY\"},{\"name\":\"gyrZ\"},"
                  "{\"name\":\"mag_time\"},{\"name\":\"magX\"},{\"name\":\"magY\"},{\"name\":\"magZ\"}]}",
                  kBuffers)
                  .empty());
  const auto missing = phyphox_missing_buffers("{\"buffers\":[{\"name\":\"accX\"}]}", kBuffers);
  EXPECT_EQ(missing.size(), 11u);
  EXPECT_EQ(missing.front(), "accY");
  EXPECT_THROW(phyphox_missing_buffers("{\"title\":\"x\"}", kBuffers), PhyphoxReplyError);
}
