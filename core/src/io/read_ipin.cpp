// SPDX-License-Identifier: GPL-3.0-or-later
// Reader for IPIN competition / GetSensorData logfiles: one ';'-separated record per line,
// '%' lines are comments. Used records: ACCE, GYRO, MAGN, AHRS, POSI; all others are skipped.
//
// Clock: every record carries the app timestamp (AppTs, one clock for all records, POSI
// included); sensor records also carry the sensor's own finer timestamp (SensorTs). Sensor
// samples are placed on the app clock as SensorTs + median(AppTs - SensorTs) of their stream, so
// they keep the sensor's even spacing and share the clock of the ground truth.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <cstring>

#include "headway/base/angles.hpp"
#include "headway/io/read_recording.hpp"
#include "headway/io/record_fields.hpp"
#include "headway/io/sample_stream.hpp"

namespace headway {
namespace {

double median_offset(std::vector<double>& offsets) {
  if (offsets.empty()) return 0.0;
  auto mid = offsets.begin() + static_cast<std::ptrdiff_t>(offsets.size() / 2);
  std::nth_element(offsets.begin(), mid, offsets.end());
  return *mid;
}

// A sensor stream read on its own clock (SensorTs), with AppTs − SensorTs of every sample kept
// beside it: finish() moves the samples to the app clock in place, by the median offset (which
// does not depend on the samples' order, so a reordered stream needs no reordered offsets).
template <class Sample>
struct ClockedStream {
  ClockedStream(const char* name, const std::string& path, DiagnosticSink& sink) : samples(name, path, sink) {}
  void reserve(std::size_t n) {
    samples.reserve(n);
    offsets_s.reserve(n);
  }
  void add(const Sample& s, double app_t_s, std::size_t line) {
    samples.add(s, line);
    offsets_s.push_back(app_t_s - s.t_s);
  }
  std::vector<Sample> finish() {
    std::vector<Sample> out = samples.finish();
    const double offset = median_offset(offsets_s);
    for (auto& s : out) s.t_s += offset;
    offsets_s = {};
    return out;
  }
  SampleStream<Sample> samples;
  std::vector<double> offsets_s;
};

constexpr std::uint32_t tag(const char (&t)[5]) {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(t[0])) |
         static_cast<std::uint32_t>(static_cast<unsigned char>(t[1])) << 8 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(t[2])) << 16 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(t[3])) << 24;
}
std::uint32_t tag_of(std::string_view line) {  // line.size() >= 4
  return static_cast<std::uint32_t>(static_cast<unsigned char>(line[0])) |
         static_cast<std::uint32_t>(static_cast<unsigned char>(line[1])) << 8 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(line[2])) << 16 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(line[3])) << 24;
}

// Expected records of each used type, from the mix in the first megabyte scaled to the whole text
// (with a margin): the streams are reserved once instead of growing by copies.
struct RecordCounts {
  std::size_t acce = 0, gyro = 0, magn = 0, ahrs = 0;
};
RecordCounts estimate_counts(std::string_view text) {
  const std::string_view sample = text.substr(0, std::size_t{1} << 20);
  RecordCounts c;
  for (std::size_t pos = 0; pos + 5 < sample.size();) {
    const std::string_view rest = sample.substr(pos);
    if (rest[4] == ';') {
      const std::uint32_t t = tag_of(rest);
      c.acce += t == tag("ACCE");
      c.gyro += t == tag("GYRO");
      c.magn += t == tag("MAGN");
      c.ahrs += t == tag("AHRS");
    }
    const std::size_t nl = rest.find('\n');
    if (nl == std::string_view::npos) break;
    pos += nl + 1;
  }
  const double scale = 1.05 * static_cast<double>(text.size()) / static_cast<double>(std::max<std::size_t>(sample.size(), 1));
  const auto scaled = [&](std::size_t n) { return static_cast<std::size_t>(static_cast<double>(n) * scale) + 64; };
  return {scaled(c.acce), scaled(c.gyro), scaled(c.magn), scaled(c.ahrs)};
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

// The sensor streams of a log, reserved for the records expected.
struct IpinStreams {
  IpinStreams(const std::string& path, DiagnosticSink& sink, const RecordCounts& expected)
      : acc("ACCE", path, sink), gyr("GYRO", path, sink), mag("MAGN", path, sink), ahrs("AHRS", path, sink) {
    acc.reserve(expected.acce);
    gyr.reserve(expected.gyro);
    mag.reserve(expected.magn);
    ahrs.reserve(expected.ahrs);
  }
  ClockedStream<Vec3Sample> acc, gyr, mag;
  ClockedStream<OrientationSample> ahrs;
};

// Where a record is read from, and where its problems go.
struct RecordPlace {
  const std::string& path;
  std::size_t line_number;
  DiagnosticSink& sink;
};

// POSI: AppTs, counter, lat, lon and an optional floor, into the ground truth.
bool read_posi(FieldCursor& fields, std::string_view type, const RecordPlace& at, Recording& rec,
               std::string& problem, bool& missing) {
  std::array<double, 4> v{};  // AppTs, counter, lat, lon
  if (!read_number_fields(fields, v, type, problem, missing)) return false;
  if (v[2] < -90.0 || v[2] > 90.0 || v[3] < -180.0 || v[3] > 180.0) {
    throw InputError(at.path, at.line_number, "POSI latitude/longitude out of range");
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
      at.sink.warn(at.path, at.line_number, "POSI floor '" + std::string(trim(floor_field).substr(0, 40)) +
                                                "' is not a floor number; ignored", "posi-floor");
    }
  }
  rec.truth.push_back(p);
  return true;
}

// One record ("TYPE;..."), into its stream or the truth. `used` is false for the record types PDR
// does not use (WIFI, BLE4, PRES, ...); false when a field is missing or not a number.
bool read_record(std::string_view line, const RecordPlace& at, IpinStreams& streams, Recording& rec,
                 std::string& problem, bool& missing, bool& used) {
  const std::string_view type = line.substr(0, 4);
  const std::uint32_t t = tag_of(line);
  FieldCursor fields(line.substr(5), ';');
  used = true;
  if (t == tag("ACCE") || t == tag("GYRO") || t == tag("MAGN")) {
    std::array<double, 5> v{};
    const bool ok = read_number_fields(fields, v, type, problem, missing);
    if (ok) {
      ClockedStream<Vec3Sample>& stream = t == tag("ACCE") ? streams.acc : t == tag("GYRO") ? streams.gyr : streams.mag;
      stream.add({v[1], v[2], v[3], v[4]}, v[0], at.line_number);
    }
    return ok;
  }
  if (t == tag("AHRS")) {
    std::array<double, 5> v{};  // AppTs, SensorTs, pitch, roll, yaw
    const bool ok = read_number_fields(fields, v, type, problem, missing);
    if (ok) {
      // GetSensorData's YawZ grows counter-clockwise (a rotation about the device's z axis,
      // right-handed): measured on IPIN 2023 trial 22, it turns opposite to the z-gyro and to the
      // tilt-compensated compass, and its negation matches the surveyed corridor bearings.
      // The azimuth (clockwise from magnetic north) is therefore -YawZ.
      streams.ahrs.add({v[1], wrap360(-v[4]), v[2], v[3]}, v[0], at.line_number);
    }
    return ok;
  }
  if (t == tag("POSI")) return read_posi(fields, type, at, rec, problem, missing);
  used = false;
  return true;
}

}  // namespace

Recording read_ipin_log(std::string_view text, const std::string& path, const ReadProgress& progress) {
  reject_utf16(text, path);
  Recording rec;
  rec.format = RecordingFormat::ipin;
  rec.source_path = path;
  DiagnosticSink sink;
  IpinStreams streams(path, sink, estimate_counts(text));

  LineCursor lines(text, progress);
  std::string_view line;
  std::string problem;
  std::size_t records = 0;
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
    bool missing = false, used = true;
    const bool ok = read_record(line, {path, lines.line_number(), sink}, streams, rec, problem, missing, used);
    if (used) ++records;
    if (!ok) {
      if (missing && lines.last_line_unterminated()) {
        sink.warn(path, lines.line_number(), "truncated last line ignored");
        continue;
      }
      throw InputError(path, lines.line_number(), problem);
    }
    if (used && lines.last_line_unterminated()) {
      sink.warn(path, lines.line_number(), "the last line has no line end: the file may be cut off there (read as it is)");
    }
  }
  if (records == 0) {
    throw InputError(path, 0, text.empty() ? "file is empty" : "no ACCE/GYRO/MAGN/AHRS/POSI records found");
  }

  rec.accel = streams.acc.finish();
  rec.gyro = streams.gyr.finish();
  rec.mag = streams.mag.finish();
  rec.orientation = streams.ahrs.finish();
  if (!rec.truth.empty()) rec.truth_frame = TruthFrame::geodetic;
  rec.warnings = sink.take();
  finish_recording(rec);
  return rec;
}

}  // namespace headway
