// SPDX-License-Identifier: GPL-3.0-or-later
// MPF as a method of the analysis: where it runs (a plan with walls), what it gives, and that it
// changes nothing else. The filter itself is tested in test_map_matching.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "headway/io/read_recording.hpp"
#include "headway/pipeline/analysis.hpp"
#include "headway/pipeline/project.hpp"
#include "headway/plan/plan_beside.hpp"
#include "headway/simulation/simulator.hpp"
#include "test_support.hpp"

using namespace headway;

namespace {

const char* kTrace = "/msilc2020-site1-f1/5dda0214c5b77e0006b17406.txt";

struct MsWalk {
  Recording recording;
  Plan plan;
};

MsWalk ms_walk(const std::string& data) {
  MsWalk w{read_recording(data + kTrace), {}};
  const PlanBeside found = find_plan_beside(data + kTrace, w.recording);
  if (found.plan) w.plan = *found.plan;
  return w;
}

}  // namespace

TEST(MpfAnalysis, APlanWithoutWallsGivesNoMpfAndAWarning) {
  const SimResult sim = simulate_walk(scenario_by_name("rectangle-3rd-floor"));
  AnalysisOptions o;
  o.plan = sim.plan;  // corridors, no outlines
  const Analysis a = analyse(read_ipin_log(sim.ipin_log, "walk.txt"), o);
  ASSERT_TRUE(a.methods);
  EXPECT_FALSE(a.has(Method::mpf));
  EXPECT_TRUE(a.has(Method::rkhd));
  EXPECT_FALSE(a.map_matching);
  EXPECT_TRUE(a.mpf.heading_deg.empty());
  ASSERT_EQ(a.warnings.size(), 1u);
  EXPECT_NE(a.warnings[0].message.find("no walls"), std::string::npos) << a.warnings[0].message;
  EXPECT_EQ(a.methods_run().size(), kMethodCount - 1);
}

TEST(MpfAnalysis, OffOrWithoutAPlanItIsSilent) {
  const SimResult sim = simulate_walk(scenario_by_name("rectangle-3rd-floor"));
  AnalysisOptions o;
  o.plan = sim.plan;
  o.mpf.enabled = false;
  const Analysis off = analyse(read_ipin_log(sim.ipin_log, "walk.txt"), o);
  EXPECT_FALSE(off.has(Method::mpf));
  EXPECT_TRUE(off.warnings.empty());
  AnalysisOptions d;
  d.directions_deg = plan_directions_deg(sim.plan);
  const Analysis bare = analyse(read_ipin_log(sim.ipin_log, "walk.txt"), d);
  EXPECT_FALSE(bare.has(Method::mpf));
  EXPECT_TRUE(bare.warnings.empty());
}

TEST(MpfAnalysis, OnAnMsFloorItRunsInsideTheWallsAndChangesNoOtherMethod) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  const MsWalk w = ms_walk(data);
  ASSERT_FALSE(w.plan.outlines.empty());
  AnalysisOptions with_walls;
  with_walls.plan = w.plan;
  const Analysis a = analyse(w.recording, with_walls);
  ASSERT_TRUE(a.has(Method::mpf));
  ASSERT_TRUE(a.walls);
  const std::size_t n = a.pdr().steps.size();
  ASSERT_EQ(a.mpf.track.x_m.size(), n);
  ASSERT_EQ(a.mpf.heading_deg.size(), n);
  ASSERT_EQ(a.map_matching->steps.size(), n);
  // The smoothed track (each step's posterior mean) crosses no wall on this walk (a mean of
  // positions could: none does on the 19 MS traces for seeds 1 to 5, bench/measure_mpf_msilc).
  double x = a.pdr().start_x_m, y = a.pdr().start_y_m;
  std::size_t crossings = 0;
  for (std::size_t i = 0; i < n; ++i) {
    crossings += a.walls->crosses(x, y, a.mpf.track.x_m[i], a.mpf.track.y_m[i]);
    x = a.mpf.track.x_m[i];
    y = a.mpf.track.y_m[i];
    EXPECT_GE(a.mpf.heading_deg[i], 0.0);
    EXPECT_LT(a.mpf.heading_deg[i], 360.0);
  }
  EXPECT_EQ(crossings, 0u);
  ASSERT_TRUE(a.mpf.position_error_m);
  EXPECT_GT(a.mpf.position_error_m->count, 10u);
  EXPECT_LT(a.mpf.position_error_m->mean, 8.0);  // a lost walk ends tens of metres off
  // The plan's walls serve MPF only: the other methods are those of the plan without outlines.
  AnalysisOptions no_walls = with_walls;
  no_walls.plan->outlines.clear();
  const Analysis b = analyse(w.recording, no_walls);
  for (Method m : {Method::ohd, Method::ghd, Method::lhd, Method::khd, Method::rkhd}) {
    EXPECT_EQ(a.result(m).track.x_m, b.result(m).track.x_m) << to_string(m);
  }
}

TEST(MpfAnalysis, TheSameSeedGivesTheSameWalkAnotherSeedAnother) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  const MsWalk w = ms_walk(data);
  AnalysisOptions o;
  o.plan = w.plan;
  const Analysis a = analyse(w.recording, o);
  const Analysis again = reanalyse(a, o);
  EXPECT_EQ(a.mpf.track.x_m, again.mpf.track.x_m);
  EXPECT_EQ(a.mpf.heading_deg, again.mpf.heading_deg);
  o.mpf.filter.seed = 2;
  const Analysis other = reanalyse(a, o);
  EXPECT_NE(a.mpf.track.x_m, other.mpf.track.x_m);
}

TEST(MpfAnalysis, ItWalksTheHeadingOfTheMethodNamed) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  const MsWalk w = ms_walk(data);
  AnalysisOptions o;
  o.plan = w.plan;
  o.mpf.heading_source = Method::ohd;
  const Analysis a = analyse(w.recording, o);
  EXPECT_EQ(a.mpf_inputs().heading_deg, a.ohd.heading_deg);
  // The alternative is the raw compass: walking OHD already, there is none.
  EXPECT_FALSE(mpf_alternative(o.mpf));
  EXPECT_TRUE(a.mpf_inputs().alternative_heading_deg.empty());
  o.mpf.heading_source = Method::rkhd;
  EXPECT_EQ(mpf_alternative(o.mpf), Method::ohd);
  EXPECT_FALSE(set_alternative(o.mpf, "mpf"));
  EXPECT_STREQ(alternative_name(o.mpf), "ohd");
  ASSERT_TRUE(set_alternative(o.mpf, "none"));
  EXPECT_STREQ(alternative_name(o.mpf), "none");
  EXPECT_FALSE(mpf_alternative(o.mpf));
  o.mpf.alternative_source = Method::ohd;
  o.mpf.heading_source = Method::mpf;
  EXPECT_THROW(reanalyse(a, o), std::invalid_argument);
  o.mpf.heading_source = Method::rkhd;
  o.mpf.filter.particle_count = 0;
  EXPECT_THROW(reanalyse(a, o), std::invalid_argument);
}

TEST(MpfAnalysis, TheProjectFileKeepsItsOptionsAndRefusesBadOnes) {
  Project p;
  p.recording_path = "walk.txt";
  p.mpf.enabled = false;
  p.mpf.heading_source = Method::ghd;
  p.mpf.filter.particle_count = 250;
  p.mpf.filter.seed = 42;
  p.mpf.filter.heading_offset_sd_deg = 7.5;
  ASSERT_TRUE(set_track(p.mpf.filter, "lineage"));
  p.mpf.alternative_source.reset();
  p.mpf.filter.alternative_share = 0.25;
  const Project q = project_from_json(project_to_json(p), "p.headway");
  EXPECT_STREQ(track_name(q.mpf.filter), "lineage");
  EXPECT_FALSE(q.mpf.alternative_source);
  EXPECT_DOUBLE_EQ(q.mpf.filter.alternative_share, 0.25);
  Project defaults;
  defaults.recording_path = "walk.txt";
  EXPECT_EQ(project_from_json(project_to_json(defaults), "p.headway").mpf.alternative_source, Method::ohd);
  EXPECT_FALSE(q.mpf.enabled);
  EXPECT_EQ(q.mpf.heading_source, Method::ghd);
  EXPECT_EQ(q.mpf.filter.particle_count, 250u);
  EXPECT_EQ(q.mpf.filter.seed, 42u);
  EXPECT_DOUBLE_EQ(q.mpf.filter.heading_offset_sd_deg, 7.5);
  EXPECT_EQ(analysis_options(q).mpf.filter.particle_count, 250u);
  const std::string head = R"({"format": "headway-project", "recording": {"path": "walk.txt"}, "mpf": )";
  for (const auto& [bad, what] : std::vector<std::pair<std::string, std::string>>{
           {R"({"particles": 0})", "mpf.particles"},
           {R"({"particles": 2.5})", "mpf.particles"},
           {R"({"heading_source": "mpf"})", "mpf.heading_source"},
           {R"({"heading_source": "north"})", "mpf.heading_source"},
           {R"({"enabled": "yes"})", "mpf.enabled"},
           {R"({"heading_offset_sd_deg": -1})", "mpf.heading_offset_sd_deg: must be 0 to 90"},
           {R"({"track": "median"})", "mpf.track"},
           {R"({"alternative_source": "mpf"})", "mpf.alternative_source"},
           {R"({"alternative_share": 2})", "mpf.alternative_share: must be 0 to 1"},
           {R"([1, 2])", "mpf must be an object"}}) {
    try {
      project_from_json(head + bad + "}", "p.headway");
      ADD_FAILURE() << bad << " was taken";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << bad << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find("p.headway"), std::string::npos) << e.what();
    }
  }
}
