// SPDX-License-Identifier: GPL-3.0-or-later
// headway-cli and MPF end to end: its columns and summary on an MS floor, the same output for the
// same seed, its options checked, and its absence said where the plan has no walls.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "test_support.hpp"

using headway::test::read_file;
using headway::test::run_cli;
using headway::test::TempDir;
using headway::test::write_file;

namespace {
const char* kTrace = "/msilc2020-site1-f1/5dda0214c5b77e0006b17406.txt";

std::string header_of(const std::string& csv) { return csv.substr(0, csv.find('\n')); }
}  // namespace

TEST(CliMpf, RunWritesItsColumnsAndSummaryAndTheSameSeedTheSameFiles) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  TempDir a, b, c;
  const auto r = run_cli("run " + data + kTrace + " --mpf-particles 400 --out " + a.str());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find(" mpf "), std::string::npos) << r.output;  // the outcome line names it
  const std::string steps = read_file(a.file("steps.csv"));
  EXPECT_NE(header_of(steps).find(",mpf_deg,x_mpf_m,y_mpf_m,mpf_alive,mpf_ess,mpf_resampled,mpf_recovery"), std::string::npos);
  const auto s = nlohmann::json::parse(read_file(a.file("summary.json")));
  EXPECT_TRUE(s["mpf"]["ran"].get<bool>());
  EXPECT_EQ(s["parameters"]["mpf"]["particles"].get<int>(), 400);
  EXPECT_GT(s["mpf"]["walls"].get<int>(), 100);
  EXPECT_TRUE(s["methods"]["mpf"]["position_error_m"]["mean"].is_number());
  // Every row's alive count is at most the particle count.
  std::istringstream lines(steps);
  std::string line;
  std::getline(lines, line);
  int rows = 0;
  while (std::getline(lines, line)) {
    std::vector<std::string> f;
    std::stringstream cells(line);
    for (std::string v; std::getline(cells, v, ',');) f.push_back(v);
    ASSERT_GE(f.size(), 4u);
    EXPECT_LE(std::stoi(f[f.size() - 4]), 400) << line;
    ++rows;
  }
  EXPECT_GT(rows, 100);
  ASSERT_EQ(run_cli("run " + data + kTrace + " --mpf-particles 400 --out " + b.str()).status, 0);
  EXPECT_EQ(read_file(b.file("steps.csv")), steps);
  ASSERT_EQ(run_cli("run " + data + kTrace + " --mpf-particles 400 --mpf-seed 7 --out " + c.str()).status, 0);
  EXPECT_NE(read_file(c.file("steps.csv")), steps);
  EXPECT_EQ(s["parameters"]["mpf"]["track"].get<std::string>(), "mean");
  EXPECT_EQ(s["parameters"]["mpf"]["alternative_source"].get<std::string>(), "ohd");
  EXPECT_DOUBLE_EQ(s["parameters"]["mpf"]["alternative_share"].get<double>(), 0.1);
  const double final_weight = s["mpf"]["alternative_weight_final"].get<double>();
  EXPECT_GE(final_weight, 0.0);
  EXPECT_LE(final_weight, 1.0);
  // --mpf-alternative-source none: every particle walks RKHD's heading, another run.
  TempDir e;
  ASSERT_EQ(run_cli("run " + data + kTrace + " --mpf-particles 400 --mpf-alternative-source none --out " + e.str()).status, 0);
  EXPECT_NE(read_file(e.file("steps.csv")), steps);
  const auto se = nlohmann::json::parse(read_file(e.file("summary.json")));
  EXPECT_EQ(se["parameters"]["mpf"]["alternative_source"].get<std::string>(), "none");
  EXPECT_FALSE(se["mpf"].contains("alternative_weight_final"));
  // --mpf-track lineage: another track from the same particles; the summary names it.
  TempDir d;
  ASSERT_EQ(run_cli("run " + data + kTrace + " --mpf-particles 400 --mpf-track lineage --out " + d.str()).status, 0);
  EXPECT_NE(read_file(d.file("steps.csv")), steps);
  EXPECT_EQ(nlohmann::json::parse(read_file(d.file("summary.json")))["parameters"]["mpf"]["track"].get<std::string>(), "lineage");
}

TEST(CliMpf, BadOptionsAreRefusedByName) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  for (const auto& [args, what] : std::vector<std::pair<std::string, std::string>>{
           {"--mpf-heading-source mpf", "--mpf-heading-source"},
           {"--mpf-heading-source west", "--mpf-heading-source"},
           {"--mpf-particles 0", "--mpf-particles"},
           {"--mpf-particles 1.5", "--mpf-particles"},
           {"--mpf-enabled maybe", "--mpf-enabled: must be on|off"},
           {"--mpf-heading-offset-sd-deg -2", "--mpf-heading-offset-sd-deg"},
           {"--mpf-length-scale-drift -0.1", "--mpf-length-scale-drift"},
           {"--mpf-track median", "--mpf-track: must be mean|lineage|filtered"},
           {"--mpf-alternative-source mpf", "--mpf-alternative-source: must be none|ohd"},
           {"--mpf-alternative-share 1.5", "--mpf-alternative-share: must be 0 to 1"}}) {
    TempDir out;
    const auto r = run_cli("run " + data + kTrace + " " + args + " --out " + out.str());
    EXPECT_EQ(r.status, 2) << args << ": " << r.output;
    EXPECT_NE(r.output.find(what), std::string::npos) << args << ": " << r.output;
  }
}

TEST(CliMpf, APlanWithoutWallsSaysMpfDidNotRun) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  TempDir out;
  const auto r = run_cli("run " + data + kTrace + " --plan " HEADWAY_SOURCE_DIR "/sample_data/sessi-4th-floor/plan.json --out " + out.str());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("MPF did not run"), std::string::npos) << r.output;
  const auto s = nlohmann::json::parse(read_file(out.file("summary.json")));
  EXPECT_FALSE(s["mpf"]["ran"].get<bool>());
  EXPECT_TRUE(s["methods"]["mpf"].is_null());
  EXPECT_EQ(header_of(read_file(out.file("steps.csv"))).find("mpf"), std::string::npos);
}

TEST(CliMpf, RunWithImageWallsTakesThemFromTheFloorImageAndSaysSo) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  TempDir out;
  const auto r = run_cli("run " + data + kTrace + " --mpf-walls image --mpf-particles 400 --out " + out.str());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto s = nlohmann::json::parse(read_file(out.file("summary.json")));
  ASSERT_TRUE(s["mpf"]["ran"].get<bool>()) << r.output;
  EXPECT_EQ(s["parameters"]["mpf"]["walls"].get<std::string>(), "image");
  EXPECT_EQ(s["mpf"]["walls_source"].get<std::string>(), "image");
  EXPECT_NE(s["mpf"]["walls_file"].get<std::string>().find("floor_image.png"), std::string::npos);
  // The floor image is 800 px wide over 240 m: one cell a pixel, 0.3 m.
  EXPECT_EQ(s["mpf"]["walls_grid"]["width_cells"].get<int>(), 800);
  EXPECT_EQ(s["mpf"]["walls_grid"]["pixels_per_cell"].get<int>(), 1);
  EXPECT_NEAR(s["mpf"]["walls_grid"]["metres_per_cell"].get<double>(), 0.3, 0.001);
  EXPECT_GT(s["mpf"]["walls"].get<int>(), 1000);
  // The track is within a few metres of the truth, as with the outlines.
  EXPECT_LT(s["methods"]["mpf"]["position_error_m"]["mean"].get<double>(), 3.0);
  TempDir outlines;
  ASSERT_EQ(run_cli("run " + data + kTrace + " --mpf-particles 400 --out " + outlines.str()).status, 0);
  EXPECT_EQ(nlohmann::json::parse(read_file(outlines.file("summary.json")))["mpf"]["walls_source"].get<std::string>(), "outlines");
}

TEST(CliMpf, ImageWallsOnAPlanWithoutAnImageSayMpfDidNotRun) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  TempDir out;
  write_file(out.file("plan.json"), R"({"format": "headway-plan", "version": 1, "extra_directions_deg": [11.7, 101.7]})");
  const auto r = run_cli("run " + data + kTrace + " --plan " + out.file("plan.json") + " --mpf-walls image --out " + out.str());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("the plan has no floor image to take walls from (mpf.walls image): MPF did not run"), std::string::npos)
      << r.output;
  const auto s = nlohmann::json::parse(read_file(out.file("summary.json")));
  EXPECT_FALSE(s["mpf"]["ran"].get<bool>());
  EXPECT_NE(s["mpf"]["why_not"].get<std::string>().find("no floor image"), std::string::npos);
}
