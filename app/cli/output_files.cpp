// SPDX-License-Identifier: GPL-3.0-or-later
#include "output_files.hpp"

#include "headway/pdr/signal.hpp"

namespace headway::cli {

namespace {
nlohmann::json describe_stream(std::span<const Vec3Sample> s) {
  const double dt = median_interval_s(s);
  return {{"samples", s.size()}, {"rate_hz", dt > 0 ? 1.0 / dt : 0.0},
          {"t_first_s", s.empty() ? 0.0 : s.front().t_s}, {"t_last_s", s.empty() ? 0.0 : s.back().t_s}};
}
const char* frame_name(TruthFrame f) {
  switch (f) {
    case TruthFrame::none: return "none";
    case TruthFrame::geodetic: return "geodetic (x east, y north, metres from the first truth point)";
    case TruthFrame::planar_map: return "planar map (x right, y up, metres from the first truth point)";
  }
  return "unknown";
}
}  // namespace

nlohmann::json describe_recording(const Recording& rec) {
  nlohmann::json j;
  j["path"] = rec.source_path;
  j["format"] = to_string(rec.format);
  j["accelerometer"] = describe_stream(rec.accel);
  j["gyroscope"] = describe_stream(rec.gyro);
  j["magnetometer"] = describe_stream(rec.mag);
  j["orientation_samples"] = rec.orientation.size();
  j["truth_points"] = rec.truth.size();
  j["truth_frame"] = frame_name(rec.truth_frame);
  if (rec.origin_lat_deg) j["truth_origin"] = {{"lat_deg", *rec.origin_lat_deg}, {"lon_deg", *rec.origin_lon_deg}};
  j["metadata"] = rec.metadata;
  return j;
}

nlohmann::json describe_pdr(const PdrResult& pdr) {
  double distance = 0.0;
  std::size_t integrated = 0, not_strides = 0, hurried = 0;
  for (const Step& s : pdr.steps) {
    if (!s.integrated) continue;
    distance += s.length_m;
    ++integrated;
    not_strides += s.stride() ? 0 : 1;
    hurried += s.hurried ? 1 : 0;
  }
  return {{"heading_source", to_string(pdr.heading_source)},
          {"imu_grid_rate_hz", pdr.series.rate_hz},
          {"steps", pdr.steps.size()},
          {"steps_after_start", integrated},
          {"steps_not_strides", not_strides},
          {"least_stride_amplitude_mps2", pdr.least_stride_amplitude_mps2},
          {"stride_ramp_mps2", pdr.stride_ramp_mps2},
          {"steps_hurried", hurried},
          {"least_stride_period_s", pdr.least_stride_period_s},
          {"distance_m", distance},
          {"start", {{"x_m", pdr.start_x_m}, {"y_m", pdr.start_y_m}, {"t_s", pdr.start_time_s}}}};
}

nlohmann::json describe_warnings(const Recording& rec, const PdrResult& pdr) {
  nlohmann::json w = nlohmann::json::array();
  for (const auto& d : rec.warnings) w.push_back(d.to_string());
  for (const auto& d : pdr.warnings) w.push_back(d.to_string());
  return w;
}

}  // namespace headway::cli
