// SPDX-License-Identifier: GPL-3.0-or-later
// The project file (.headway): what is saved comes back, and a malformed file is refused with
// the file and what is wrong.
#include <gtest/gtest.h>

#include "headway/base/diagnostics.hpp"
#include "headway/pipeline/project.hpp"

using namespace headway;

namespace {
Project sample() {
  Project p;
  p.recording_path = "walk.txt";
  p.pdr.step_k = 0.41;
  p.pdr.step_length_model = StepLengthModel::weinberg;
  p.pdr.declination_deg = -3.5;
  p.methods.gate_deg = 2.0;
  p.methods.train_steps = 5;
  p.directions_deg = std::vector<double>{0.0, 90.0};
  p.directions_from_walk = true;
  p.robust.gyro_propagation = false;
  p.robust.gate_deg = 30.0;
  p.robust.corridor_sd_deg = 3.5;
  p.pdr.stride_ramp = 0.15;
  p.pdr.min_stride_period_ratio = 0.55;
  p.robust.pause_after_s = 2.5;
  p.robust.pause_sd_deg = 4.0;
  p.lesson = Lesson{"A title", "One.\n\nTwo.", {Method::ohd, Method::khd}};
  p.view["layout"] = "kept";
  return p;
}

std::string message_of(const std::string& text) {
  try {
    project_from_json(text, "p.headway");
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}
}  // namespace

TEST(Project, WhatIsSavedComesBack) {
  const Project p = sample();
  const Project q = project_from_json(project_to_json(p), "p.headway");
  EXPECT_EQ(q.recording_path, "walk.txt");
  EXPECT_EQ(q.pdr.step_k, 0.41);
  EXPECT_EQ(q.pdr.step_length_model, StepLengthModel::weinberg);
  EXPECT_EQ(q.pdr.declination_deg, -3.5);
  EXPECT_EQ(q.methods.gate_deg, 2.0);
  EXPECT_EQ(q.methods.train_steps, 5u);
  EXPECT_EQ(*q.directions_deg, (std::vector<double>{0.0, 90.0}));
  EXPECT_TRUE(q.directions_from_walk);
  EXPECT_FALSE(q.robust.gyro_propagation);
  EXPECT_EQ(q.robust.gate_deg, 30.0);
  EXPECT_EQ(q.robust.corridor_sd_deg, 3.5);
  EXPECT_EQ(q.robust.pause_after_s, 2.5);
  EXPECT_EQ(q.pdr.stride_ramp, 0.15);
  EXPECT_EQ(q.pdr.min_stride_period_ratio, 0.55);
  EXPECT_EQ(q.robust.pause_sd_deg, 4.0);
  ASSERT_TRUE(q.lesson);
  EXPECT_EQ(q.lesson->title, "A title");
  EXPECT_EQ(q.lesson->text, "One.\n\nTwo.");
  EXPECT_EQ(q.lesson->methods_shown, (std::vector<Method>{Method::ohd, Method::khd}));
  EXPECT_EQ(q.view["layout"], "kept");
  EXPECT_EQ(project_to_json(q), project_to_json(p));
  const AnalysisOptions o = analysis_options(q);
  EXPECT_FALSE(o.robust.gyro_propagation);
  EXPECT_TRUE(o.directions_from_walk);
  EXPECT_EQ(o.methods.train_steps, 5u);
}

TEST(Project, AnOlderProjectWithoutRkhdOrLessonGetsTheDefaults) {
  const Project q = project_from_json(R"({"format": "headway-project", "recording": {"path": "w.txt"}})", "old.headway");
  EXPECT_TRUE(q.robust.gyro_propagation);
  EXPECT_EQ(q.robust.gate_deg, RobustHeadingOptions{}.gate_deg);
  EXPECT_FALSE(q.lesson);
  EXPECT_EQ(q.pdr.step_length_model, StepLengthModel::excursion);  // no pdr section: today's defaults
  EXPECT_EQ(q.pdr.min_stride_period_ratio, kDefaultMinStridePeriodRatio);
  // A pdr section without a model was saved when Weinberg's was the only one: its K is for it.
  const Project k = project_from_json(R"({"format": "headway-project", "recording": {"path": "w.txt"}, "pdr": {"step_k": 0.41}})",
                                      "old.headway");
  EXPECT_EQ(k.pdr.step_length_model, StepLengthModel::weinberg);
  EXPECT_EQ(k.pdr.stride_ramp, 0.0);  // the hard stride threshold, the default
  EXPECT_EQ(k.pdr.min_stride_period_ratio, 0.0);  // saved before the period rule: without it
  // An rkhd section without the pause's onset was saved when it was 1.5 s.
  const Project r = project_from_json(R"({"format": "headway-project", "recording": {"path": "w.txt"}, "rkhd": {"pause_sd_deg": 2}})",
                                      "old.headway");
  EXPECT_EQ(r.robust.pause_after_s, 1.5);
  EXPECT_EQ(r.robust.pause_sd_deg, 2.0);
  EXPECT_EQ(q.robust.pause_after_s, RobustHeadingOptions{}.pause_after_s);
}

TEST(Project, MalformedFilesAreRefusedWithWhatIsWrong) {
  EXPECT_NE(message_of("{not json").find("p.headway"), std::string::npos);
  EXPECT_NE(message_of("{not json").find("not valid JSON"), std::string::npos);
  EXPECT_NE(message_of(R"({"format": "other"})").find("not a Headway project"), std::string::npos);
  EXPECT_NE(message_of(R"({"format": "headway-project"})").find("recording.path"), std::string::npos);
  const std::string head = R"({"format": "headway-project", "recording": {"path": "w.txt"}, )";
  EXPECT_NE(message_of(head + R"("rkhd": {"gyro_propagation": "yes"}})").find("rkhd.gyro_propagation"), std::string::npos);
  EXPECT_NE(message_of(head + R"("rkhd": {"gate_deg": -1}})").find("rkhd.gate_deg: must be (0, 90]"), std::string::npos);
  EXPECT_NE(message_of(head + R"("rkhd": {"pause_after_s": -1}})").find("rkhd.pause_after_s"), std::string::npos);
  EXPECT_NE(message_of(head + R"("directions_from_walk": 1})").find("directions_from_walk"), std::string::npos);
  EXPECT_NE(message_of(head + R"("lesson": {"title": "t"}})").find("lesson.text"), std::string::npos);
  EXPECT_NE(message_of(head + R"("lesson": {"title": "t", "text": "x", "methods_shown": ["pdr"]}})").find("unknown method 'pdr'"),
            std::string::npos);
  EXPECT_NE(message_of(head + R"("methods": {"train_steps": 2.5}})").find("train_steps"), std::string::npos);
  EXPECT_NE(message_of(head + R"("pdr": {"step_k": "big"}})").find("step_k"), std::string::npos);
  EXPECT_NE(message_of(head + R"("pdr": {"step_length_model": "kim"}})").find("pdr.step_length_model"), std::string::npos);
  EXPECT_NE(message_of(head + R"("pdr": {"stride_ramp": 1.5}})").find("pdr.stride_ramp"), std::string::npos);
  EXPECT_NE(message_of(head + R"("pdr": {"min_stride_period_ratio": -0.1}})").find("pdr.min_stride_period_ratio"),
            std::string::npos);
  // A name no parameter has is refused, not ignored: a misspelt key would silently keep the default.
  EXPECT_NE(message_of(head + R"("version": 2, "mpf": {"partcles": 10}})").find("mpf.partcles: no such parameter"),
            std::string::npos);
  EXPECT_NE(message_of(head + R"("version": 3})").find("format version 3"), std::string::npos);
}

TEST(Project, AVersionOneFileOpensWithItsOldNamesAndWhatItComputedThen) {
  // Version 1 kept RKHD's gyro bias prior as rkhd.gyro_bias_sd_dps.
  const Project v1 = project_from_json(
      R"({"format": "headway-project", "version": 1, "recording": {"path": "w.txt"}, "rkhd": {"gyro_bias_sd_dps": 0.25}})",
      "v1.headway");
  EXPECT_EQ(v1.robust.gyro_bias_prior_sd_dps, 0.25);
  EXPECT_EQ(v1.robust.pause_after_s, 1.5);
  EXPECT_EQ(v1.robust.corridor_share, 1.0);  // before the test against a leg at any angle
  EXPECT_EQ(v1.robust.prior_sd_offset_deg, 30.0);
  // Written again, it is version 2 with every parameter under its key.
  const nlohmann::json j = nlohmann::json::parse(project_to_json(v1));
  EXPECT_EQ(j["version"], 2);
  EXPECT_EQ(j["rkhd"]["gyro_bias_prior_sd_dps"], 0.25);
  EXPECT_FALSE(j["rkhd"].contains("gyro_bias_sd_dps"));
  EXPECT_EQ(j["rkhd"]["pause_after_s"], 1.5);
  // Version 2 has no legacy rules: a pdr section without a model is today's default model.
  const Project v2 = project_from_json(
      R"({"format": "headway-project", "version": 2, "recording": {"path": "w.txt"}, "pdr": {"step_k": 0.41}})", "v2.headway");
  EXPECT_EQ(v2.pdr.step_length_model, StepLengthModel::excursion);
  EXPECT_EQ(v2.pdr.min_stride_period_ratio, kDefaultMinStridePeriodRatio);
}

TEST(Project, AVersionOneFileWithTheRuleBasedRkhdOpensWithTheFilter) {
  // Saved when RKHD had a rule-based model: its name and the options only it read are dropped.
  const Project v1 = project_from_json(
      R"({"format": "headway-project", "version": 1, "recording": {"path": "w.txt"},
          "rkhd": {"model": "rules", "settle_steps": 2, "support_sd_deg": 6, "disturbance_run": 3, "inflation": 8,
                   "compass_rejections_reset": 4, "compass_sd_unsupported_deg": 12, "gate_deg": 20}})",
      "v1.headway");
  RobustHeadingOptions expected;
  expected.gate_deg = 20.0;
  expected.pause_after_s = 1.5;  // version 1 without the pause's onset
  expected.corridor_share = 1.0;  // nor the test against a leg at any angle
  expected.prior_sd_offset_deg = 30.0;
  expected.compass_place_sd_deg = 0.0;  // nor the compass's error that stays for a few steps
  EXPECT_EQ(v1.robust, expected);
  const nlohmann::json j = nlohmann::json::parse(project_to_json(v1));
  for (const char* key : {"model", "settle_steps", "support_sd_deg", "disturbance_run", "inflation",
                          "compass_rejections_reset", "compass_sd_unsupported_deg"}) {
    EXPECT_FALSE(j["rkhd"].contains(key)) << key;
  }
}

TEST(Project, AVersionTwoFileWithTheRetiredRkhdKeysOpens) {
  // A version 2 file written while RKHD had its rule-based model holds that model's keys, "model"
  // among them with any value: exactly those are dropped, any other unknown key is still refused.
  Project today;
  today.recording_path = "w.txt";
  nlohmann::json j = nlohmann::json::parse(project_to_json(today));
  j["rkhd"].update({{"model", "filter"}, {"settle_steps", 0}, {"support_sd_deg", 4.0}, {"disturbance_run", 4},
                    {"inflation", 4.0}, {"compass_rejections_reset", 6}, {"compass_sd_unsupported_deg", 10.0}});
  j["rkhd"]["smoother"] = false;
  const Project p = project_from_json(j.dump(), "v2.headway");
  RobustHeadingOptions expected;
  expected.smoother = false;
  EXPECT_EQ(p.robust, expected);
  j["rkhd"]["model"] = "rules";
  EXPECT_EQ(project_from_json(j.dump(), "v2.headway").robust, expected);
  j["rkhd"]["modle"] = "filter";
  EXPECT_NE(message_of(j.dump()).find("rkhd.modle: no such parameter"), std::string::npos);
}
