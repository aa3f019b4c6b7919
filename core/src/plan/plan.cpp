// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/plan/plan.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "headway/base/angles.hpp"
#include "headway/base/diagnostics.hpp"
#include "headway/io/file_output.hpp"
#include "headway/io/text_scan.hpp"
#include "headway/plan/json_fields.hpp"

namespace headway {
using nlohmann::json;

double Corridor::direction_deg() const {
  // Rounded to 1e-9° so that a corridor drawn at 125° reads 125, not 125.00000000000001.
  const double d = wrap360(rad_to_deg(std::atan2(x1_m - x0_m, y1_m - y0_m)));
  return wrap360(std::round(d * 1e9) / 1e9);
}

std::vector<double> plan_directions_deg(const Plan& plan) {
  std::vector<double> d;
  for (const Corridor& c : plan.corridors) {
    d.push_back(c.direction_deg());
    if (c.both_ways) d.push_back(wrap360(c.direction_deg() + 180.0));
  }
  for (double e : plan.extra_directions_deg) d.push_back(wrap360(e));
  std::sort(d.begin(), d.end());
  std::vector<double> unique;
  for (double v : d) {
    if (unique.empty() || std::abs(angle_diff(v, unique.back())) > 1e-6) unique.push_back(v);
  }
  if (unique.size() > 1 && std::abs(angle_diff(unique.front(), unique.back())) <= 1e-6) unique.pop_back();
  return unique;
}

std::string plan_to_json(const Plan& p) {
  json j;
  j["format"] = "headway-plan";
  j["version"] = 1;
  j["name"] = p.name;
  j["up_azimuth_deg"] = p.up_azimuth_deg;
  j["corridors"] = json::array();
  for (const Corridor& c : p.corridors) {
    j["corridors"].push_back({{"name", c.name},
                              {"from_m", {c.x0_m, c.y0_m}},
                              {"to_m", {c.x1_m, c.y1_m}},
                              {"both_ways", c.both_ways},
                              {"direction_deg", c.direction_deg()}});
  }
  j["extra_directions_deg"] = p.extra_directions_deg;
  if (!p.outlines.empty()) {
    json outlines = json::array();
    for (const PlanOutline& o : p.outlines) {
      json pts = json::array();
      for (const auto& [x, y] : o.points_m) pts.push_back({std::round(x * 1000.0) / 1000.0, std::round(y * 1000.0) / 1000.0});
      outlines.push_back(pts);
    }
    j["outlines_m"] = outlines;
  }
  if (p.image) {
    j["image"] = {{"path", p.image->path},
                  {"metres_per_pixel", p.image->metres_per_pixel},
                  {"origin_px", {p.image->origin_x_px, p.image->origin_y_px}},
                  {"rotation_deg", p.image->rotation_deg}};
    if (p.image->width_px > 0 && p.image->height_px > 0) j["image"]["size_px"] = {p.image->width_px, p.image->height_px};
    if (!p.image->walls_mask.empty()) j["image"]["walls_mask"] = p.image->walls_mask;
  }
  return j.dump(2) + "\n";
}

namespace {
double finite_number(const json& v, const std::string& path, const std::string& what) {
  if (!v.is_number()) throw InputError(path, 0, what + " must be a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw InputError(path, 0, what + " must be finite");
  return d;
}
std::pair<double, double> point(const json& v, const std::string& path, const std::string& what) {
  if (!v.is_array() || v.size() != 2) throw InputError(path, 0, what + " must be [x, y]");
  return {finite_number(v[0], path, what + "[0]"), finite_number(v[1], path, what + "[1]")};
}
}  // namespace

Plan plan_from_json(const std::string& text, const std::string& path) {
  reject_utf16(text, path);
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for a number too large (fuzzing)
    throw InputError(path, 0, std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object() || json_string(j, "format", "", path) != "headway-plan") {
    throw InputError(path, 0, "not a Headway plan (\"format\": \"headway-plan\" missing)");
  }
  Plan p;
  p.name = json_string(j, "name", "", path);
  if (j.contains("up_azimuth_deg")) p.up_azimuth_deg = finite_number(j["up_azimuth_deg"], path, "up_azimuth_deg");
  if (j.contains("corridors")) {
    if (!j["corridors"].is_array()) throw InputError(path, 0, "corridors must be a list");
    for (std::size_t k = 0; k < j["corridors"].size(); ++k) {
      const json& c = j["corridors"][k];
      const std::string where = "corridors[" + std::to_string(k) + "]";
      if (!c.is_object()) throw InputError(path, 0, where + " must be an object");
      Corridor cor;
      cor.name = json_string(c, "name", "", path, where + ".");
      std::tie(cor.x0_m, cor.y0_m) = point(c.value("from_m", json()), path, where + ".from_m");
      std::tie(cor.x1_m, cor.y1_m) = point(c.value("to_m", json()), path, where + ".to_m");
      if (cor.x0_m == cor.x1_m && cor.y0_m == cor.y1_m) throw InputError(path, 0, where + " has zero length");
      cor.both_ways = json_bool(c, "both_ways", true, path, where + ".");
      p.corridors.push_back(cor);
    }
  }
  if (j.contains("outlines_m")) {
    if (!j["outlines_m"].is_array()) throw InputError(path, 0, "outlines_m must be a list of polylines");
    for (std::size_t k = 0; k < j["outlines_m"].size(); ++k) {
      PlanOutline o;
      for (const json& pt : j["outlines_m"][k]) o.points_m.push_back(point(pt, path, "outlines_m[" + std::to_string(k) + "]"));
      p.outlines.push_back(std::move(o));
    }
  }
  if (j.contains("extra_directions_deg")) {
    for (const json& d : j["extra_directions_deg"]) {
      const double v = finite_number(d, path, "extra_directions_deg");
      if (v < 0.0 || v >= 360.0) throw InputError(path, 0, "extra direction " + std::to_string(v) + " outside [0, 360)");
      p.extra_directions_deg.push_back(v);
    }
  }
  if (j.contains("image") && !j["image"].is_null()) {
    const json& im = j["image"];
    if (!im.is_object()) throw InputError(path, 0, "image must be an object");
    FloorImage f;
    f.path = json_string(im, "path", "", path, "image.");
    f.metres_per_pixel = finite_number(im.value("metres_per_pixel", json(0.05)), path, "image.metres_per_pixel");
    if (f.metres_per_pixel <= 0) throw InputError(path, 0, "image.metres_per_pixel must be positive");
    std::tie(f.origin_x_px, f.origin_y_px) = point(im.value("origin_px", json::array({0, 0})), path, "image.origin_px");
    f.rotation_deg = finite_number(im.value("rotation_deg", json(0.0)), path, "image.rotation_deg");
    if (im.contains("size_px")) {
      const auto [w, h] = point(im["size_px"], path, "image.size_px");
      if (!(w >= 1 && h >= 1 && w <= 1 << 20 && h <= 1 << 20 && w == std::floor(w) && h == std::floor(h))) {
        throw InputError(path, 0, "image.size_px must be two whole numbers of pixels, 1 to 1048576");
      }
      f.width_px = static_cast<int>(w);
      f.height_px = static_cast<int>(h);
    }
    f.walls_mask = json_string(im, "walls_mask", "", path, "image.");
    p.image = f;
  }
  if (plan_directions_deg(p).empty() && p.outlines.empty()) {
    throw InputError(path, 0, "the plan has no corridors, no directions and no outlines");
  }
  return p;
}

Plan read_plan(const std::string& path) { return plan_from_json(read_text_file(path), path); }

void write_plan(const std::string& path, const Plan& plan) { write_file_atomically(path, plan_to_json(plan)); }

}  // namespace headway
