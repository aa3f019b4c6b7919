// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/plan/plan_beside.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "headway/base/angles.hpp"
#include "headway/io/text_scan.hpp"
#include "headway/plan/georeference_cal.hpp"
#include "headway/plan/plan_import.hpp"

namespace headway {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char* const kGeoJson = "geojson_map.json";
const char* const kFloorImage = "floor_image.png";
const char* const kFloorInfo = "floor_info.json";

std::string absolute_path(const fs::path& p) { return fs::absolute(p).lexically_normal().string(); }

// floor_info.json: {"map_info": {"width": W, "height": H}} in metres.
std::pair<double, double> read_floor_size(const std::string& path) {
  json j;
  try {
    j = json::parse(read_text_file(path));
  } catch (const json::parse_error& e) {
    throw InputError(path, 0, std::string("not valid JSON: ") + e.what());
  }
  const json info = j.is_object() ? j.value("map_info", json()) : json();
  if (!info.is_object() || !info.value("width", json()).is_number() || !info.value("height", json()).is_number()) {
    throw InputError(path, 0, "expected {\"map_info\": {\"width\": W, \"height\": H}} in metres");
  }
  const double w = info["width"].get<double>(), h = info["height"].get<double>();
  if (!(w > 0.0) || !(h > 0.0) || !std::isfinite(w) || !std::isfinite(h)) {
    throw InputError(path, 0, "the floor's width and height must be positive metres");
  }
  return {w, h};
}

// The first truth point in the floor's frame, as the reader moved it (planar truth).
std::pair<double, double> truth_origin_in_map(const Recording& rec) {
  const auto it = rec.metadata.find("truth_origin_in_map_m");
  if (it == rec.metadata.end()) return {0.0, 0.0};
  const std::string& v = it->second;
  const auto comma = v.find(',');
  double x = 0.0, y = 0.0;
  if (comma == std::string::npos || parse_number(std::string_view(v).substr(0, comma), x) != NumberStatus::ok ||
      parse_number(std::string_view(v).substr(comma + 1), y) != NumberStatus::ok) {
    return {0.0, 0.0};
  }
  return {x, y};
}

std::string join_directions(const std::vector<double>& d) {
  std::string s;
  for (double v : d) {
    if (!s.empty()) s += ", ";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    s += buf;
  }
  return s;
}

}  // namespace

std::optional<std::pair<int, int>> png_size(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::array<unsigned char, 24> h{};
  if (!in.read(reinterpret_cast<char*>(h.data()), static_cast<std::streamsize>(h.size()))) return std::nullopt;
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (!std::equal(kSignature, kSignature + 8, h.begin()) || h[12] != 'I' || h[13] != 'H' || h[14] != 'D' || h[15] != 'R') {
    return std::nullopt;
  }
  auto be32 = [&](std::size_t at) {
    return (static_cast<std::uint32_t>(h[at]) << 24) | (static_cast<std::uint32_t>(h[at + 1]) << 16) |
           (static_cast<std::uint32_t>(h[at + 2]) << 8) | static_cast<std::uint32_t>(h[at + 3]);
  };
  const std::uint32_t w = be32(16), hgt = be32(20);
  if (w == 0 || hgt == 0 || w > 1u << 20 || hgt > 1u << 20) return std::nullopt;
  return std::make_pair(static_cast<int>(w), static_cast<int>(hgt));
}

std::vector<double> dominant_axes_with_right_angles(const Plan& plan) {
  const auto segments = plan_segments(plan);
  const auto axes = suggest_directions(segments);
  if (axes.empty()) return {};
  // The strongest axis, refined with the axes at right angles to it (within 5°): a mean of the
  // angles modulo 90, weighted by strength.
  const double a1 = axes.front().direction_deg;
  double s = 0.0, c = 0.0;
  for (const SuggestedDirection& a : axes) {
    if (std::abs(wrap180(4.0 * (a.direction_deg - a1))) > 20.0) continue;
    s += a.strength * std::sin(deg_to_rad(4.0 * a.direction_deg));
    c += a.strength * std::cos(deg_to_rad(4.0 * a.direction_deg));
  }
  const double d = std::fmod(wrap360(rad_to_deg(std::atan2(s, c))) / 4.0, 90.0);
  std::vector<double> out;
  for (int k = 0; k < 4; ++k) out.push_back(wrap360(std::round((d + 90.0 * k) * 1e6) / 1e6));
  std::sort(out.begin(), out.end());
  return out;
}

std::string find_msilc_floor_folder(const std::string& trace_path) {
  const fs::path beside = fs::absolute(fs::path(trace_path)).parent_path();
  for (const fs::path& dir : {beside, beside.parent_path()}) {
    if (dir.empty()) continue;
    if (fs::exists(dir / kGeoJson) || fs::exists(dir / kFloorInfo)) return dir.lexically_normal().string();
  }
  return {};
}

PlanBeside msilc_floor_plan(const std::string& folder, std::pair<double, double> origin) {
  PlanBeside out;
  const fs::path dir(folder);
  const fs::path geojson = dir / kGeoJson, image = dir / kFloorImage, info = dir / kFloorInfo;
  std::optional<std::pair<double, double>> size_m;
  if (fs::exists(info)) {
    size_m = read_floor_size(info.string());
  }
  Plan p;
  p.name = dir.filename().string();
  if (fs::exists(geojson)) {
    GeoJsonPlan g = import_geojson_plan(read_text_file(geojson.string()), geojson.string());
    double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300;
    for (const PlanOutline& o : g.plan.outlines)
      for (const auto& [x, y] : o.points_m) {
        lo_x = std::min(lo_x, x);
        lo_y = std::min(lo_y, y);
        hi_x = std::max(hi_x, x);
        hi_y = std::max(hi_y, y);
      }
    if (!(hi_x > lo_x) || !(hi_y > lo_y)) throw InputError(geojson.string(), 0, "the shapes have no extent");
    if (!size_m) size_m = std::make_pair(hi_x - lo_x, hi_y - lo_y);
    // The dataset's map frame: the shapes' bounding box is the floor, from (0, 0) to (width, height).
    const double sx = size_m->first / (hi_x - lo_x), sy = size_m->second / (hi_y - lo_y);
    if (std::abs(sx - 1.0) > 0.02 || std::abs(sy - 1.0) > 0.02) {
      out.warnings.push_back({Severity::warning, geojson.string(), 0,
                              "the shapes' extent differs from " + std::string(kFloorInfo) + "'s size by more than 2%: "
                              "the outlines are stretched onto the floor"});
    }
    for (PlanOutline& o : g.plan.outlines)
      for (auto& [x, y] : o.points_m) {
        x = (x - lo_x) * sx - origin.first;
        y = (y - lo_y) * sy - origin.second;
      }
    p.outlines = std::move(g.plan.outlines);
    out.files.push_back(absolute_path(geojson));
  }
  if (fs::exists(image)) {
    const auto px = png_size(image.string());
    if (!px) {
      out.warnings.push_back({Severity::warning, image.string(), 0, "not a PNG image: the plan has no floor image"});
    } else if (!size_m) {
      out.warnings.push_back({Severity::warning, image.string(), 0,
                              std::string("no ") + kFloorInfo + " or " + kGeoJson + " gives its size: not placed"});
    } else {
      // The image spans the floor; one scale for both axes (they differ by ~0.1% on the dataset),
      // its centre on the floor's centre.
      FloorImage im;
      im.path = absolute_path(image);
      im.metres_per_pixel = 0.5 * (size_m->first / px->first + size_m->second / px->second);
      im.width_px = px->first;
      im.height_px = px->second;
      im.origin_x_px = 0.5 * px->first - (0.5 * size_m->first - origin.first) / im.metres_per_pixel;
      im.origin_y_px = 0.5 * px->second + (0.5 * size_m->second - origin.second) / im.metres_per_pixel;
      p.image = im;
      out.files.push_back(im.path);
    }
  }
  if (p.outlines.empty()) {  // an image alone gives no directions, and a plan needs some
    out.warnings.push_back({Severity::warning, absolute_path(dir), 0,
                            std::string("no ") + kGeoJson + ": no outlines, no corridor directions, no plan"});
    return out;
  }
  if (size_m && fs::exists(info)) out.files.push_back(absolute_path(info));
  p.extra_directions_deg = dominant_axes_with_right_angles(p);
  std::string what = std::to_string(p.outlines.size()) + " outlines";
  if (p.image) what += ", the floor image";
  if (!p.extra_directions_deg.empty()) what += ", corridor directions " + join_directions(p.extra_directions_deg) + "°";
  out.source = "the MS ILC floor files in " + absolute_path(dir) + " (" + what + ")";
  out.plan = std::move(p);
  return out;
}

PlanBeside find_plan_beside(const std::string& recording_path, const Recording& rec) {
  PlanBeside out;
  const fs::path rec_path = fs::absolute(fs::path(recording_path));
  const fs::path folder = rec_path.parent_path();
  // A Headway plan beside the recording comes first (the user's own).
  const fs::path plan_json = folder / "plan.json";
  if (!fs::is_directory(rec_path) && fs::exists(plan_json)) {
    try {
      Plan p = read_plan(plan_json.string());
      if (p.image && !p.image->path.empty() && fs::path(p.image->path).is_relative()) {
        p.image->path = absolute_path(folder / p.image->path);
      }
      out.plan = std::move(p);
      out.source = "the plan beside the recording, " + absolute_path(plan_json);
      out.files.push_back(absolute_path(plan_json));
      return out;
    } catch (const InputError& e) {
      out.warnings.push_back(e.diagnostic());
    }
  }
  if (rec.format == RecordingFormat::msilc) {
    const std::string floor = find_msilc_floor_folder(recording_path);
    if (!floor.empty()) {
      try {
        PlanBeside ms = msilc_floor_plan(floor, truth_origin_in_map(rec));
        ms.warnings.insert(ms.warnings.begin(), out.warnings.begin(), out.warnings.end());
        return ms;
      } catch (const InputError& e) {
        out.warnings.push_back(e.diagnostic());
      }
    }
  }
  if (rec.format == RecordingFormat::ipin && fs::is_directory(folder)) {
    std::vector<fs::path> cals;
    for (const auto& e : fs::directory_iterator(folder)) {
      if (e.path().extension() == ".cal") cals.push_back(e.path());
    }
    std::sort(cals.begin(), cals.end());
    if (!cals.empty()) {
      const fs::path& cal = cals.front();
      try {
        const std::vector<CalFloor> floors = parse_cal(read_text_file(cal.string()), cal.string());
        const std::optional<int> walk_floor = rec.truth.empty() ? std::nullopt : rec.truth.front().floor;
        std::vector<std::string> notes;
        Plan p = cal_plan(floors, walk_floor, rec, folder.string(), notes);
        char up[32];
        std::snprintf(up, sizeof up, "%.3f", p.up_azimuth_deg);
        out.source = "the IPIN georeference " + absolute_path(cal) + " (" + p.name + ": the plan's up at " + up +
                     "° from true north, its axes the corridor directions" + (p.image ? ", the floor image" : "") + ")";
        out.files.push_back(absolute_path(cal));
        if (p.image) out.files.push_back(p.image->path);
        for (const std::string& n : notes) out.warnings.push_back({Severity::warning, absolute_path(cal), 0, n});
        if (cals.size() > 1) {
          out.warnings.push_back({Severity::warning, absolute_path(folder), 0,
                                  std::to_string(cals.size()) + " .cal files here: the first, " + cal.filename().string() + ", is used"});
        }
        out.plan = std::move(p);
      } catch (const InputError& e) {
        out.warnings.push_back(e.diagnostic());
      }
    }
  }
  return out;
}

}  // namespace headway
