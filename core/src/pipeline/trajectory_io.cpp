// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/pipeline/trajectory_io.hpp"

#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "headway/base/angles.hpp"

namespace headway {
namespace {

std::string pose_line(double t, double x, double y, double azimuth_deg) {
  const double yaw = deg_to_rad(90.0 - azimuth_deg);
  char b[200];
  std::snprintf(b, sizeof b, "%.6f %.4f %.4f 0 0 0 %.9f %.9f\n", t, x, y, std::sin(0.5 * yaw), std::cos(0.5 * yaw));
  return b;
}

}  // namespace

std::string tum_trajectory(const Analysis& a, const MethodResult& m) {
  std::string out = "# timestamp tx ty tz qx qy qz qw (Headway; metres, x east or plan right)\n";
  const double h0 = m.heading_deg.empty() ? 0.0 : m.heading_deg.front();
  out += pose_line(a.pdr().start_time_s, a.pdr().start_x_m, a.pdr().start_y_m, h0);
  for (std::size_t i = 0; i < a.pdr().steps.size(); ++i) {
    if (!a.pdr().steps[i].integrated) continue;
    out += pose_line(a.pdr().steps[i].t_s, m.track.x_m[i], m.track.y_m[i], m.heading_deg[i]);
  }
  return out;
}

std::string tum_truth(const Analysis& a) {
  std::string out = "# timestamp tx ty tz qx qy qz qw (Headway ground truth; orientation unknown)\n";
  char b[160];
  for (const TruthPoint& p : a.recording().truth) {
    std::snprintf(b, sizeof b, "%.6f %.4f %.4f 0 0 0 0 1\n", p.t_s, p.x_m, p.y_m);
    out += b;
  }
  return out;
}

std::string trajectories_geojson(const Analysis& a) {
  using nlohmann::json;
  const bool geo = a.recording().origin_lat_deg.has_value();
  std::optional<GeographicLib::LocalCartesian> enu;
  if (geo) enu.emplace(*a.recording().origin_lat_deg, *a.recording().origin_lon_deg, 0.0);
  // Plan frame back to east/north: rotate by −up_azimuth (the inverse of move_to_plan_frame).
  const double c = std::cos(deg_to_rad(a.up_azimuth_deg)), s = std::sin(deg_to_rad(a.up_azimuth_deg));
  auto coord = [&](double x, double y) {
    if (!geo) return json::array({x, y});
    const double e = x * c + y * s, n = -x * s + y * c;
    double lat = 0, lon = 0, h = 0;
    enu->Reverse(e, n, 0.0, lat, lon, h);
    return json::array({std::round(lon * 1e9) / 1e9, std::round(lat * 1e9) / 1e9});
  };
  json features = json::array();
  auto line = [&](const std::string& name, const json& coords) {
    features.push_back({{"type", "Feature"},
                        {"properties", {{"method", name}}},
                        {"geometry", {{"type", "LineString"}, {"coordinates", coords}}}});
  };
  auto track_coords = [&](const Track& tr) {
    json cs = json::array({coord(a.pdr().start_x_m, a.pdr().start_y_m)});
    for (std::size_t i = 0; i < a.pdr().steps.size(); ++i) {
      if (a.pdr().steps[i].integrated) cs.push_back(coord(tr.x_m[i], tr.y_m[i]));
    }
    return cs;
  };
  if (a.methods) {
    for (Method m : a.methods_run()) line(to_string(m), track_coords(a.result(m).track));
  } else {
    line("raw", track_coords(a.raw_track));
  }
  if (!a.recording().truth.empty()) {
    json cs = json::array();
    for (const TruthPoint& p : a.recording().truth) cs.push_back(coord(p.x_m, p.y_m));
    line("truth", cs);
  }
  json fc = {{"type", "FeatureCollection"}, {"features", features}};
  if (!geo) fc["properties"] = {{"coordinates", "plan metres (x right, y up); the recording is not georeferenced"}};
  return fc.dump(1) + "\n";
}

}  // namespace headway
