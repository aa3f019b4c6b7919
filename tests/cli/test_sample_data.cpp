// SPDX-License-Identifier: GPL-3.0-or-later
// sample_data/ is what the generator produces, byte for byte (scripts/make-sample-data).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <sstream>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "headway/pipeline/project.hpp"
#include "test_support.hpp"

using headway::test::read_file;
using headway::test::TempDir;
using headway::test::write_file;

namespace {
int run(const std::string& args, std::string* output = nullptr) {
  const auto r = headway::test::run_cli(args);
  if (output) *output = r.output;
  return r.status;
}
const std::string kSamples = std::string(HEADWAY_SOURCE_DIR) + "/sample_data";
}  // namespace

TEST(SampleData, EveryScenarioIsWhatTheGeneratorProduces) {
  std::string list;
  ASSERT_EQ(run("simulate --list", &list), 0);
  std::istringstream names(list);
  int scenarios = 0;
  for (std::string name; std::getline(names, name);) {
    ++scenarios;
    TempDir dir;
    ASSERT_EQ(run("simulate --scenario " + name + " --out " + dir.str()), 0) << name;
    ASSERT_EQ(run("plan-image " + dir.file("plan.json") + " --out " + dir.file("floor.png")), 0) << name;
    ASSERT_EQ(run("new-project " + dir.file("walk.txt") + " --plan " + dir.file("plan.json") + " --pdr-step-k 0.45 --out " +
                  dir.file("project.headway")),
              0)
        << name;
    for (const char* file : {"walk.txt", "truth.csv", "plan.json", "floor.png", "project.headway"}) {
      const std::string committed = read_file(kSamples + "/" + name + "/" + file);
      ASSERT_FALSE(committed.empty()) << "sample_data/" << name << "/" << file << " is missing";
      EXPECT_TRUE(committed == read_file(dir.file(file)))
          << "sample_data/" << name << "/" << file << " differs from the generator's output: run scripts/make-sample-data";
    }
  }
  EXPECT_EQ(scenarios, 5);
}

TEST(SampleData, ReproductionTablesAreUpToDateInSampleDataAndDocs) {
  TempDir dir;
  ASSERT_EQ(run("reproduce --out " + dir.file("r.md")), 0);
  const std::string generated = read_file(dir.file("r.md"));
  EXPECT_EQ(read_file(kSamples + "/paper-reproduction.md"), generated) << "run scripts/make-sample-data";
  const std::string results = read_file(std::string(HEADWAY_SOURCE_DIR) + "/docs/results.md");
  EXPECT_NE(results.find("<!-- reproduction:begin -->\n" + generated + "<!-- reproduction:end -->"), std::string::npos)
      << "the reproduction section of docs/results.md is stale: run scripts/make-sample-data";
}

TEST(SampleData, DemoWalkRunsWithItsPlan) {
  TempDir out;
  std::string output;
  ASSERT_EQ(run("run " + kSamples + "/sessi-4th-floor/walk.txt --plan " + kSamples + "/sessi-4th-floor/plan.json --out " +
                    out.str(),
                &output),
            0)
      << output;
  EXPECT_NE(output.find("314 steps"), std::string::npos) << output;
}

// The lessons: their walk (lesson 2's magnetic clasp) byte for byte, and each lesson project as
// the generator writes it, its paths compared once resolved (the generator writes them relative).
namespace {
nlohmann::json resolved_project(const std::string& path) {
  nlohmann::json j = nlohmann::json::parse(read_file(path));
  j["recording"]["path"] = std::filesystem::weakly_canonical(
                               headway::resolve_project_path(path, j["recording"]["path"].get<std::string>())).string();
  if (j["plan"].contains("image") && !j["plan"]["image"].is_null()) {
    j["plan"]["image"]["path"] = std::filesystem::weakly_canonical(
                                     headway::resolve_project_path(path, j["plan"]["image"]["path"].get<std::string>())).string();
  }
  return j;
}
}  // namespace

TEST(SampleData, LessonsAreWhatTheGeneratorProduces) {
  TempDir dir;
  ASSERT_EQ(run("simulate --scenario magnetic-clasp --out " + dir.str()), 0);
  ASSERT_EQ(run("plan-image " + dir.file("plan.json") + " --out " + dir.file("floor.png")), 0);
  const std::string clasp = kSamples + "/lessons/2-ghd-through-the-wall";
  for (const char* file : {"walk.txt", "truth.csv", "plan.json", "floor.png"}) {
    EXPECT_TRUE(read_file(clasp + "/" + file) == read_file(dir.file(file)))
        << "sample_data/lessons/2-ghd-through-the-wall/" << file << " differs: run scripts/make-sample-data";
  }
  const std::vector<std::vector<std::string>> lessons = {
      {"1-drift-without-correction", kSamples + "/rectangle-3rd-floor", ""},
      {"2-ghd-through-the-wall", clasp, ""},
      {"3-khd-converges-in-five-steps", kSamples + "/sessi-4th-floor", "--methods-train-steps 5"},
      {"4-a-badly-chosen-gate", kSamples + "/b-to-c-5th-floor", "--methods-gate-deg 2"}};
  for (const auto& l : lessons) {
    const std::string out = dir.file(l[0] + ".headway");
    ASSERT_EQ(run("new-project " + l[1] + "/walk.txt --plan " + l[1] + "/plan.json --lesson " + std::string(HEADWAY_SOURCE_DIR) +
                  "/resources/lessons/" + l[0] + ".json --pdr-step-k 0.45 " + l[2] + " --out " + out),
              0)
        << l[0];
    const std::string committed = kSamples + "/lessons/" + l[0] + "/lesson.headway";
    EXPECT_EQ(resolved_project(committed), resolved_project(out)) << committed << " is stale: run scripts/make-sample-data";
  }
}

TEST(SampleData, ABadLessonIsRefusedWithWhereAndWhat) {
  TempDir dir;
  const std::string lesson = write_file(dir.file("l.json"), R"({"title": "x", "text": "y", "methods_shown": ["xyz"]})");
  std::string output;
  EXPECT_EQ(run("new-project " + kSamples + "/sessi-4th-floor/walk.txt --lesson " + lesson + " --out " + dir.file("p.headway"),
                &output),
            2);
  EXPECT_NE(output.find("l.json"), std::string::npos) << output;
  EXPECT_NE(output.find("unknown method 'xyz'"), std::string::npos) << output;
}
