// SPDX-License-Identifier: GPL-3.0-or-later
// headway-cli takes the plan a dataset ships beside a recording when neither --plan nor
// --directions is given, says so on a warning line, and --no-auto-plan turns it off.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "headway/base/angles.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using headway::test::read_file;
using headway::test::run_cli;
using headway::test::TempDir;

namespace {
// The summary's corridor directions contain `axis` and its right angles, within 0.5°.
void expect_axes(const nlohmann::json& summary, double axis) {
  const auto d = summary["options"]["directions_deg"].get<std::vector<double>>();
  ASSERT_EQ(d.size(), 4u) << summary["options"].dump();
  for (int k = 0; k < 4; ++k) {
    double best = 180.0;
    for (double v : d) best = std::min(best, std::abs(headway::angle_diff(v, axis + 90.0 * k)));
    EXPECT_LT(best, 0.5) << axis + 90.0 * k;
  }
}
}  // namespace

TEST(CliAutoPlan, RunTakesTheMsFloorBesideABenchTrace) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  TempDir out;
  const std::string trace = data + "/bench/msilc2020/site1-F1/5dd9e7c29191710006b57061.txt";
  const auto r = run_cli("run " + trace + " --out " + out.str());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find(trace + ": warning: no --plan or --directions: using the MS ILC floor files in"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("--no-auto-plan"), std::string::npos);
  const auto s = nlohmann::json::parse(read_file(out.file("summary.json")));
  expect_axes(s, 11.7);
  EXPECT_NE(s["plan"]["found_beside_the_recording"].get<std::string>().find("outlines, the floor image"), std::string::npos);
  EXPECT_EQ(fs::path(s["plan"]["path"].get<std::string>()).filename(), "geojson_map.json");
  EXPECT_TRUE(s["methods"]["khd"]["position_error_m"].is_object());

  TempDir off;
  const auto r2 = run_cli("run " + trace + " --no-auto-plan --out " + off.str());
  ASSERT_EQ(r2.status, 0) << r2.output;
  EXPECT_EQ(r2.output.find("MS ILC floor files"), std::string::npos) << r2.output;
  const auto s2 = nlohmann::json::parse(read_file(off.file("summary.json")));
  EXPECT_FALSE(s2.contains("methods"));
  EXPECT_FALSE(s2.contains("plan"));

  TempDir given;  // --directions win; the floor's walls still serve MPF, and the line says so
  const auto r3 = run_cli("run " + trace + " --directions 0,90,180,270 --out " + given.str());
  ASSERT_EQ(r3.status, 0) << r3.output;
  EXPECT_NE(r3.output.find("--directions without --plan: MPF takes the walls of the MS ILC floor files"), std::string::npos)
      << r3.output;
  const auto s3 = nlohmann::json::parse(read_file(given.file("summary.json")));
  expect_axes(s3, 0.0);
  EXPECT_TRUE(s3["mpf"]["ran"].get<bool>());
  EXPECT_TRUE(s3["methods"]["mpf"]["position_error_m"].is_object());
  // The other methods are those of the directions alone: the floor's frame is the trace's own.
  TempDir bare;
  const auto r4 = run_cli("run " + trace + " --directions 0,90,180,270 --no-auto-plan --out " + bare.str());
  ASSERT_EQ(r4.status, 0) << r4.output;
  const auto s4 = nlohmann::json::parse(read_file(bare.file("summary.json")));
  for (const char* m : {"ohd", "ghd", "lhd", "khd", "rkhd"}) {
    EXPECT_EQ(s3["methods"][m]["position_error_m"]["mean"], s4["methods"][m]["position_error_m"]["mean"]) << m;
  }
  EXPECT_TRUE(s4["methods"]["mpf"].is_null());
  EXPECT_FALSE(s4["mpf"]["ran"].get<bool>());

  TempDir no_mpf;  // --mpf-enabled off: nothing is looked for, nothing said
  const auto r5 = run_cli("run " + trace + " --directions 0,90,180,270 --mpf-enabled off --out " + no_mpf.str());
  ASSERT_EQ(r5.status, 0) << r5.output;
  EXPECT_EQ(r5.output.find("MS ILC floor files"), std::string::npos) << r5.output;
}

TEST(CliAutoPlan, ExportDrawsTheFloorFromTheDatasetsOwnLayout) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  TempDir dir;
  const fs::path floor = fs::path(dir.str()) / "site2" / "F2";
  fs::create_directories(floor / "path_data_files");
  const std::string src = data + "/bench/msilc2020/site2-F2/";
  for (const char* f : {"geojson_map.json", "floor_image.png", "floor_info.json"}) fs::copy_file(src + f, floor / f);
  const std::string trace = (floor / "path_data_files" / "5dd378b527889b0006b76900.txt").string();
  fs::copy_file(src + "5dd378b527889b0006b76900.txt", trace);
  const auto r = run_cli("export " + trace + " --formats png --size 800x600 --out " + dir.file("out"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("site2/F2 ("), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("cannot read the floor image"), std::string::npos) << r.output;
  const auto s = nlohmann::json::parse(read_file(dir.file("out/summary.json")));
  expect_axes(s, 39.7);
}

TEST(CliAutoPlan, BatchUsesEachFloorAndACalBesideTheIpinLog) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  TempDir dir;
  const auto r = run_cli("batch " + data + "/bench/msilc2020/site2-B1 " + data +
                         "/ipin2023-t3/IPIN2023_T3_TrainingTrial22_repetition01.txt --jobs 1 --out " + dir.file("out"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("calib_mapa_Nuremberg.cal (building 100, floor -2: the plan's up at 339.264"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("Map_Floor_-02.png is not there"), std::string::npos) << r.output;
  const auto ipin = nlohmann::json::parse(read_file(dir.file("out/IPIN2023_T3_TrainingTrial22_repetition01/summary.json")));
  EXPECT_DOUBLE_EQ(ipin["plan"]["up_azimuth_deg"].get<double>(), 339.264);
  expect_axes(ipin, 0.0);
  const auto ms = nlohmann::json::parse(read_file(dir.file("out/5dd506b6d48f840006f1481a/summary.json")));
  expect_axes(ms, 40.0);
  EXPECT_NE(read_file(dir.file("out/batch.md")).find("| **mean of 3** |"), std::string::npos);

  const auto off = run_cli("batch " + data + "/bench/msilc2020/site2-B1 --no-auto-plan --jobs 1 --out " + dir.file("off"));
  ASSERT_EQ(off.status, 0) << off.output;
  EXPECT_EQ(off.output.find("warning: no --plan"), std::string::npos) << off.output;
  EXPECT_EQ(read_file(dir.file("off/batch.md")).find("mean of"), std::string::npos);  // no directions: no metrics
}

TEST(CliAutoPlan, EvaluateTakesTheFloorForARowWithoutPlanOrDirections) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  TempDir dir;
  const std::string trace = data + "/bench/msilc2020/site1-F1/5dd9e7c29191710006b57061.txt";
  // One row with directions (used as given), one without (the floor beside the trace is used).
  headway::test::write_file(dir.file("walks.csv"), "recording,dataset,group,directions_deg\n" + trace +
                                                       ",ms,a,\"0 90 180 270\"\n" + trace + ",ms,b,\n");
  const auto r = run_cli("evaluate " + dir.file("walks.csv") + " --no-report --out " + dir.file("out"));
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string warning = trace + ": warning: no plan or directions in the row: using the MS ILC floor files in";
  const auto first = r.output.find(warning);
  ASSERT_NE(first, std::string::npos) << r.output;
  EXPECT_EQ(r.output.find(warning, first + 1), std::string::npos) << "only the row without directions: " << r.output;
  // walks.csv: a row per walk and method; RKHD has a mean error on both walks.
  std::istringstream walks(read_file(dir.file("out/walks.csv")));
  std::string line;
  std::getline(walks, line);
  ASSERT_EQ(line.rfind("dataset,group,recording,method,steps,distance_m,truth_points,mean_m,", 0), 0u) << line;
  std::size_t scored_rkhd = 0;
  while (std::getline(walks, line)) {
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
    if (cells.size() > 7 && cells[3] == "rkhd" && !cells[7].empty()) ++scored_rkhd;
  }
  EXPECT_EQ(scored_rkhd, 2u);  // both walks ran the methods

  const auto off = run_cli("evaluate " + dir.file("walks.csv") + " --no-auto-plan --no-report --out " + dir.file("off"));
  ASSERT_EQ(off.status, 0) << off.output;
  EXPECT_EQ(off.output.find("MS ILC floor files"), std::string::npos) << off.output;
}

TEST(CliAutoPlan, EvaluateSaysAWarningOfManyWalksOnceWithItsCount) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  TempDir dir;
  const std::string floor = data + "/bench/msilc2020/site1-F1/";
  // Three rows without plan or directions, on one floor: one line on stderr, every walk in the log.
  std::string manifest = "recording,dataset,group\n";
  for (const char* id : {"5dd9e7c29191710006b57061", "5dd9e7c4c5b77e0006b17335"}) manifest += floor + id + ".txt,ms,a\n";
  manifest += floor + "5dd9e7c29191710006b57061.txt,ms,b\n";
  headway::test::write_file(dir.file("walks.csv"), manifest);
  const auto r = run_cli("evaluate " + dir.file("walks.csv") + " --no-report --methods ohd,rkhd --out " + dir.file("out"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("warning: 3 walks: no plan or directions in the row: using the MS ILC floor files beside them (1 plan;"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("\n" + floor + "5dd9e7c4c5b77e0006b17335.txt: warning:"), std::string::npos) << "no line of its own";
  const std::string log = read_file(dir.file("out/warnings.log"));
  // Three walks' plan warnings, and the third row's: it repeats the first's recording.
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 4) << log;
  EXPECT_NE(log.find("warning: the same bytes as walk"), std::string::npos) << log;
}
