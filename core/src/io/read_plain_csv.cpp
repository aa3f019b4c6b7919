// SPDX-License-Identifier: GPL-3.0-or-later
// Reader for Headway's plain CSV: one header line, then rows. Columns (by name):
//   t_s                         required, seconds
//   acc_x, acc_y, acc_z         required, m/s², gravity included, device frame
//   gyro_x, gyro_y, gyro_z      required, rad/s
//   mag_x, mag_y, mag_z         optional, µT
//   yaw_deg                     optional, the device's own azimuth (clockwise from north)
//   truth_x_m, truth_y_m        optional, planar ground truth in metres
//   truth_lat_deg, truth_lon_deg optional, geodetic ground truth
// Streams at different rates may share the file: a stream takes the rows where all its fields
// are filled; empty fields are allowed everywhere but t_s.
#include <cmath>

#include "headway/base/angles.hpp"
#include "headway/io/csv_table.hpp"
#include "headway/io/read_recording.hpp"
#include "headway/io/sample_stream.hpp"

namespace headway {

Recording read_plain_csv(std::string_view text, const std::string& path) {
  Recording rec;
  rec.format = RecordingFormat::plain_csv;
  rec.source_path = path;
  DiagnosticSink sink;
  const CsvLayout layout = read_csv_layout(text, path);

  const std::array<const char*, 14> names{"t_s",    "acc_x",  "acc_y", "acc_z",   "gyro_x",    "gyro_y",   "gyro_z",
                                          "mag_x",  "mag_y",  "mag_z", "yaw_deg", "truth_x_m", "truth_y_m",
                                          "truth_lat_deg"};
  std::vector<CsvColumn> cols;
  std::array<int, 16> slot{};
  slot.fill(-1);
  for (std::size_t k = 0; k < names.size(); ++k) {
    const auto c = find_column(layout, {names[k]});
    if (!c) {
      if (k < 7) throw InputError(path, layout.header_line, std::string("no '") + names[k] + "' column in the header");
      continue;
    }
    slot[k] = static_cast<int>(cols.size());
    cols.push_back({*c, k == 0});
  }
  if (const auto c = find_column(layout, {"truth_lon_deg"})) {
    slot[14] = static_cast<int>(cols.size());
    cols.push_back({*c, false});
  }

  SampleStream<Vec3Sample> acc("accelerometer", path, sink), gyr("gyroscope", path, sink), mag("magnetometer", path, sink);
  SampleStream<OrientationSample> yaw("yaw", path, sink);
  auto get = [&](std::span<const double> v, int k) {
    return slot[k] < 0 ? std::nan("") : v[static_cast<std::size_t>(slot[k])];
  };
  auto all = [](double a, double b, double c) { return !std::isnan(a) && !std::isnan(b) && !std::isnan(c); };
  for_each_csv_row(text, path, layout, cols, sink, [&](std::span<const double> v, std::size_t line) {
    const double t = get(v, 0);
    if (all(get(v, 1), get(v, 2), get(v, 3))) acc.add({t, get(v, 1), get(v, 2), get(v, 3)}, line);
    if (all(get(v, 4), get(v, 5), get(v, 6))) gyr.add({t, get(v, 4), get(v, 5), get(v, 6)}, line);
    if (all(get(v, 7), get(v, 8), get(v, 9))) mag.add({t, get(v, 7), get(v, 8), get(v, 9)}, line);
    if (!std::isnan(get(v, 10))) yaw.add({t, wrap360(get(v, 10)), 0.0, 0.0}, line);
    if (!std::isnan(get(v, 11)) && !std::isnan(get(v, 12))) {
      TruthPoint p;
      p.t_s = t;
      p.x_m = get(v, 11);
      p.y_m = get(v, 12);
      rec.truth.push_back(p);
      rec.truth_frame = TruthFrame::planar_map;
    } else if (!std::isnan(get(v, 13)) && !std::isnan(get(v, 14))) {
      TruthPoint p;
      p.t_s = t;
      p.lat_deg = get(v, 13);
      p.lon_deg = get(v, 14);
      rec.truth.push_back(p);
      rec.truth_frame = TruthFrame::geodetic;
    }
  });
  rec.accel = acc.finish();
  rec.gyro = gyr.finish();
  rec.mag = mag.finish();
  rec.orientation = yaw.finish();
  rec.warnings = sink.take();
  finish_recording(rec);
  return rec;
}

}  // namespace headway
