// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the recording readers' fuzz targets do with one input (light: no Eigen, no JSON), shared
// by the libFuzzer executables and the regression test (tests/core/test_fuzz_regressions.cpp).
#include <algorithm>
#include <string>
#include <string_view>

#include <cmath>

#include "fuzz_support.hpp"
#include "headway/io/heading_steps_csv.hpp"
#include "headway/evaluation/brought_trajectory.hpp"
#include "headway/evaluation/walk_manifest.hpp"
#include "headway/io/read_recording.hpp"

namespace headway::fuzz {

inline void ipin_log(std::string_view in) { read_ipin_log(in, "fuzz.txt"); }
inline void msilc_trace(std::string_view in) { read_msilc_trace(in, "fuzz.txt"); }
inline void headway_csv(std::string_view in) { read_plain_csv(in, "fuzz.csv"); }
inline void heading_steps_csv(std::string_view in) { read_heading_steps_csv(in, "steps.csv"); }

inline void phyphox_folder(std::string_view in) {
  static ScratchFolder folder;
  folder.clear();
  write_folder_parts(folder, in, {"Accelerometer.csv", "Gyroscope.csv", "Magnetometer.csv"});
  read_phyphox_folder(folder.path().string());
}

/// Both ways of giving Sensor Logger's acceleration are reachable: TotalAcceleration.csv, or
/// Accelerometer.csv with Gravity.csv.
inline void sensor_logger_folder(std::string_view in) {
  static ScratchFolder folder;
  folder.clear();
  write_folder_parts(folder, in, {"TotalAcceleration.csv", "Gyroscope.csv", "Magnetometer.csv", "Orientation.csv",
                                  "Accelerometer.csv", "Gravity.csv"});
  read_sensor_logger_folder(folder.path().string());
}

/// A walk-set manifest: what it accepted has a recording and a unique name on every row.
inline void walk_manifest(std::string_view in) {
  const std::vector<WalkEntry> walks = parse_walk_manifest(in, "/fuzz/walks.csv");
  std::vector<std::string> names;
  for (const WalkEntry& w : walks) {
    if (w.recording.empty()) throw FuzzFinding("a manifest row accepted without a recording");
    if (w.name.empty()) throw FuzzFinding("a manifest row accepted without a name");
    names.push_back(w.name);
  }
  std::sort(names.begin(), names.end());
  if (std::adjacent_find(names.begin(), names.end()) != names.end()) throw FuzzFinding("two walks of a manifest share a name");
}

/// A trajectory brought from outside (TUM or CSV): what it accepted has finite poses whose times increase.
inline void brought_trajectory(std::string_view in) {
  const TimedTrack t = parse_brought_track(in, "/fuzz/mine.tum");
  if (t.t_s.empty() || t.x_m.size() != t.t_s.size() || t.y_m.size() != t.t_s.size()) throw FuzzFinding("a trajectory accepted without poses");
  for (std::size_t i = 0; i < t.t_s.size(); ++i) {
    if (!std::isfinite(t.t_s[i]) || !std::isfinite(t.x_m[i]) || !std::isfinite(t.y_m[i])) throw FuzzFinding("a pose accepted with a value not finite");
    if (i > 0 && !(t.t_s[i] > t.t_s[i - 1])) throw FuzzFinding("a trajectory accepted whose time does not increase");
  }
}

inline void format_detector(std::string_view in) {
  static ScratchFolder folder;
  const std::string path = folder.write("recording", in);
  detect_recording_format(path);
  read_recording(path);
}

}  // namespace headway::fuzz
