// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/plan/plan_import.hpp"

#include <GeographicLib/LocalCartesian.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>

#include "headway/base/angles.hpp"
#include "headway/base/diagnostics.hpp"
#include "headway/io/text_scan.hpp"
#include "headway/plan/json_fields.hpp"

namespace headway {
using nlohmann::json;

namespace {

using LonLatRing = std::vector<std::pair<double, double>>;

void collect_rings(const json& geometry, std::vector<LonLatRing>& out, const std::string& path) {
  if (!geometry.is_object()) return;
  const std::string type = json_string(geometry, "type", "", path, "geometry.");
  const json& c = geometry.contains("coordinates") ? geometry["coordinates"] : json();
  auto ring = [&](const json& pts) {
    LonLatRing r;
    for (const json& p : pts) {
      if (!p.is_array() || p.size() < 2 || !p[0].is_number() || !p[1].is_number()) {
        throw InputError(path, 0, "a " + type + " has a coordinate that is not [lon, lat]");
      }
      const double lon = p[0].get<double>(), lat = p[1].get<double>();
      if (!std::isfinite(lon) || !std::isfinite(lat) || std::abs(lat) > 90.0 || std::abs(lon) > 180.0) {
        throw InputError(path, 0, "coordinates are not longitude/latitude degrees (got " + p.dump() + ")");
      }
      r.emplace_back(lon, lat);
    }
    if (r.size() >= 2) out.push_back(std::move(r));
  };
  if (type == "LineString") ring(c);
  else if (type == "MultiLineString" || type == "Polygon") {
    for (const json& r : c) ring(r);
  } else if (type == "MultiPolygon") {
    for (const json& poly : c)
      for (const json& r : poly) ring(r);
  } else if (type == "GeometryCollection") {
    for (const json& g : geometry.value("geometries", json::array())) collect_rings(g, out, path);
  }
}

}  // namespace

GeoJsonPlan import_geojson_plan(const std::string& text, const std::string& path,
                                std::optional<std::pair<double, double>> origin) {
  reject_utf16(text, path);
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for a number too large (fuzzing)
    throw InputError(path, 0, std::string("not valid JSON: ") + e.what());
  }
  std::vector<LonLatRing> rings;
  const std::string type = json_string(j, "type", "", path);
  if (type == "FeatureCollection") {
    for (const json& f : json_field(j, "features", json::array())) collect_rings(json_field(f, "geometry", json()), rings, path);
  } else if (type == "Feature") {
    collect_rings(json_field(j, "geometry", json()), rings, path);
  } else {
    collect_rings(j, rings, path);
  }
  if (rings.empty()) throw InputError(path, 0, "no Polygon, MultiPolygon or LineString shapes in this GeoJSON");
  GeoJsonPlan out;
  if (origin) {
    out.origin_lat_deg = origin->first;
    out.origin_lon_deg = origin->second;
  } else {  // the centre of the shapes' bounding box
    double lo_lat = 90, hi_lat = -90, lo_lon = 180, hi_lon = -180;
    for (const auto& r : rings)
      for (const auto& [lon, lat] : r) {
        lo_lat = std::min(lo_lat, lat);
        hi_lat = std::max(hi_lat, lat);
        lo_lon = std::min(lo_lon, lon);
        hi_lon = std::max(hi_lon, lon);
      }
    out.origin_lat_deg = 0.5 * (lo_lat + hi_lat);
    out.origin_lon_deg = 0.5 * (lo_lon + hi_lon);
  }
  const GeographicLib::LocalCartesian enu(out.origin_lat_deg, out.origin_lon_deg, 0.0);
  for (const auto& r : rings) {
    PlanOutline o;
    for (const auto& [lon, lat] : r) {
      double e = 0, n = 0, u = 0;
      enu.Forward(lat, lon, 0.0, e, n, u);
      o.points_m.emplace_back(e, n);
    }
    out.plan.outlines.push_back(std::move(o));
  }
  return out;
}

namespace {

// Axes from a weighted 180-bin histogram of orientations (degrees, any value; taken modulo 180).
std::vector<SuggestedDirection> axes_from_histogram(const std::array<double, 180>& h, double min_strength,
                                                    const std::vector<std::pair<double, double>>& samples) {
  std::array<double, 180> smooth{};
  for (int b = 0; b < 180; ++b) {
    for (int k = -2; k <= 2; ++k) smooth[static_cast<std::size_t>(b)] += h[static_cast<std::size_t>((b + k + 180) % 180)] * (3 - std::abs(k));
  }
  const double top = *std::max_element(smooth.begin(), smooth.end());
  std::vector<SuggestedDirection> out;
  if (!(top > 0.0)) return out;
  for (int b = 0; b < 180; ++b) {
    const double v = smooth[static_cast<std::size_t>(b)];
    bool peak = v >= min_strength * top;
    for (int k = -4; k <= 4 && peak; ++k) {
      const double w = smooth[static_cast<std::size_t>((b + k + 180) % 180)];
      if (k != 0 && (w > v || (w == v && k < 0))) peak = false;  // the first of a flat top
    }
    if (!peak) continue;
    // Refine: weighted circular mean of the doubled angles within ±4° of the bin.
    double s = 0, c = 0;
    for (const auto& [angle, weight] : samples) {
      if (std::abs(angle_diff(2.0 * angle, 2.0 * (b + 0.5))) > 8.0) continue;
      s += weight * std::sin(deg_to_rad(2.0 * angle));
      c += weight * std::cos(deg_to_rad(2.0 * angle));
    }
    const double refined = std::fmod(wrap360(rad_to_deg(std::atan2(s, c))) / 2.0, 180.0);
    out.push_back({refined, v / top});
  }
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.strength > y.strength; });
  return out;
}

}  // namespace

std::vector<SuggestedDirection> suggest_directions(std::span<const std::array<double, 4>> segments, double min_strength) {
  std::array<double, 180> h{};
  std::vector<std::pair<double, double>> samples;
  for (const auto& s : segments) {
    const double dx = s[2] - s[0], dy = s[3] - s[1], len = std::hypot(dx, dy);
    if (!(len > 0.0)) continue;
    const double axis = std::fmod(wrap360(rad_to_deg(std::atan2(dx, dy))), 180.0);
    h[static_cast<std::size_t>(std::min(179.0, std::floor(axis)))] += len;
    samples.emplace_back(axis, len);
  }
  return axes_from_histogram(h, min_strength, samples);
}

std::vector<SuggestedDirection> suggest_directions_from_image(std::span<const std::uint8_t> g, int w, int hgt,
                                                              double min_strength) {
  std::array<double, 180> h{};
  std::vector<std::pair<double, double>> samples;
  auto at = [&](int x, int y) { return static_cast<double>(g[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)]); };
  double max_mag = 0.0;
  std::vector<std::array<double, 2>> grad(static_cast<std::size_t>(w) * static_cast<std::size_t>(hgt));
  for (int y = 1; y + 1 < hgt; ++y) {
    for (int x = 1; x + 1 < w; ++x) {
      const double gx = (at(x + 1, y - 1) + 2 * at(x + 1, y) + at(x + 1, y + 1)) - (at(x - 1, y - 1) + 2 * at(x - 1, y) + at(x - 1, y + 1));
      const double gy = (at(x - 1, y + 1) + 2 * at(x, y + 1) + at(x + 1, y + 1)) - (at(x - 1, y - 1) + 2 * at(x, y - 1) + at(x + 1, y - 1));
      grad[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)] = {gx, gy};
      max_mag = std::max(max_mag, std::hypot(gx, gy));
    }
  }
  for (const auto& [gx, gy] : grad) {
    const double mag = std::hypot(gx, gy);
    if (mag < 0.2 * max_mag) continue;  // only clear edges vote
    // The edge runs across the gradient; in plan terms (up = −y of the image) its azimuth is
    // that of (−gy, −gx) rotated: direction (dx, dy_up) = (gy, gx) → azimuth atan2(dx, dy_up).
    const double axis = std::fmod(wrap360(rad_to_deg(std::atan2(gy, gx))), 180.0);
    h[static_cast<std::size_t>(std::min(179.0, std::floor(axis)))] += mag;
    samples.emplace_back(axis, mag);
  }
  return axes_from_histogram(h, min_strength, samples);
}

std::vector<std::array<double, 4>> plan_segments(const Plan& plan) {
  std::vector<std::array<double, 4>> s;
  for (const PlanOutline& o : plan.outlines) {
    for (std::size_t i = 1; i < o.points_m.size(); ++i) {
      s.push_back({o.points_m[i - 1].first, o.points_m[i - 1].second, o.points_m[i].first, o.points_m[i].second});
    }
  }
  for (const Corridor& c : plan.corridors) s.push_back({c.x0_m, c.y0_m, c.x1_m, c.y1_m});
  return s;
}

}  // namespace headway
