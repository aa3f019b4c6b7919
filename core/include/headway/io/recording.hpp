// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One model of a recording, whatever file it came from.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "headway/base/diagnostics.hpp"

namespace headway {

/// A three-axis sample in the device frame (Android convention: x right, y up the screen,
/// z out of the screen). Units depend on the stream: m/s² (gravity included), rad/s, µT.
struct Vec3Sample {
  double t_s = 0.0;
  double x = 0.0, y = 0.0, z = 0.0;
};

/// The device's own orientation estimate, as the phone reported it.
struct OrientationSample {
  double t_s = 0.0;
  double yaw_deg = 0.0;  ///< azimuth of the device y axis, clockwise from (magnetic) north, [0, 360)
  double pitch_deg = 0.0;
  double roll_deg = 0.0;
};

/// A ground-truth point. Planar coordinates in metres (x east or map-right, y north or map-up)
/// with the origin at the first truth point; latitude/longitude kept when the source had them.
struct TruthPoint {
  double t_s = 0.0;
  double x_m = 0.0, y_m = 0.0;
  std::optional<double> lat_deg, lon_deg;
  std::optional<int> floor;
};

enum class TruthFrame {
  none,        ///< the recording has no truth
  geodetic,    ///< truth was latitude/longitude: x east, y north (local tangent plane)
  planar_map,  ///< truth was already in a plan's metric frame: x map-right, y map-up
};

enum class RecordingFormat { ipin, msilc, phyphox, sensor_logger, plain_csv };

const char* to_string(RecordingFormat f);
std::optional<RecordingFormat> parse_recording_format(const std::string& name);

struct Recording {
  RecordingFormat format = RecordingFormat::plain_csv;
  std::string source_path;
  std::vector<Vec3Sample> accel;  ///< m/s², gravity included
  std::vector<Vec3Sample> gyro;   ///< rad/s
  std::vector<Vec3Sample> mag;    ///< µT
  std::vector<OrientationSample> orientation;  ///< empty when the log has none
  std::vector<TruthPoint> truth;               ///< sorted by time
  TruthFrame truth_frame = TruthFrame::none;
  std::optional<double> origin_lat_deg, origin_lon_deg;  ///< geodetic origin of x/y (first truth point)
  std::map<std::string, std::string> metadata;  ///< device, logger, dates: whatever the file says
  std::vector<Diagnostic> warnings;
};

}  // namespace headway
