// SPDX-License-Identifier: GPL-3.0-or-later
// Reader for Microsoft Indoor Location Competition 2.0 traces: tab-separated
// `unix_ms TYPE values...`, '#' lines hold metadata. Used: TYPE_ACCELEROMETER, TYPE_GYROSCOPE,
// TYPE_MAGNETIC_FIELD, TYPE_ROTATION_VECTOR (x y z [accuracy]; w recovered from the unit norm)
// and TYPE_WAYPOINT (x_m y_m in the floor plan's metric frame). Time: unix ms / 1000.
#include <array>
#include <cmath>

#include "headway/io/orientation_math.hpp"
#include "headway/io/read_recording.hpp"
#include "headway/io/record_fields.hpp"
#include "headway/io/sample_stream.hpp"

namespace headway {
namespace {

void read_header_metadata(std::string_view line, Recording& rec) {
  FieldCursor fields(line.substr(1), '\t');
  std::string_view f;
  while (fields.next(f)) {
    f = trim(f);
    const auto colon = f.find(':');
    if (colon == std::string_view::npos) continue;
    const std::string key = to_lower(f.substr(0, colon));
    if (key == "brand" || key == "model" || key == "sitename" || key == "floorname" || key == "siteid" ||
        key == "starttime" || key == "androidname") {
      rec.metadata[key] = std::string(trim(f.substr(colon + 1)));
    }
  }
}

// The sensor streams of a trace.
struct MsilcStreams {
  MsilcStreams(const std::string& path, DiagnosticSink& sink)
      : acc("TYPE_ACCELEROMETER", path, sink), gyr("TYPE_GYROSCOPE", path, sink),
        mag("TYPE_MAGNETIC_FIELD", path, sink), rot("TYPE_ROTATION_VECTOR", path, sink) {}
  SampleStream<Vec3Sample> acc, gyr, mag;
  SampleStream<OrientationSample> rot;
};

// The record types read: a waypoint has two values, the sensors three.
enum class MsilcRecord { vec3, rotation, waypoint, unused };

MsilcRecord record_kind(std::string_view type) {
  if (type == "TYPE_ACCELEROMETER" || type == "TYPE_GYROSCOPE" || type == "TYPE_MAGNETIC_FIELD") return MsilcRecord::vec3;
  if (type == "TYPE_ROTATION_VECTOR") return MsilcRecord::rotation;
  if (type == "TYPE_WAYPOINT") return MsilcRecord::waypoint;
  return MsilcRecord::unused;
}

double record_time_s(std::string_view ts_field, const std::string& path, std::size_t line_number) {
  double t_ms = 0.0;
  const NumberStatus ts_status = parse_number(ts_field, t_ms);
  if (ts_status != NumberStatus::ok) {
    throw InputError(path, line_number, "timestamp: " + describe_number_problem(ts_status, ts_field));
  }
  return t_ms / 1000.0;
}

// One record's values into its stream, or a waypoint into the truth.
void add_record(MsilcRecord kind, std::string_view type, double t_s, const std::array<double, 3>& v,
                MsilcStreams& streams, Recording& rec, const std::string& path, std::size_t line_number) {
  if (kind == MsilcRecord::vec3) {
    const Vec3Sample s{t_s, v[0], v[1], v[2]};
    (type == "TYPE_ACCELEROMETER" ? streams.acc : type == "TYPE_GYROSCOPE" ? streams.gyr : streams.mag)
        .add(s, line_number);
  } else if (kind == MsilcRecord::rotation) {
    const double n2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    if (n2 > 1.0 + 1e-3) {
      throw InputError(path, line_number, "TYPE_ROTATION_VECTOR is not a unit quaternion part (norm " +
                                              std::to_string(std::sqrt(n2)) + " > 1)");
    }
    const double w = std::sqrt(std::max(0.0, 1.0 - n2));
    streams.rot.add(orientation_from_quaternion(t_s, w, v[0], v[1], v[2]), line_number);
  } else {
    TruthPoint p;
    p.t_s = t_s;
    p.x_m = v[0];
    p.y_m = v[1];
    rec.truth.push_back(p);
  }
}

}  // namespace

Recording read_msilc_trace(std::string_view text, const std::string& path, const ReadProgress& progress) {
  reject_utf16(text, path);
  Recording rec;
  rec.format = RecordingFormat::msilc;
  rec.source_path = path;
  DiagnosticSink sink;
  MsilcStreams streams(path, sink);

  LineCursor lines(text, progress);
  std::string_view line;
  std::string problem;
  std::size_t records = 0;
  while (lines.next(line)) {
    if (line.empty()) continue;
    if (line.front() == '#') {
      read_header_metadata(line, rec);
      continue;
    }
    FieldCursor fields(line, '\t');
    std::string_view ts_field, type;
    if (!fields.next(ts_field) || !fields.next(type)) {
      if (lines.last_line_unterminated()) {
        sink.warn(path, lines.line_number(), "truncated last line ignored");
        continue;
      }
      throw InputError(path, lines.line_number(), "expected 'unix_ms<TAB>TYPE<TAB>values'");
    }
    if (!type.starts_with("TYPE_")) {
      throw InputError(path, lines.line_number(), "not a trace record: '" + std::string(line.substr(0, 40)) + "'");
    }
    const MsilcRecord kind = record_kind(type);
    if (kind == MsilcRecord::unused) continue;
    ++records;
    const double t_s = record_time_s(ts_field, path, lines.line_number());
    std::array<double, 3> v{};
    bool missing = false;
    const std::span<double> wanted =
        kind == MsilcRecord::waypoint ? std::span<double>(v.data(), 2) : std::span<double>(v);
    if (!read_number_fields(fields, wanted, type, problem, missing)) {
      if (missing && lines.last_line_unterminated()) {
        sink.warn(path, lines.line_number(), "truncated last line ignored");
        continue;
      }
      throw InputError(path, lines.line_number(), problem);
    }
    add_record(kind, type, t_s, v, streams, rec, path, lines.line_number());
    if (lines.last_line_unterminated()) {
      sink.warn(path, lines.line_number(), "the last line has no line end: the file may be cut off there (read as it is)");
    }
  }
  if (records == 0) {
    throw InputError(path, 0, text.empty() ? "file is empty" : "no sensor or waypoint records found");
  }
  rec.accel = streams.acc.finish();
  rec.gyro = streams.gyr.finish();
  rec.mag = streams.mag.finish();
  rec.orientation = streams.rot.finish();
  if (!rec.truth.empty()) rec.truth_frame = TruthFrame::planar_map;
  rec.warnings = sink.take();
  finish_recording(rec);
  return rec;
}

}  // namespace headway
