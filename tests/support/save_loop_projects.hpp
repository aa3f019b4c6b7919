// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The two versions of a project the crash test saves (large enough that a save takes a while).
#include <string>

#include "headway/pipeline/project.hpp"

namespace headway::test {

inline Project crash_test_project(int version) {
  Project p;
  p.recording_path = "walk.txt";
  Plan plan;
  plan.name = version == 0 ? "old" : "new";
  for (int k = 0; k < 4000; ++k) {
    Corridor c;
    c.name = "corridor " + std::to_string(k) + (version == 0 ? " (old)" : " (new)");
    c.x0_m = k;
    c.y0_m = version;
    c.x1_m = k + 10.0;
    c.y1_m = version + 0.5 * k;
    plan.corridors.push_back(c);
  }
  p.plan = plan;
  p.pdr.step_k = version == 0 ? 0.4 : 0.45;
  return p;
}

}  // namespace headway::test
