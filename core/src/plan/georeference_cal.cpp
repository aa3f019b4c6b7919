// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/plan/georeference_cal.hpp"

#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "headway/base/angles.hpp"
#include "headway/base/diagnostics.hpp"
#include "headway/io/text_scan.hpp"
#include "headway/plan/plan_beside.hpp"

namespace headway {
namespace fs = std::filesystem;

std::vector<CalFloor> parse_cal(const std::string& text, const std::string& path) {
  // Seven rows after the comments: image files, floors, buildings, centre latitude, centre
  // longitude, rotation, scale; one column per floor.
  std::vector<std::vector<std::string>> rows;
  std::vector<std::size_t> row_lines;
  LineCursor lines(text);
  std::string_view line;
  while (rows.size() < 7 && lines.next(line)) {
    const std::string_view t = trim(line);
    if (t.empty() || t.front() == '%') continue;
    std::istringstream words{std::string(t)};
    std::vector<std::string> row;
    for (std::string w; words >> w;) row.push_back(w);
    rows.push_back(std::move(row));
    row_lines.push_back(lines.line_number());
  }
  if (rows.size() < 7) {
    throw InputError(path, 0, "a .cal georeference needs 7 rows (images, floors, buildings, latitude, longitude, "
                              "rotation, scale); found " + std::to_string(rows.size()));
  }
  const std::size_t n = rows[0].size();
  static const char* const kRow[] = {"image file", "floor", "building", "latitude", "longitude", "rotation", "scale"};
  std::vector<CalFloor> floors(n);
  for (std::size_t r = 1; r < 7; ++r) {
    if (rows[r].size() != n) {
      throw InputError(path, row_lines[r], std::string("the ") + kRow[r] + " row has " + std::to_string(rows[r].size()) +
                                               " values for " + std::to_string(n) + " floor images");
    }
    for (std::size_t k = 0; k < n; ++k) {
      double v = 0.0;
      const NumberStatus s = parse_number(rows[r][k], v);
      if (s != NumberStatus::ok) {
        throw InputError(path, row_lines[r], std::string(kRow[r]) + ": " + describe_number_problem(s, rows[r][k]));
      }
      CalFloor& f = floors[k];
      switch (r) {
        case 1: f.floor = static_cast<int>(std::lround(v)); break;
        case 2: f.building = static_cast<int>(std::lround(v)); break;
        case 3: f.centre_lat_deg = v; break;
        case 4: f.centre_lon_deg = v; break;
        case 5: f.rotation_deg = v; break;
        default: f.metres_per_pixel = v; break;
      }
      if ((r == 3 && std::abs(v) > 90.0) || (r == 4 && std::abs(v) > 180.0)) {
        throw InputError(path, row_lines[r], std::string(kRow[r]) + " " + rows[r][k] + " is not in degrees");
      }
      if (r == 6 && !(v > 0.0)) throw InputError(path, row_lines[r], "the scale must be positive metres per pixel");
    }
  }
  for (std::size_t k = 0; k < n; ++k) floors[k].image_file = rows[0][k];
  if (floors.empty()) throw InputError(path, row_lines[0], "no floor images listed");
  return floors;
}

Plan cal_plan(const std::vector<CalFloor>& floors, std::optional<int> floor, const Recording& rec,
              const std::string& image_folder, std::vector<std::string>& notes) {
  const CalFloor* f = &floors.front();
  if (floor) {
    f = nullptr;
    for (const CalFloor& c : floors) {
      if (c.floor == *floor) f = &c;
    }
    if (!f) {
      f = &floors.front();
      notes.push_back("the .cal lists no image for floor " + std::to_string(*floor) + ": its first floor's rotation is used");
    }
  }
  Plan p;
  p.name = "building " + std::to_string(f->building) + ", floor " + std::to_string(f->floor);
  p.up_azimuth_deg = wrap360(f->rotation_deg);
  p.extra_directions_deg = {0.0, 90.0, 180.0, 270.0};  // the building's axes, in its own frame
  const fs::path image = fs::path(image_folder) / f->image_file;
  if (!fs::exists(image)) {
    notes.push_back("its floor image " + f->image_file + " is not there");
    return p;
  }
  const auto size = png_size(image.string());
  if (!size) {
    notes.push_back(image.string() + " is not a PNG image: not placed");
    return p;
  }
  if (rec.truth_frame != TruthFrame::geodetic || !rec.origin_lat_deg || !rec.origin_lon_deg) {
    notes.push_back("the recording has no latitude/longitude truth to place the floor image by");
    return p;
  }
  // The image centre in east/north metres about the recording's origin, then in the plan frame
  // (the same rotation as move_to_plan_frame applies to the truth).
  const GeographicLib::LocalCartesian enu(*rec.origin_lat_deg, *rec.origin_lon_deg, 0.0);
  double e = 0.0, n = 0.0, u = 0.0;
  enu.Forward(f->centre_lat_deg, f->centre_lon_deg, 0.0, e, n, u);
  const double c = std::cos(deg_to_rad(p.up_azimuth_deg)), s = std::sin(deg_to_rad(p.up_azimuth_deg));
  const double x = e * c - n * s, y = e * s + n * c;
  FloorImage im;
  im.path = fs::absolute(image).lexically_normal().string();
  im.metres_per_pixel = f->metres_per_pixel;
  im.origin_x_px = 0.5 * size->first - x / f->metres_per_pixel;
  im.origin_y_px = 0.5 * size->second + y / f->metres_per_pixel;
  im.rotation_deg = 0.0;
  im.width_px = size->first;
  im.height_px = size->second;
  p.image = im;
  return p;
}

}  // namespace headway
