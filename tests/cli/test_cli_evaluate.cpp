// SPDX-License-Identifier: GPL-3.0-or-later
// headway-cli evaluate end to end: a manifest of sample walks, a sweep with cross-validation, bad
// rows and usage errors, and the real benchmark set.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "sanitized_build.hpp"
#include "test_support.hpp"

using headway::test::read_file;
using headway::test::TempDir;
using headway::test::write_file;

namespace {
using headway::test::run_cli;
const std::string kSamples = std::string(HEADWAY_SOURCE_DIR) + "/sample_data";

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// Five simulated walks in three groups, with their plans.
std::string sample_manifest(const TempDir& dir) {
  std::string m = "recording,dataset,group,plan,notes\n";
  for (const char* w : {"sessi-4th-floor", "rectangle-3rd-floor", "b-to-c-5th-floor", "c-to-b-5th-floor", "circle-at-corner"}) {
    const std::string name(w);
    const std::string group = name.find("5th") != std::string::npos ? "5th" : name.find("3rd") != std::string::npos || name == "circle-at-corner" ? "3rd" : "4th";
    m += kSamples + "/" + name + "/walk.txt,simulated," + group + "," + kSamples + "/" + name + "/plan.json,\"" + name + ", simulated\"\n";
  }
  return write_file(dir.file("walks.csv"), m);
}
}  // namespace

TEST(CliEvaluate, AManifestOfSampleWalksEndToEnd) {
  TempDir dir;
  const std::string out = dir.file("out");
  const auto r = run_cli("evaluate " + sample_manifest(dir) + " --out " + out + " --jobs 2");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("5 of 5 walks evaluated"), std::string::npos) << r.output;
  const auto rows = lines_of(read_file(out + "/walks.csv"));
  ASSERT_EQ(rows.size(), 1u + 5u * 5u);
  EXPECT_EQ(rows[0].rfind("dataset,group,recording,method,steps,distance_m,truth_points,mean_m,p75_m,max_m,rmse_m,heading_error_deg", 0), 0u);
  const auto summary = nlohmann::json::parse(read_file(out + "/summary.json"));
  ASSERT_EQ(summary["datasets"].size(), 1u);
  const auto& ds = summary["datasets"][0];
  EXPECT_EQ(ds["dataset"], "simulated");
  EXPECT_EQ(ds["walks"], 5);
  // The mean of the walks' means agrees with walks.csv.
  double sum = 0.0;
  int n = 0;
  for (const auto& row : rows) {
    if (row.find(",khd,") == std::string::npos) continue;
    std::vector<std::string> cells;
    std::stringstream ss(row);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    sum += std::stod(cells[7]);
    ++n;
  }
  ASSERT_EQ(n, 5);
  EXPECT_NEAR(ds["methods"]["khd"]["mean_of_walk_means_m"].get<double>(), sum / n, 1e-3);
  EXPECT_TRUE(ds["methods"]["khd"].contains("minus_ghd_m"));
  EXPECT_FALSE(ds["methods"]["ghd"].contains("minus_ghd_m"));
  const auto& ci = ds["methods"]["ohd"]["minus_ghd_m"];
  EXPECT_LE(ci["ci95_low"].get<double>(), ci["mean"].get<double>());
  EXPECT_GE(ci["ci95_high"].get<double>(), ci["mean"].get<double>());
  EXPECT_GT(ci["mean"].get<double>(), 0.0);  // the raw heading drifts on the simulated walks: GHD is better
  const std::string md = read_file(out + "/summary.md");
  EXPECT_NE(md.find("| khd |"), std::string::npos) << md;
  const std::string html = read_file(out + "/report.html");
  EXPECT_EQ(html.find("base64"), std::string::npos);  // figures are files beside it, loaded lazily
  std::size_t images = 0;
  for (auto at = html.find("<img "); at != std::string::npos; at = html.find("<img ", at + 1), ++images) {
    const std::string tag = html.substr(at, html.find('>', at) - at);
    EXPECT_NE(tag.find(" loading=\"lazy\""), std::string::npos) << tag;
    const auto src = tag.find(" src=\"") + 6;
    EXPECT_TRUE(std::filesystem::is_regular_file(out + "/" + tag.substr(src, tag.find('"', src) - src))) << tag;
  }
  EXPECT_EQ(images, 5u + 5u);  // the dataset's five figures; the five walks, each among the worst of a method
  for (const char* kind : {"cdf", "sorted_walk_errors", "error_against_length", "error_growth", "errors_by_group"}) {
    EXPECT_NE(html.find(std::string("src=\"figures/") + kind + "_simulated.png\""), std::string::npos) << kind;
  }
  EXPECT_NE(html.find("src=\"walks/simulated_walk_2/trajectories.png\""), std::string::npos);
  EXPECT_NE(html.find("<a href=\"walks/simulated_walk_2/\">simulated_walk_2</a>"), std::string::npos);
  EXPECT_NE(html.find("<table>"), std::string::npos);
  EXPECT_NE(html.find("<table id=\"walks\">"), std::string::npos);
  for (const char* w : {"simulated_walk", "simulated_walk_2"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/walks/" + w + "/summary.json")) << w;
    EXPECT_TRUE(std::filesystem::exists(out + "/walks/" + w + "/trajectories.png")) << w;
  }
}

TEST(CliEvaluate, ASweepWithFoldsIsCrossValidated) {
  TempDir dir;
  const std::string out = dir.file("out");
  const auto r = run_cli("evaluate " + sample_manifest(dir) + " --out " + out +
                         " --jobs 2 --methods ohd,ghd,khd --sweep methods.gate_deg=5,15,40 --folds group --no-report");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto sweep = lines_of(read_file(out + "/sweep.csv"));
  ASSERT_EQ(sweep.size(), 1u + 3u * 3u);  // 3 values x 1 dataset x 3 methods
  EXPECT_EQ(sweep[0].rfind("methods.gate_deg,dataset,method,walks,mean_m", 0), 0u) << sweep[0];
  const auto summary = nlohmann::json::parse(read_file(out + "/summary.json"));
  const auto& cv = summary["sweep"]["cross_validation"];
  EXPECT_EQ(cv["folds"], "group");
  ASSERT_EQ(cv["methods"]["khd"]["folds"].size(), 3u);  // 4th, 3rd, 5th
  EXPECT_TRUE(cv["methods"]["khd"]["datasets"]["simulated"].contains("cross_validated_m"));
  const std::string md = read_file(out + "/summary.md");
  EXPECT_NE(md.find("Cross-validation (leave one group out)"), std::string::npos) << md;
  EXPECT_FALSE(std::filesystem::exists(out + "/report.html"));
}

TEST(CliEvaluate, ABadRowIsReportedByItsLineAndTheOthersRun) {
  TempDir dir;
  const std::string broken = write_file(dir.file("broken.txt"), "ACCE;0.01;100;0;0;9.8;3\nACCE;0.02;100.02;x;0;9.8;3\n");
  const std::string manifest = write_file(dir.file("walks.csv"), "recording,group,plan\n" + kSamples +
                                                                     "/sessi-4th-floor/walk.txt,a," + kSamples +
                                                                     "/sessi-4th-floor/plan.json\nmissing.txt,b,\n" + broken + ",c,\n");
  const auto r = run_cli("evaluate " + manifest + " --out " + dir.file("out") + " --no-report");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("walks.csv:3: error"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("walks.csv:4: error"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("broken.txt:2: error"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 of 3 walks evaluated"), std::string::npos) << r.output;
  const std::string csv = read_file(dir.file("out/walks.csv"));
  EXPECT_NE(csv.find("sessi-4th-floor/walk.txt,ghd,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("failed:"), std::string::npos) << csv;
}

TEST(CliEvaluate, UsageErrorsExitWith2) {
  TempDir dir;
  const std::string no_column = write_file(dir.file("a.csv"), "path,group\nx.txt,g\n");
  EXPECT_EQ(run_cli("evaluate " + no_column + " --out " + dir.file("o")).status, 2);
  const std::string manifest = sample_manifest(dir);
  EXPECT_EQ(run_cli("evaluate " + manifest + " --out " + dir.file("o") + " --methods ohd,xyz").status, 2);
  EXPECT_EQ(run_cli("evaluate " + manifest + " --out " + dir.file("o") + " --sweep methods.gate_deg").status, 2);
  EXPECT_EQ(run_cli("evaluate " + manifest + " --out " + dir.file("o") + " --sweep nosuch=1,2").status, 2);
  EXPECT_EQ(run_cli("evaluate " + manifest + " --out " + dir.file("o") + " --sweep methods.gate_deg=5,x").status, 2);
  EXPECT_EQ(run_cli("evaluate " + manifest + " --out " + dir.file("o") + " --sweep format=1").status, 2);
  EXPECT_EQ(run_cli("evaluate " + dir.file("nonexistent.csv") + " --out " + dir.file("o")).status, 2);
  EXPECT_EQ(run_cli("evaluate " + manifest).status, 2);
}

TEST(CliEvaluate, TheBenchmarkSet) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  TempDir dir;
  const std::string out = dir.file("out");
  const auto r = run_cli("evaluate " + data + "/bench/walks.csv --out " + out + " --jobs 2 --no-report");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("30 of 30 walks evaluated"), std::string::npos) << r.output;
  const auto summary = nlohmann::json::parse(read_file(out + "/summary.json"));
  ASSERT_EQ(summary["datasets"].size(), 3u);  // two datasets and "all"
  EXPECT_EQ(summary["datasets"][0]["dataset"], "ipin2023-t3");
  EXPECT_EQ(summary["datasets"][0]["walks"], 11);
  EXPECT_EQ(summary["datasets"][1]["dataset"], "msilc2020");
  EXPECT_EQ(summary["datasets"][1]["walks"], 19);
  for (int d = 0; d < 2; ++d) {
    for (const char* m : {"ohd", "ghd", "lhd", "khd", "rkhd"}) {
      const double mean = summary["datasets"][d]["methods"][m]["mean_of_walk_means_m"].get<double>();
      EXPECT_GT(mean, 0.3) << m;  // real walks: no method is perfect
      EXPECT_LT(mean, 15.0) << m;
    }
  }
}

// MPF over several seeds: each walk's MPF error is the mean of the single-seed runs', the other
// methods unchanged, and the summary says so.
TEST(CliEvaluate, MpfSeedsScoreTheMeanOverRuns) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  TempDir dir;
  const std::string set = write_file(dir.file("walks.csv"),
                                     "recording,dataset,group,directions_deg\n" + data +
                                         "/bench/msilc2020/site1-F1/5dd9e7c29191710006b57061.txt,ms,a,\"11.7 101.7 191.7 281.7\"\n" + data +
                                         "/bench/msilc2020/site2-B1/5dd506b6d48f840006f1481a.txt,ms,b,\"40 130 220 310\"\n");
  auto mean_by_walk = [&](const std::string& out, const std::string& method) {
    std::map<std::string, double> m;
    for (const std::string& row : lines_of(read_file(out + "/walks.csv"))) {
      std::vector<std::string> cells;
      std::stringstream ss(row);
      for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
      if (cells.size() > 7 && cells[3] == method) m[cells[2]] = std::stod(cells[7]);
    }
    return m;
  };
  std::map<std::string, double> sum;
  for (int seed : {3, 4, 5}) {
    const std::string out = dir.file("seed" + std::to_string(seed));
    ASSERT_EQ(run_cli("evaluate " + set + " --out " + out + " --no-report --jobs 2 --methods rkhd,mpf --mpf-seed " + std::to_string(seed)).status, 0);
    for (const auto& [walk, e] : mean_by_walk(out, "mpf")) sum[walk] += e / 3.0;
  }
  const std::string out = dir.file("three");
  const auto r = run_cli("evaluate " + set + " --out " + out + " --no-report --jobs 2 --methods rkhd,mpf --mpf-seed 3 --mpf-seeds 3");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto three = mean_by_walk(out, "mpf");
  ASSERT_EQ(three.size(), 2u);
  bool differ = false;
  for (const auto& [walk, e] : three) {
    EXPECT_NEAR(e, sum[walk], 0.0015) << walk;  // walks.csv keeps 3 decimals
    differ = differ || std::abs(e - mean_by_walk(dir.file("seed3"), "mpf")[walk]) > 0.01;
  }
  EXPECT_TRUE(differ) << "the seeds gave the same errors: the test does not test the mean";
  EXPECT_EQ(mean_by_walk(out, "rkhd"), mean_by_walk(dir.file("seed3"), "rkhd"));
  EXPECT_NE(read_file(out + "/summary.md").find("over 3 runs (seeds 3 to 5"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(read_file(out + "/summary.json"))["mpf_seeds"], 3);
  EXPECT_EQ(run_cli("evaluate " + set + " --out " + out + " --mpf-seeds 0").status, 2);
  EXPECT_EQ(run_cli("evaluate " + set + " --out " + out + " --mpf-seeds 1.5").status, 2);
}

TEST(CliEvaluate, CalibratedOnAnotherWalkTakesKFromTheWalkersOtherGroups) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  TempDir dir;
  const std::string out = dir.file("out");
  const auto r = run_cli("evaluate " + data + "/bench/walks.csv --out " + out + " --jobs 2 --no-report --calibrate-by dataset");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto rows = lines_of(read_file(out + "/calibration.csv"));
  ASSERT_EQ(rows.size(), 31u);
  EXPECT_EQ(rows[0], "dataset,group,recording,walker,own_fit_k,own_fit_legs,own_fit_truth_m,calibrated_k,from_walks");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    std::vector<std::string> c;
    std::stringstream ss(rows[i]);
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
    ASSERT_EQ(c.size(), 9u) << rows[i];
    // Every walk of the set has a walker with other groups, and its K is a plausible walker's.
    ASSERT_FALSE(c[7].empty()) << rows[i];
    EXPECT_GT(std::stod(c[7]), 0.3) << rows[i];
    EXPECT_LT(std::stod(c[7]), 0.6) << rows[i];
    EXPECT_GT(std::stoi(c[8]), 0) << rows[i];
  }
  const auto summary = nlohmann::json::parse(read_file(out + "/summary.json"));
  EXPECT_EQ(summary["calibrated"]["by"], "dataset");
  EXPECT_EQ(summary["calibrated"]["figures"]["datasets"].size(), 3u);
  const std::string md = read_file(out + "/summary.md");
  EXPECT_NE(md.find("## Calibrated on another walk"), std::string::npos);
  EXPECT_NE(md.find("never the walk's own group"), std::string::npos);
}

TEST(CliEvaluate, TheResultsInTheDocsAreUpToDate) {
  // What this checks is the docs, not the code: the release suite does; under ASan the sweep's 220
  // runs of the 30 walks would take most of an hour.
  if (headway::test::kSanitizedBuild) GTEST_SKIP() << "the docs' results are checked in the release suite (scripts/test)";
  HEADWAY_REQUIRE_SHARED_DATA(data);
  TempDir dir;
  const std::string set = data + "/bench/walks.csv";
  ASSERT_EQ(run_cli("evaluate " + set + " --out " + dir.file("default") + " --no-report --jobs 2 --mpf-seeds 4 --calibrate-by dataset").status, 0);
  ASSERT_EQ(run_cli("evaluate " + set + " --out " + dir.file("step-k") +
                    " --no-report --jobs 2 --mpf-seeds 4 --sweep pdr.min_stride_period_ratio=0,0.6,0.65,0.7,0.75 --sweep pdr.min_stride_amplitude_ratio=0,0.5,0.6,0.7"
                    " --sweep pdr.step_k=0.33,0.34,0.35,0.36,0.37,0.38,0.39,0.40,0.41,0.42,0.43 --folds group")
                .status,
            0);
  // The block scripts/make-results writes.
  const std::string sweep = read_file(dir.file("step-k/summary.md"));
  const auto cv_begin = sweep.find("## Cross-validation");
  const auto cv_end = sweep.find("## Sweep");
  ASSERT_NE(cv_begin, std::string::npos);
  ASSERT_NE(cv_end, std::string::npos);
  const std::string block = read_file(dir.file("default/summary.md")) +
                            "Step length, cross-validated (`--sweep pdr.min_stride_period_ratio=0,0.6,0.65,0.7,0.75 --sweep "
                            "pdr.min_stride_amplitude_ratio=0,0.5,0.6,0.7 --sweep "
                            "pdr.step_k=0.33,0.34,...,0.43 --folds group`):\n\n" +
                            sweep.substr(cv_begin, cv_end - cv_begin);
  const std::string results = read_file(std::string(HEADWAY_SOURCE_DIR) + "/docs/results.md");
  EXPECT_NE(results.find("<!-- bench:begin -->\n" + block + "<!-- bench:end -->"), std::string::npos)
      << "docs/results.md's benchmark section is stale: run scripts/make-results";
  // The README's headline and docs/results.md's population section come from the 503 walks of
  // walks-all.csv: scripts/make-results regenerates them (a minute's run, not a test's).
}

TEST(CliEvaluate, FourShardsMergedGiveTheSingleRunsWalksAndFigures) {
  TempDir dir;
  const std::string set = sample_manifest(dir);
  const std::string whole = dir.file("whole");
  ASSERT_EQ(run_cli("evaluate " + set + " --out " + whole + " --jobs 2 --no-report").status, 0);
  std::string shards;
  for (int k = 1; k <= 4; ++k) {
    const std::string out = dir.file("shard" + std::to_string(k));
    const auto r = run_cli("evaluate " + set + " --out " + out + " --jobs 2 --no-report --shard " + std::to_string(k) + "/4");
    ASSERT_EQ(r.status, 0) << r.output;
    ASSERT_TRUE(std::filesystem::exists(out + "/partial.json"));
    shards += " " + out;
  }
  const std::string merged = dir.file("merged");
  const auto m = run_cli("evaluate --merge" + shards + " --out " + merged);
  ASSERT_EQ(m.status, 0) << m.output;
  EXPECT_EQ(read_file(merged + "/walks.csv"), read_file(whole + "/walks.csv"));
  auto figures = [](const std::string& path) {
    nlohmann::json j = nlohmann::json::parse(read_file(path));
    j.erase("command");  // the one place they differ: how each was made
    return j;
  };
  EXPECT_EQ(figures(merged + "/summary.json"), figures(whole + "/summary.json"));
  EXPECT_TRUE(std::filesystem::exists(merged + "/walks"));
  // A shard left out, or one given twice, is a usage error that says so.
  const auto missing = run_cli("evaluate --merge " + dir.file("shard1") + " " + dir.file("shard2") + " --out " + dir.file("m2"));
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.output.find("in none of the shards"), std::string::npos) << missing.output;
  const auto twice = run_cli("evaluate --merge" + shards + " " + dir.file("shard1") + " --out " + dir.file("m3"));
  EXPECT_EQ(twice.status, 2);
  EXPECT_EQ(run_cli("evaluate " + set + " --out " + dir.file("o") + " --shard 5/4").status, 2);
}

TEST(CliEvaluate, ImageWallsScoreMpfFromEachFloorsImage) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  TempDir dir;
  const std::string set = write_file(dir.file("walks.csv"),
                                     "recording,dataset,group\n" + data +
                                         "/bench/msilc2020/site1-F1/5dd9e7c29191710006b57061.txt,ms,a\n" + data +
                                         "/bench/msilc2020/site2-B1/5dd506b6d48f840006f1481a.txt,ms,b\n");
  const std::string image = dir.file("image"), outlines = dir.file("outlines");
  const auto r = run_cli("evaluate " + set + " --out " + image + " --no-report --jobs 2 --methods rkhd,mpf --mpf-walls image");
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_EQ(run_cli("evaluate " + set + " --out " + outlines + " --no-report --jobs 2 --methods rkhd,mpf").status, 0);
  int scored = 0;
  for (const std::string& row : lines_of(read_file(image + "/walks.csv"))) {
    if (row.find(",mpf,") != std::string::npos && row.find(",ok") != std::string::npos) ++scored;
  }
  EXPECT_EQ(scored, 2) << read_file(image + "/walks.csv");
  EXPECT_NE(read_file(image + "/walks.csv"), read_file(outlines + "/walks.csv"));
  // Each walk's own summary says which walls MPF ran in.
  for (const auto& e : std::filesystem::directory_iterator(image + "/walks")) {
    const auto s = nlohmann::json::parse(read_file((e.path() / "summary.json").string()));
    EXPECT_EQ(s["mpf"]["walls_source"].get<std::string>(), "image") << e.path();
    EXPECT_EQ(s["mpf"]["walls_grid"]["width_cells"].get<int>(), 800) << e.path();
  }
}
