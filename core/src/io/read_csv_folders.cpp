// SPDX-License-Identifier: GPL-3.0-or-later
// Readers for folder exports of phone apps: phyphox (Accelerometer.csv, Gyroscope.csv,
// Magnetometer.csv with "Time (s)","X (...)",...) and Sensor Logger (TotalAcceleration.csv or
// Accelerometer.csv, Gyroscope.csv, Magnetometer.csv, Orientation.csv with
// time (ns), seconds_elapsed, z, y, x). Columns are matched by name, case-insensitively.
#include <cmath>
#include <filesystem>

#include "headway/io/csv_table.hpp"
#include "headway/io/orientation_math.hpp"
#include "headway/io/read_recording.hpp"
#include "headway/io/sample_stream.hpp"
#include "headway/io/text_scan.hpp"

namespace headway {
namespace fs = std::filesystem;
namespace {

std::size_t require_column(const CsvLayout& layout, const std::string& path, const char* what,
                           std::initializer_list<std::string_view> names,
                           std::initializer_list<std::string_view> prefixes = {}) {
  const auto c = find_column(layout, names, prefixes);
  if (!c) throw InputError(path, layout.header_line, std::string("no ") + what + " column in the header");
  return *c;
}

std::vector<Vec3Sample> read_vec3_csv(const std::string& path, const std::string& stream, bool sensor_logger,
                                      DiagnosticSink& sink) {
  const std::string text = read_text_file(path);
  const CsvLayout layout = read_csv_layout(text, path);
  std::array<CsvColumn, 4> cols{};
  if (sensor_logger) {
    cols[0].index = require_column(layout, path, "seconds_elapsed", {"seconds_elapsed"});
    cols[1].index = require_column(layout, path, "x", {"x"});
    cols[2].index = require_column(layout, path, "y", {"y"});
    cols[3].index = require_column(layout, path, "z", {"z"});
  } else {
    cols[0].index = require_column(layout, path, "time", {"time", "t", "time (s)"}, {"time"});
    cols[1].index = require_column(layout, path, "X", {"x"}, {"x"});
    cols[2].index = require_column(layout, path, "Y", {"y"}, {"y"});
    cols[3].index = require_column(layout, path, "Z", {"z"}, {"z"});
  }
  SampleStream<Vec3Sample> samples(stream, path, sink);
  samples.reserve(text.size() / 50);
  for_each_csv_row(text, path, layout, cols, sink, [&](std::span<const double> v, std::size_t line) {
    samples.add({v[0], v[1], v[2], v[3]}, line);
  });
  return samples.finish();
}

std::string find_file(const std::string& folder, std::initializer_list<const char*> names) {
  for (const char* n : names) {
    const fs::path p = fs::path(folder) / n;
    if (fs::exists(p)) return p.string();
  }
  return {};
}

std::string require_file(const std::string& folder, std::initializer_list<const char*> names, const char* sensor) {
  std::string p = find_file(folder, names);
  if (p.empty()) {
    std::string list;
    for (const char* n : names) list += (list.empty() ? "" : " or ") + std::string(n);
    throw InputError(folder, 0, std::string("missing sensor: no ") + sensor + " file (" + list + ")");
  }
  return p;
}

}  // namespace

Recording read_phyphox_folder(const std::string& folder) {
  Recording rec;
  rec.format = RecordingFormat::phyphox;
  rec.source_path = folder;
  DiagnosticSink sink;
  rec.accel = read_vec3_csv(require_file(folder, {"Accelerometer.csv"}, "accelerometer"), "accelerometer", false, sink);
  rec.gyro = read_vec3_csv(require_file(folder, {"Gyroscope.csv"}, "gyroscope"), "gyroscope", false, sink);
  const std::string mag = find_file(folder, {"Magnetometer.csv"});
  if (!mag.empty()) rec.mag = read_vec3_csv(mag, "magnetometer", false, sink);
  rec.metadata["app"] = "phyphox";
  rec.warnings = sink.take();
  finish_recording(rec);
  return rec;
}

Recording read_sensor_logger_folder(const std::string& folder) {
  Recording rec;
  rec.format = RecordingFormat::sensor_logger;
  rec.source_path = folder;
  DiagnosticSink sink;
  // TotalAcceleration includes gravity; Sensor Logger's Accelerometer.csv is user acceleration.
  std::string acc = find_file(folder, {"TotalAcceleration.csv"});
  if (acc.empty()) {
    acc = require_file(folder, {"TotalAcceleration.csv", "Accelerometer.csv"}, "accelerometer");
    rec.accel = read_vec3_csv(acc, "accelerometer", true, sink);
    const std::string gravity = find_file(folder, {"Gravity.csv"});
    if (gravity.empty()) {
      throw InputError(acc, 0, "missing sensor: Accelerometer.csv without gravity needs Gravity.csv "
                               "(or export TotalAcceleration.csv)");
    }
    const auto g = read_vec3_csv(gravity, "gravity", true, sink);
    // Add gravity sample-wise at the nearest earlier time.
    std::size_t j = 0;
    for (auto& s : rec.accel) {
      while (j + 1 < g.size() && g[j + 1].t_s <= s.t_s) ++j;
      if (!g.empty()) {
        s.x += g[j].x;
        s.y += g[j].y;
        s.z += g[j].z;
      }
    }
  } else {
    rec.accel = read_vec3_csv(acc, "accelerometer", true, sink);
  }
  rec.gyro = read_vec3_csv(require_file(folder, {"Gyroscope.csv"}, "gyroscope"), "gyroscope", true, sink);
  const std::string mag = find_file(folder, {"Magnetometer.csv"});
  if (!mag.empty()) rec.mag = read_vec3_csv(mag, "magnetometer", true, sink);

  const std::string orient = find_file(folder, {"Orientation.csv"});
  if (!orient.empty()) {
    const std::string text = read_text_file(orient);
    const CsvLayout layout = read_csv_layout(text, orient);
    const std::array<CsvColumn, 5> cols{CsvColumn{require_column(layout, orient, "seconds_elapsed", {"seconds_elapsed"})},
                                        CsvColumn{require_column(layout, orient, "qw", {"qw"})},
                                        CsvColumn{require_column(layout, orient, "qx", {"qx"})},
                                        CsvColumn{require_column(layout, orient, "qy", {"qy"})},
                                        CsvColumn{require_column(layout, orient, "qz", {"qz"})}};
    SampleStream<OrientationSample> o("orientation", orient, sink);
    for_each_csv_row(text, orient, layout, cols, sink, [&](std::span<const double> v, std::size_t line) {
      o.add(orientation_from_quaternion(v[0], v[1], v[2], v[3], v[4]), line);
    });
    rec.orientation = o.finish();
  }
  rec.metadata["app"] = "Sensor Logger";
  rec.warnings = sink.take();
  finish_recording(rec);
  return rec;
}

}  // namespace headway
