// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// IPIN's georeference of a building's floor images (.cal, from the competition's "GUI_mapas"):
// per floor, the image file, floor and building numbers, the image centre's latitude/longitude,
// the image's rotation from true north and its scale. Here: the building's plan from it.
#include <optional>
#include <string>
#include <vector>

#include "headway/io/recording.hpp"
#include "headway/plan/plan.hpp"

namespace headway {

struct CalFloor {
  std::string image_file;
  int floor = 0;
  int building = 0;
  double centre_lat_deg = 0.0, centre_lon_deg = 0.0;
  double rotation_deg = 0.0;       ///< the image's up (the building's axis), degrees from true north (clockwise)
  double metres_per_pixel = 0.0;
};

/// Rows of values, one column per floor, `%` lines are comments. Throws InputError (file:line).
std::vector<CalFloor> parse_cal(const std::string& text, const std::string& path);

/// The plan of `floor` (or the first floor when nullopt): the plan's up is the building's axis
/// (up_azimuth = wrap360(rotation)), its four axes the corridor directions (0, 90, 180, 270 in the
/// plan frame). When `image_folder` holds the floor's image and the recording's truth is geodetic,
/// the image is placed: its centre at the .cal's latitude/longitude relative to the recording's
/// origin, turned into the plan frame, unrotated (its up is the plan's). `notes` gets what was left out.
Plan cal_plan(const std::vector<CalFloor>& floors, std::optional<int> floor, const Recording& recording,
              const std::string& image_folder, std::vector<std::string>& notes);

}  // namespace headway
