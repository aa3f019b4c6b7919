// sample_data/ is what the generator produces, byte for byte (scripts/make-sample-data).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <sstream>

#include "test_support.hpp"

using headway::test::read_file;
using headway::test::TempDir;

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
    ASSERT_EQ(run("new-project " + dir.file("walk.txt") + " --plan " + dir.file("plan.json") + " --out " +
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

TEST(SampleData, ReproductionTablesAreUpToDateInSampleDataAndReadme) {
  TempDir dir;
  ASSERT_EQ(run("reproduce --out " + dir.file("r.md")), 0);
  const std::string generated = read_file(dir.file("r.md"));
  EXPECT_EQ(read_file(kSamples + "/paper-reproduction.md"), generated) << "run scripts/make-sample-data";
  const std::string readme = read_file(std::string(HEADWAY_SOURCE_DIR) + "/README.md");
  EXPECT_NE(readme.find("<!-- reproduction:begin -->\n" + generated + "<!-- reproduction:end -->"), std::string::npos)
      << "the README's reproduction section is stale: run scripts/make-sample-data";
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
