// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The floor plan that a dataset ships beside a recording, found and placed in the recording's
// frame: a Headway plan.json; the MS ILC 2.0 floor files (geojson_map.json, floor_image.png,
// floor_info.json) beside the trace or, in the dataset's own layout SITE/FLOOR/path_data_files/ID.txt,
// in the folder above; an IPIN georeference (.cal) beside the logfile.
#include <optional>
#include <string>
#include <vector>

#include "headway/base/diagnostics.hpp"
#include "headway/io/recording.hpp"
#include "headway/plan/plan.hpp"

namespace headway {

struct PlanBeside {
  std::optional<Plan> plan;          ///< nothing usable found: empty
  std::string source;                ///< where the plan came from, one line for a warning or the status line
  std::vector<std::string> files;    ///< the files it was built from
  std::vector<Diagnostic> warnings;  ///< files found but unusable, or parts of the plan left out
};

/// The plan beside `recording_path`, in the frame of `recording` as read (its origin at the first
/// truth point; planar truth in the floor's frame, geodetic truth east/north). Image paths are
/// absolute. A plan.json comes first, then the MS ILC floor files (msilc traces), then a .cal
/// (IPIN logfiles). Broken files are warnings, never errors: the caller runs without them.
PlanBeside find_plan_beside(const std::string& recording_path, const Recording& recording);

/// The MS ILC floor folder for a trace: the trace's own folder, else the one above it, when it
/// holds geojson_map.json or floor_info.json. Empty when neither does.
std::string find_msilc_floor_folder(const std::string& trace_path);

/// The plan of an MS ILC floor folder. Its map frame (x east, y north, metres, origin at the
/// bottom-left of floor_image.png, which spans floor_info.json's width × height) is moved so that
/// `origin_in_map_m` (the trace's first waypoint) is (0, 0). The GeoJSON shapes (lon/lat) are the
/// outlines, their bounding box stretched onto the floor's width × height as the dataset does;
/// the corridor directions are the outlines' dominant axis and its right angles. Throws
/// InputError when the folder's files are malformed.
PlanBeside msilc_floor_plan(const std::string& folder, std::pair<double, double> origin_in_map_m);

/// The dominant axis of a plan's outlines and corridors (suggest_directions), its right angles
/// added: four directions in [0, 360), sorted. Empty without geometry.
std::vector<double> dominant_axes_with_right_angles(const Plan& plan);

/// Width and height in pixels of a PNG file, from its header; nullopt when it is not a PNG.
std::optional<std::pair<int, int>> png_size(const std::string& path);

}  // namespace headway
