// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/io/read_recording.hpp"

#include <GeographicLib/LocalCartesian.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "headway/io/mapped_file.hpp"
#include "headway/io/text_scan.hpp"

namespace headway {
namespace fs = std::filesystem;

const char* to_string(RecordingFormat f) {
  switch (f) {
    case RecordingFormat::ipin: return "ipin";
    case RecordingFormat::msilc: return "msilc";
    case RecordingFormat::phyphox: return "phyphox";
    case RecordingFormat::sensor_logger: return "sensor-logger";
    case RecordingFormat::plain_csv: return "csv";
  }
  return "unknown";
}

std::optional<RecordingFormat> parse_recording_format(const std::string& name) {
  for (auto f : {RecordingFormat::ipin, RecordingFormat::msilc, RecordingFormat::phyphox,
                 RecordingFormat::sensor_logger, RecordingFormat::plain_csv}) {
    if (name == to_string(f)) return f;
  }
  return std::nullopt;
}

namespace {

std::string read_head(const std::string& path, std::size_t bytes) {
  std::string head(bytes, '\0');
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw InputError(path, 0, "cannot open file");
  head.resize(std::fread(head.data(), 1, bytes, f));
  std::fclose(f);
  return head;
}

}  // namespace

RecordingFormat detect_recording_format(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, 0, "no such file or folder");
  if (fs::is_directory(path, ec)) {
    for (const char* name : {"TotalAcceleration.csv", "Accelerometer.csv"}) {
      const fs::path p = fs::path(path) / name;
      if (!fs::exists(p)) continue;
      const std::string head = to_lower(read_head(p.string(), 512));
      if (head.find("seconds_elapsed") != std::string::npos) return RecordingFormat::sensor_logger;
      if (head.find("time (s)") != std::string::npos) return RecordingFormat::phyphox;
    }
    throw InputError(path, 0, "unknown format: a folder needs Accelerometer.csv (phyphox) or "
                              "TotalAcceleration.csv/Accelerometer.csv with seconds_elapsed (Sensor Logger)");
  }
  const std::string head = read_head(path, 8192);
  if (head.empty()) throw InputError(path, 0, "file is empty");
  reject_utf16(head, path);
  if (head.find("\tTYPE_") != std::string::npos) return RecordingFormat::msilc;
  for (const char* tag : {"ACCE;", "GYRO;", "MAGN;", "AHRS;", "POSI;"}) {
    if (head.starts_with(tag) || head.find(std::string("\n") + tag) != std::string::npos) return RecordingFormat::ipin;
  }
  if (head.starts_with("% LogFile created by the 'GetSensorData'")) return RecordingFormat::ipin;
  const std::string lower = to_lower(head.substr(0, head.find('\n')));
  if (lower.find("t_s") != std::string::npos && lower.find("acc_x") != std::string::npos) {
    return RecordingFormat::plain_csv;
  }
  throw InputError(path, 1, "unknown format: not an IPIN/GetSensorData log, a Microsoft Indoor Location trace, "
                            "or a Headway CSV (header with t_s, acc_x, ...); use --format to force one");
}

Recording read_recording(const std::string& path, std::optional<RecordingFormat> format, const ReadProgress& progress) {
  const RecordingFormat f = format ? *format : detect_recording_format(path);
  if (f == RecordingFormat::phyphox) return read_phyphox_folder(path);
  if (f == RecordingFormat::sensor_logger) return read_sensor_logger_folder(path);
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path, 0, std::string("a folder, not a ") + to_string(f) + " file");
  MappedFile file(path);
  // The pages behind the reader are handed back as it goes: the text never sits in memory whole.
  const ReadProgress release = [&file, &progress](std::size_t done, std::size_t total) {
    file.release_before(done);
    if (progress) progress(done, total);
  };
  switch (f) {
    case RecordingFormat::ipin: return read_ipin_log(file.text(), path, release);
    case RecordingFormat::msilc: return read_msilc_trace(file.text(), path, release);
    default: return read_plain_csv(file.text(), path);
  }
}

void finish_recording(Recording& rec) {
  if (rec.accel.empty()) throw InputError(rec.source_path, 0, "missing sensor: no accelerometer samples");
  if (rec.gyro.empty()) throw InputError(rec.source_path, 0, "missing sensor: no gyroscope samples");
  std::stable_sort(rec.truth.begin(), rec.truth.end(),
                   [](const TruthPoint& a, const TruthPoint& b) { return a.t_s < b.t_s; });
  if (rec.truth.empty()) {
    rec.truth_frame = TruthFrame::none;
    return;
  }
  if (rec.truth_frame == TruthFrame::geodetic) {
    const double lat0 = *rec.truth.front().lat_deg, lon0 = *rec.truth.front().lon_deg;
    const GeographicLib::LocalCartesian enu(lat0, lon0, 0.0);
    for (auto& p : rec.truth) {
      double e = 0.0, n = 0.0, u = 0.0;
      enu.Forward(*p.lat_deg, *p.lon_deg, 0.0, e, n, u);
      p.x_m = e;
      p.y_m = n;
    }
    rec.origin_lat_deg = lat0;
    rec.origin_lon_deg = lon0;
  } else {
    const double x0 = rec.truth.front().x_m, y0 = rec.truth.front().y_m;
    for (auto& p : rec.truth) {
      p.x_m -= x0;
      p.y_m -= y0;
    }
    rec.metadata["truth_origin_in_map_m"] = std::to_string(x0) + "," + std::to_string(y0);
  }
}

}  // namespace headway
