// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/live/live_samples.hpp"

namespace headway {

const char* to_string(LiveSensor s) {
  switch (s) {
    case LiveSensor::accelerometer: return "accelerometer";
    case LiveSensor::gyroscope: return "gyroscope";
    case LiveSensor::magnetometer: return "magnetometer";
    case LiveSensor::orientation: return "orientation";
  }
  return "?";
}

std::optional<LiveSensor> parse_live_sensor(const std::string& name) {
  for (LiveSensor s : kLiveSensors) {
    if (name == to_string(s)) return s;
  }
  return std::nullopt;
}

}  // namespace headway
