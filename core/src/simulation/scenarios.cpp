// SPDX-License-Identifier: GPL-3.0-or-later
// The simulator's scenarios by name (the paper's walks and the lessons') and the paper's walkers.
#include "headway/simulation/simulator.hpp"

#include <stdexcept>

namespace headway {

std::vector<std::string> paper_scenario_names() {
  return {"sessi-4th-floor", "rectangle-3rd-floor", "circle-at-corner", "b-to-c-5th-floor", "c-to-b-5th-floor"};
}

SimScenario scenario_by_name(const std::string& name) {
  SimScenario s;
  s.name = name;
  if (name == "sessi-4th-floor") {
    // Section 4: C → A → B, corridors at 125°, 90°, 0° and 270°, 314 steps, phone held level.
    s.legs = {{125.0, 80}, {90.0, 80}, {0.0, 80}, {270.0, 74}};
    s.anomalies.push_back({60.0, -30.0, 3.0, {7.0, -5.0, 3.0}});
    s.seed = 4;
  } else if (name == "rectangle-3rd-floor") {
    // Section 4.3: a rectangular corridor walked with right-angle (right) turns.
    s.legs = {{90.0, 45}, {180.0, 25}, {270.0, 45}, {0.0, 25}};
    s.seed = 3;
  } else if (name == "circle-at-corner") {
    // Figure 14: the rectangle again, turning a full circle at the second corner.
    s.legs = {{90.0, 45}, {180.0, 33, 360.0, 11}, {270.0, 45}, {0.0, 25}};
    s.seed = 14;
  } else if (name == "b-to-c-5th-floor") {
    // Section 4.3: B → C, three obvious right turns; the walker stops for 4 s before the third leg.
    s.legs = {{0.0, 40}, {90.0, 30}, {180.0, 20, 0.0, -1, 4.0}, {270.0, 40}};
    s.anomalies.push_back({10.0, 20.0, 2.0, {-5.0, 6.0, 2.0}});
    s.seed = 5;
  } else if (name == "c-to-b-5th-floor") {
    // The way back, C → B: three left turns.
    s.legs = {{90.0, 40}, {0.0, 20}, {270.0, 30}, {180.0, 40}};
    s.anomalies.push_back({-10.0, 20.0, 2.0, {-5.0, 6.0, 2.0}});
    s.seed = 6;
  } else if (name == "magnetic-clasp") {
    // For the lessons: the rectangle walked with a phone in a case with a magnetic clasp. The
    // clasp's hard iron (about 24 µT against a 33 µT horizontal field) turns the compass by up to
    // about 45°: the predictable five-term error at its worst, where GHD snaps to the wrong
    // corridor and KHD learns the error.
    s.legs = {{90.0, 45}, {180.0, 25}, {270.0, 45}, {0.0, 25}};
    s.hard_iron_ut[0] = 24.0;
    s.hard_iron_ut[1] = -14.0;
    s.seed = 7;
  } else if (name == "one-hour-loop") {
    for (int lap = 0; lap < 47; ++lap) {
      for (SimLeg leg : std::vector<SimLeg>{{90.0, 45}, {180.0, 25}, {270.0, 45}, {0.0, 25}}) s.legs.push_back(leg);
    }
    s.seed = 60;
  } else {
    throw std::invalid_argument("unknown scenario '" + name + "'");
  }
  return s;
}

std::vector<SimWalker> paper_walkers() {
  // Section 4.3: four men (two about 1.80 m, two about 1.75 m) and two women (1.62 m, 1.58 m).
  return {{"walker 1 (m, 1.80 m)", 1.80, 0.56, 0.47}, {"walker 2 (m, 1.80 m)", 1.80, 0.53, 0.44},
          {"walker 3 (m, 1.75 m)", 1.75, 0.55, 0.46}, {"walker 4 (m, 1.75 m)", 1.75, 0.52, 0.43},
          {"walker 5 (f, 1.62 m)", 1.62, 0.50, 0.42}, {"walker 6 (f, 1.58 m)", 1.58, 0.49, 0.44}};
}

SimScenario with_walker(SimScenario s, const SimWalker& w) {
  s.step_length_m = 0.41 * w.height_m;
  s.step_period_s = w.step_period_s;
  s.step_k = w.step_k;
  return s;
}

}  // namespace headway
