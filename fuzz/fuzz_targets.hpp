#pragma once
// What each fuzz target does with one input. Shared by the libFuzzer executables (fuzz_*.cpp) and
// the regression test that replays every finding (tests/core/test_fuzz_regressions.cpp).
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "headway/io/heading_steps_csv.hpp"
#include "headway/io/read_recording.hpp"
#include "headway/pipeline/project.hpp"
#include "headway/plan/plan.hpp"
#include "headway/plan/plan_import.hpp"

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

/// A project Headway accepted must write back and read again to the same text.
inline void project(std::string_view in) {
  const Project p = project_from_json(std::string(in), "fuzz.headway");
  const std::string once = project_to_json(p);
  if (project_to_json(project_from_json(once, "rewritten.headway")) != once) {
    throw FuzzFinding("a project written back reads differently");
  }
}

/// A plan Headway accepted must write back and read again to the same text.
inline void plan(std::string_view in) {
  const Plan p = plan_from_json(std::string(in), "fuzz.json");
  plan_directions_deg(p);
  const std::string once = plan_to_json(p);
  if (plan_to_json(plan_from_json(once, "rewritten.json")) != once) throw FuzzFinding("a plan written back reads differently");
}

inline void geojson_floor(std::string_view in) {
  const GeoJsonPlan g = import_geojson_plan(std::string(in), "fuzz.geojson");
  const auto segments = plan_segments(g.plan);
  suggest_directions(segments);
}

inline void format_detector(std::string_view in) {
  static ScratchFolder folder;
  const std::string path = folder.write("recording", in);
  detect_recording_format(path);
  read_recording(path);
}

}  // namespace headway::fuzz
