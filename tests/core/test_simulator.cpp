// SPDX-License-Identifier: GPL-3.0-or-later
// The simulator's invariants.
#include <gtest/gtest.h>

#include <cmath>

#include "headway/pipeline/analysis.hpp"
#include "headway/base/angles.hpp"
#include "headway/heading/heading_methods.hpp"
#include "headway/pdr/heading_sources.hpp"
#include "headway/pdr/pdr.hpp"
#include "headway/io/read_recording.hpp"
#include "headway/simulation/simulator.hpp"
#include "headway/metrics/walker_calibration.hpp"

using namespace headway;

TEST(Simulator, DetectedStepsEqualSimulatedSteps) {
  for (const std::string& name : paper_scenario_names()) {
    const SimResult sim = simulate_walk(scenario_by_name(name));
    const Recording rec = read_ipin_log(sim.ipin_log, name);
    const PdrResult pdr = run_pdr(rec);
    EXPECT_NEAR(static_cast<double>(pdr.steps.size()), sim.steps, 0.01 * sim.steps) << name;
  }
}

TEST(Simulator, StepLengthsFollowTheWalkersK) {
  SimScenario s = scenario_by_name("rectangle-3rd-floor");
  const SimResult sim = simulate_walk(s);
  PdrOptions own;
  own.step_k = s.step_k;  // the simulated walker's own K
  const PdrResult pdr = run_pdr(read_ipin_log(sim.ipin_log, "sim"), own);
  double detected = 0.0;
  for (const auto& st : pdr.steps) detected += st.length_m;
  double truth = 0.0;
  for (std::size_t i = 1; i < sim.trajectory.size(); ++i) {
    truth += std::hypot(sim.trajectory[i].x_m - sim.trajectory[i - 1].x_m, sim.trajectory[i].y_m - sim.trajectory[i - 1].y_m);
  }
  EXPECT_NEAR(detected, truth, 0.03 * truth);  // with the walker's own K, lengths agree
}

TEST(Simulator, SameSeedSameBytesOtherSeedOtherBytes) {
  SimScenario s = scenario_by_name("b-to-c-5th-floor");
  const SimResult a = simulate_walk(s);
  const SimResult b = simulate_walk(s);
  EXPECT_EQ(a.ipin_log, b.ipin_log);
  EXPECT_EQ(a.truth_csv, b.truth_csv);
  s.seed += 1;
  EXPECT_NE(simulate_walk(s).ipin_log, a.ipin_log);
}

TEST(Simulator, ReferencePointsLieOnTheTruePath) {
  const SimResult sim = simulate_walk(scenario_by_name("sessi-4th-floor"));
  const Recording rec = read_ipin_log(sim.ipin_log, "sim");
  ASSERT_EQ(rec.truth.size(), sim.reference_points.size());
  ASSERT_GE(rec.truth.size(), 20u);
  std::size_t j = 0;
  for (std::size_t k = 0; k < rec.truth.size(); ++k) {
    const SimTruthPoint& ref = sim.reference_points[k];
    while (j + 1 < sim.trajectory.size() && sim.trajectory[j].t_s < ref.t_s - 1e-9) ++j;
    EXPECT_NEAR(sim.trajectory[j].x_m, ref.x_m, 1e-9);
    EXPECT_NEAR(sim.trajectory[j].y_m, ref.y_m, 1e-9);
    // through the logfile: latitude/longitude back to metres
    EXPECT_NEAR(rec.truth[k].x_m, ref.x_m, 0.01);
    EXPECT_NEAR(rec.truth[k].y_m, ref.y_m, 0.01);
    EXPECT_NEAR(rec.truth[k].t_s, ref.t_s, 1e-4);
  }
}

TEST(Simulator, CompassErrorWithoutAnomaliesFitsTheFiveTermModel) {
  // The circle at a corner shows the compass every heading.
  SimScenario s = scenario_by_name("circle-at-corner");
  s.anomalies.clear();
  s.mag_noise_ut = 0.0;
  s.accel_noise_mps2 = 0.0;
  s.tilt_jitter_deg = 0.0;
  const SimResult sim = simulate_walk(s);
  const Recording rec = read_ipin_log(sim.ipin_log, "sim");
  DiagnosticSink sink;
  const ImuGrid grid = make_imu_grid(rec, PdrOptions{}, sink);
  const Attitude att = estimate_attitude(grid);
  const std::vector<double> compass = compass_heading_deg(grid, att);
  std::vector<double> xi, err;
  for (std::size_t i = 0; i < grid.t_s.size(); i += 5) {
    const auto idx = static_cast<std::size_t>(std::llround(grid.t_s[i] * s.rate_hz));
    if (idx >= sim.trajectory.size()) break;
    xi.push_back(compass[i]);
    err.push_back(angle_diff(sim.trajectory[idx].heading_deg, compass[i]));
  }
  const HeadingErrorCoefficients fit = fit_least_squares(xi, err);
  double raw_sq = 0.0, res_sq = 0.0;
  for (std::size_t k = 0; k < xi.size(); ++k) {
    raw_sq += err[k] * err[k];
    const double res = err[k] - heading_correction_deg(fit, xi[k]);
    res_sq += res * res;
  }
  const double raw_rms = std::sqrt(raw_sq / static_cast<double>(xi.size()));
  const double res_rms = std::sqrt(res_sq / static_cast<double>(xi.size()));
  EXPECT_GT(raw_rms, 3.0);   // the compass is wrong by degrees (hard and soft iron, tilt)
  EXPECT_LT(res_rms, 1.0);   // and the five-term model explains it
  EXPECT_LT(res_rms, 0.15 * raw_rms);
}

TEST(Simulator, UTurnCircleAndStopsAtOtherRates) {
  SimScenario s;
  s.name = "u-turn";
  s.legs = {{90.0, 20}, {270.0, 20, 0.0, 4, 6.0}, {0.0, 20, -360.0, 10}};  // U-turn, stop 6 s, left circle
  s.rate_hz = 50.0;
  s.leg_offset_sd_deg = 0.0;  // the U-turn is then exactly +180° (wrap180 keeps +180)
  const SimResult sim = simulate_walk(s);
  const PdrResult pdr = run_pdr(read_ipin_log(sim.ipin_log, "u"));
  EXPECT_NEAR(static_cast<double>(pdr.steps.size()), sim.steps, 0.01 * sim.steps + 0.5);
  // No step is detected during the stop: the longest gap between steps is about the pause.
  double longest = 0.0;
  for (std::size_t i = 1; i < pdr.steps.size(); ++i) longest = std::max(longest, pdr.steps[i].t_start_s - pdr.steps[i - 1].t_s);
  EXPECT_NEAR(longest, 6.0, 0.6);
  // The turns show in the accumulated gyro: +180° (the U-turn), then +90° − 360° (a right angle
  // turned the long way round, with a full circle): −90° in all, give or take the gyro bias.
  double turn = 0.0;
  for (const auto& st : pdr.steps) turn += st.gyro_z_sum_deg;
  EXPECT_NEAR(turn, 180.0 + 90.0 - 360.0, 15.0);
}

TEST(Analysis, ReanalyseReusesThePdrAndMatchesAFullAnalysis) {
  const SimResult sim = simulate_walk(scenario_by_name("rectangle-3rd-floor"));
  AnalysisOptions o;
  o.plan = sim.plan;
  const Analysis first = analyse(read_ipin_log(sim.ipin_log, "r"), o);
  AnalysisOptions edited = o;
  edited.plan->corridors[1].x1_m += 3.0;  // a corridor edit
  edited.methods.gate_deg = 25.0;         // and a method option
  ASSERT_TRUE(same_pdr_inputs(o, edited));
  const Analysis re = reanalyse(first, edited);
  const Analysis full = analyse(read_ipin_log(sim.ipin_log, "r"), edited);
  EXPECT_EQ(re.pdr_data.get(), first.pdr_data.get());  // shared, not recomputed
  EXPECT_EQ(re.directions_deg, full.directions_deg);
  EXPECT_EQ(re.khd.heading_deg, full.khd.heading_deg);
  EXPECT_EQ(re.ghd.position_errors_m, full.ghd.position_errors_m);
  AnalysisOptions other_k = o;
  other_k.pdr.step_k = 0.5;
  EXPECT_FALSE(same_pdr_inputs(o, other_k));
}

TEST(WalkerCalibration, RecoversTheWalkersKAndAHeadingOffset) {
  SimScenario s = with_walker(scenario_by_name("rectangle-3rd-floor"), paper_walkers()[4]);  // K 0.42
  s.hard_iron_ut[0] = s.hard_iron_ut[1] = 0.0;
  for (auto& row : s.soft_iron)
    for (double& v : row) v = 0.0;
  s.pitch_deg = s.roll_deg = 0.0;
  const Recording rec = read_ipin_log(simulate_walk(s).ipin_log, "w");
  const WalkerProfile p = calibrate_walker(rec);
  EXPECT_NEAR(p.step_k, 0.42, 0.02);
  EXPECT_NEAR(p.heading_offset_deg, 0.0, 1.5);
  PdrOptions turned;
  turned.declination_deg = 10.0;  // every heading 10° off: calibration takes it back
  EXPECT_NEAR(calibrate_walker(rec, turned).heading_offset_deg, -10.0, 1.5);
  const WalkerProfile q = profile_from_json(profile_to_json(p), "p.json");
  EXPECT_DOUBLE_EQ(q.step_k, p.step_k);
  EXPECT_DOUBLE_EQ(apply_profile(turned, q).declination_deg, 10.0 + p.heading_offset_deg);
  EXPECT_THROW(profile_from_json(R"({"format":"headway-walker","step_k":-1})", "bad.json"), InputError);
}
