// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Samples as they arrive from a live source: in chunks, one sensor a chunk, in the phone's time order.
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace headway {

enum class LiveSensor { accelerometer, gyroscope, magnetometer, orientation };
inline constexpr std::array<LiveSensor, 4> kLiveSensors{LiveSensor::accelerometer, LiveSensor::gyroscope,
                                                        LiveSensor::magnetometer, LiveSensor::orientation};

/// "accelerometer", "gyroscope", "magnetometer", "orientation".
const char* to_string(LiveSensor s);
std::optional<LiveSensor> parse_live_sensor(const std::string& name);

/// One sample on the phone's clock. A three-axis sensor fills v[0..2] (x, y, z in m/s² with
/// gravity, rad/s or µT); the orientation fills v as the unit quaternion (w, x, y, z) that turns
/// the device frame into east-north-up.
struct LiveSample {
  double t_s = 0.0;
  std::array<double, 4> v{};
};

/// The samples of one sensor that one reply brought, oldest first as the phone sent them.
struct SampleChunk {
  LiveSensor sensor = LiveSensor::accelerometer;
  std::vector<LiveSample> samples;
};

}  // namespace headway
