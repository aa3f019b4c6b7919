// Reader for IPIN competition / GetSensorData logfiles: one ';'-separated record per line,
// '%' lines are comments. Used records: ACCE, GYRO, MAGN, AHRS, POSI; all others are skipped.
//
// Clock: every record carries the app timestamp (AppTs, one clock for all records, POSI
// included); sensor records also carry the sensor's own finer timestamp (SensorTs). Sensor
// samples are placed on the app clock as SensorTs + median(AppTs - SensorTs) of their stream, so
// they keep the sensor's even spacing and share the clock of the ground truth.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "headway/base/angles.hpp"
#include "headway/io/read_recording.hpp"
#include "headway/io/record_fields.hpp"
#include "headway/io/sample_stream.hpp"

namespace headway {
namespace {

struct TimedVec3 {
  double t_s = 0.0;  // sensor clock while reading
  double app_t_s = 0.0;
  double x = 0.0, y = 0.0, z = 0.0;
};

double median_offset(std::vector<double>& offsets) {
  if (offsets.empty()) return 0.0;
  auto mid = offsets.begin() + static_cast<std::ptrdiff_t>(offsets.size() / 2);
  std::nth_element(offsets.begin(), mid, offsets.end());
  return *mid;
}

std::vector<Vec3Sample> to_app_clock(std::vector<TimedVec3> in) {
  std::vector<double> offsets;
  offsets.reserve(in.size());
  for (const auto& s : in) offsets.push_back(s.app_t_s - s.t_s);
  const double offset = median_offset(offsets);
  std::vector<Vec3Sample> out;
  out.reserve(in.size());
  for (const auto& s : in) out.push_back({s.t_s + offset, s.x, s.y, s.z});
  return out;
}

void read_metadata_comment(std::string_view line, Recording& rec) {
  // "% Model:                   \tSM-A520F"
  line.remove_prefix(1);
  const auto colon = line.find(':');
  if (colon == std::string_view::npos) return;
  const std::string key(trim(line.substr(0, colon)));
  const std::string value(trim(line.substr(colon + 1)));
  static constexpr std::array<std::string_view, 6> kKeys = {
      "Manufacturer", "Model", "Android version Release", "Version", "Date of creation", "API Android version"};
  for (auto k : kKeys) {
    if (key == k && !value.empty()) rec.metadata[to_lower(key)] = value;
  }
}

}  // namespace

Recording read_ipin_log(std::string_view text, const std::string& path) {
  reject_utf16(text, path);
  Recording rec;
  rec.format = RecordingFormat::ipin;
  rec.source_path = path;
  DiagnosticSink sink;
  SampleStream<TimedVec3> acc("ACCE", path, sink), gyr("GYRO", path, sink), mag("MAGN", path, sink);
  SampleStream<OrientationSample> ahrs("AHRS", path, sink);
  acc.reserve(text.size() / 200);
  gyr.reserve(text.size() / 100);
  mag.reserve(text.size() / 200);
  ahrs.reserve(text.size() / 200);

  LineCursor lines(text);
  std::string_view line;
  std::string problem;
  std::size_t records = 0;
  std::vector<double> ahrs_offsets;
  while (lines.next(line)) {
    if (line.empty()) continue;
    if (line.front() == '%') {
      if (lines.line_number() < 64) read_metadata_comment(line, rec);
      continue;
    }
    if (line.size() < 5 || line[4] != ';') {
      if (lines.last_line_unterminated()) {
        sink.warn(path, lines.line_number(), "truncated last line ignored");
        continue;
      }
      throw InputError(path, lines.line_number(), "not an IPIN record (expected 'TYPE;...'): '" +
                                                      std::string(line.substr(0, 40)) + "'");
    }
    const std::string_view type = line.substr(0, 4);
    FieldCursor fields(line.substr(5), ';');
    bool missing = false;
    bool ok = true;
    ++records;
    if (type == "ACCE" || type == "GYRO" || type == "MAGN") {
      std::array<double, 5> v{};
      ok = read_number_fields(fields, v, type, problem, missing);
      if (ok) {
        const TimedVec3 s{v[1], v[0], v[2], v[3], v[4]};
        (type == "ACCE" ? acc : type == "GYRO" ? gyr : mag).add(s, lines.line_number());
      }
    } else if (type == "AHRS") {
      std::array<double, 5> v{};  // AppTs, SensorTs, pitch, roll, yaw
      ok = read_number_fields(fields, v, type, problem, missing);
      if (ok) {
        // GetSensorData's YawZ grows counter-clockwise (a rotation about the device's z axis,
        // right-handed): measured on IPIN 2023 trial 22, it turns opposite to the z-gyro and to the
        // tilt-compensated compass, and its negation matches the surveyed corridor bearings.
        // The azimuth (clockwise from magnetic north) is therefore -YawZ.
        ahrs.add({v[1], wrap360(-v[4]), v[2], v[3]}, lines.line_number());
        ahrs_offsets.push_back(v[0] - v[1]);
      }
    } else if (type == "POSI") {
      std::array<double, 4> v{};  // AppTs, counter, lat, lon
      ok = read_number_fields(fields, v, type, problem, missing);
      if (ok) {
        if (v[2] < -90.0 || v[2] > 90.0 || v[3] < -180.0 || v[3] > 180.0) {
          throw InputError(path, lines.line_number(), "POSI latitude/longitude out of range");
        }
        TruthPoint p;
        p.t_s = v[0];
        p.lat_deg = v[2];
        p.lon_deg = v[3];
        std::string_view floor_field;
        double floor = 0.0;
        if (fields.next(floor_field) && parse_number(floor_field, floor) == NumberStatus::ok) {
          // A floor is a small whole number; anything else (found by fuzzing: 1.75e16 overflowed
          // the conversion to int) is not one.
          if (std::abs(floor) <= 1000.0 && floor == std::floor(floor)) {
            p.floor = static_cast<int>(floor);
          } else {
            sink.warn(path, lines.line_number(), "POSI floor '" + std::string(trim(floor_field).substr(0, 40)) +
                                                     "' is not a floor number; ignored", "posi-floor");
          }
        }
        rec.truth.push_back(p);
      }
    } else {
      --records;  // other record types (WIFI, BLE4, PRES, ...) are not used by PDR
    }
    if (!ok) {
      if (missing && lines.last_line_unterminated()) {
        sink.warn(path, lines.line_number(), "truncated last line ignored");
        continue;
      }
      throw InputError(path, lines.line_number(), problem);
    }
  }
  if (records == 0) {
    throw InputError(path, 0, text.empty() ? "file is empty" : "no ACCE/GYRO/MAGN/AHRS/POSI records found");
  }

  rec.accel = to_app_clock(acc.finish());
  rec.gyro = to_app_clock(gyr.finish());
  rec.mag = to_app_clock(mag.finish());
  rec.orientation = ahrs.finish();
  const double ahrs_offset = median_offset(ahrs_offsets);
  for (auto& o : rec.orientation) o.t_s += ahrs_offset;
  if (!rec.truth.empty()) rec.truth_frame = TruthFrame::geodetic;
  rec.warnings = sink.take();
  finish_recording(rec);
  return rec;
}

}  // namespace headway
