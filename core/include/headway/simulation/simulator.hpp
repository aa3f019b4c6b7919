// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A walk simulator with known truth: a walker follows straight legs joined by turns spread over a
// few steps; a hand-held phone logs accelerometer, gyroscope, magnetometer and its own fused
// orientation. The magnetometer follows the paper's eq. 3, M_b = R(C_s M_h + C_b), so the compass
// error is the paper's "predictable" five-term error plus gait jitter and local anomalies.
// Output is an IPIN/GetSensorData logfile (POSI reference points as truth) that the ordinary
// reader loads. The same seed always gives the same bytes.
#include <cstdint>
#include <string>
#include <vector>

#include "headway/plan/plan.hpp"

namespace headway {

struct SimLeg {
  double heading_deg = 0.0;    ///< the corridor's direction, azimuth clockwise from north
  int steps = 10;              ///< steps of the leg, its turn included
  double extra_turn_deg = 0.0; ///< added to the turn into this leg: ±360 turns a full circle at the corner
  int turn_steps = -1;         ///< steps the turn into this leg is spread over; −1: the scenario's
  double pause_s = 0.0;        ///< standing still before the leg
};

struct SimAnomaly {
  double x_m = 0.0, y_m = 0.0;  ///< where, metres east/north of the start
  double radius_m = 2.0;
  double field_ut[3] = {0.0, 0.0, 0.0};  ///< added field at the centre, level frame x right, y forward, z up
};

struct SimScenario {
  std::string name = "walk";
  std::vector<SimLeg> legs;
  int turn_steps = 3;                  ///< steps a turn between legs is spread over
  double step_length_m = 0.70, step_length_sd_m = 0.03;
  double step_period_s = 0.55, step_period_sd_s = 0.02;
  double leg_offset_sd_deg = 1.0;      ///< the walker's direction on a leg deviates from the corridor by N(0, sd)
  double sway_deg = 2.0;               ///< the phone yaws with the stride (period: two steps)
  double step_k = 0.45;                ///< the walker's true K (excursion model): gait amplitude follows from the length
  double stand_start_s = 5.0, stand_end_s = 3.0;
  double rate_hz = 100.0;
  double pitch_deg = 8.0, roll_deg = -3.0, tilt_jitter_deg = 1.5;
  double gyro_bias_dps[3] = {0.3, -0.2, 0.15};
  double gyro_noise_dps = 0.5, accel_noise_mps2 = 0.08, mag_noise_ut = 0.4;
  double field_horizontal_ut = 33.0, field_down_ut = 39.0;  ///< local geomagnetic field (mid-latitude)
  double hard_iron_ut[2] = {4.0, -3.0};                     ///< C_b = (Cbx, Cby, 0)
  double soft_iron[2][3] = {{0.06, 0.03, 0.0}, {0.02, -0.05, 0.0}};  ///< a_ij of C_s (eq. 1)
  std::vector<SimAnomaly> anomalies;
  double fusion_weight = 0.02;         ///< the phone's own orientation filter (eq. 6)
  double reference_spacing_m = 10.0;   ///< reference points along legs (and at every corner)
  double origin_lat_deg = 34.2156, origin_lon_deg = 117.1425;  ///< georeference of the start
  std::uint64_t seed = 1;
};

/// One of the paper's six walkers (section 4.3): height, pace, and the walker's own Weinberg K.
struct SimWalker {
  std::string name;
  double height_m = 1.75;
  double step_period_s = 0.55;
  double step_k = 0.45;
};
std::vector<SimWalker> paper_walkers();
/// The scenario walked by a walker: step length 0.41 · height, pace and K from the walker.
SimScenario with_walker(SimScenario s, const SimWalker& w);

struct SimTruthPoint {
  double t_s = 0.0, x_m = 0.0, y_m = 0.0;
  double heading_deg = 0.0;  ///< the phone's true azimuth (the walking direction plus the stride's sway)
};

struct SimResult {
  std::string ipin_log;                   ///< the logfile text
  std::string truth_csv;                  ///< the exact path, "t_s,x_m,y_m,heading_deg" at 10 Hz
  std::vector<SimTruthPoint> trajectory;  ///< the exact path, one point per sample
  std::vector<SimTruthPoint> reference_points;
  int steps = 0;
  Plan plan;                              ///< corridors along the legs
};

SimResult simulate_walk(const SimScenario& scenario);

/// A scenario by name: the paper's (paper_scenario_names()), "magnetic-clasp" (the rectangle with
/// a strong hard-iron error, for the lessons) or "one-hour-loop" (the rectangle walked for an
/// hour, for speed measurements). Throws std::invalid_argument if unknown.
SimScenario scenario_by_name(const std::string& name);
std::vector<std::string> paper_scenario_names();

}  // namespace headway
