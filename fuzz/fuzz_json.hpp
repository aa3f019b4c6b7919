// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the JSON parsers' fuzz targets (project, plan, GeoJSON floor) do with one input.
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "headway/pipeline/project.hpp"
#include "headway/plan/plan.hpp"
#include "headway/plan/plan_import.hpp"

namespace headway::fuzz {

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

}  // namespace headway::fuzz
