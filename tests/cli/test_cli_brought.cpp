// SPDX-License-Identifier: GPL-3.0-or-later
// headway-cli evaluate with trajectories brought from outside (--trajectory NAME=PATTERN, a
// manifest's trajectory_NAME column): a trajectory `run` wrote is scored as that method was, and a
// file that is missing or on another clock is its row's error, not the walk's.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <filesystem>
#include <map>
#include <sstream>

#include "test_support.hpp"

using headway::test::read_file;
using headway::test::run_cli;
using headway::test::TempDir;
using headway::test::write_file;

namespace {
const std::string kSamples = std::string(HEADWAY_SOURCE_DIR) + "/sample_data";

// walks.csv's mean_m by "recording|method".
struct WalkRows {
  std::map<std::string, std::string> mean_m;
};
WalkRows walk_rows(const std::string& csv) {
  WalkRows out;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    const std::string key = cells.at(2) + "|" + cells.at(3);
    out.mean_m[key] = cells.at(7);
  }
  return out;
}

// Three sample walks copied as a.txt, b.txt, c.txt beside their plans, and `run`'s trajectories of each.
std::string three_walks(const TempDir& dir) {
  std::string m = "recording,dataset,group,plan\n";
  const char* names[] = {"sessi-4th-floor", "rectangle-3rd-floor", "b-to-c-5th-floor"};
  const char* stems[] = {"a", "b", "c"};
  for (int k = 0; k < 3; ++k) {
    const std::string walk = dir.file(std::string(stems[k]) + ".txt"), plan = kSamples + "/" + names[k] + "/plan.json";
    std::filesystem::copy_file(kSamples + "/" + names[k] + "/walk.txt", walk);
    const auto r = run_cli("run " + walk + " --plan " + plan + " --out " + dir.file(std::string("runs/") + stems[k]) +
                           " --trajectory-format tum");
    EXPECT_EQ(r.status, 0) << r.output;
    m += walk + ",simulated,g" + std::to_string(k) + "," + plan + "\n";
  }
  return write_file(dir.file("walks.csv"), m);
}
}  // namespace

TEST(CliBrought, ATrajectoryWrittenByRunIsScoredAsItsMethodWas) {
  TempDir dir;
  const std::string set = three_walks(dir);
  // c's trajectory on another clock: the same poses a day later.
  std::istringstream tum(read_file(dir.file("runs/c/trajectory_rkhd.tum")));
  std::string shifted;
  for (std::string l; std::getline(tum, l);) {
    if (l.empty() || l[0] == '#') continue;
    shifted += std::to_string(std::stod(l.substr(0, l.find(' '))) + 86400.0) + l.substr(l.find(' ')) + "\n";
  }
  write_file(dir.file("runs/c/trajectory_rkhd.tum"), shifted);
  const std::string out = dir.file("out");
  const auto r = run_cli("evaluate " + set + " --out " + out + " --jobs 2 --trajectory 'mine=" + dir.file("runs") +
                         "/{stem}/trajectory_rkhd.tum' --trajectory 'gone=" + dir.file("nowhere") + "/{stem}.csv'");
  ASSERT_EQ(r.status, 0) << r.output;  // the walks themselves all ran
  EXPECT_NE(r.output.find("3 of 3 walks evaluated"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("warning: 3 walks: gone not scored"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("c.txt: warning: mine not scored"), std::string::npos) << r.output;
  const std::string csv = read_file(out + "/walks.csv");
  const WalkRows rows = walk_rows(csv);
  for (const char* stem : {"a", "b"}) {
    const std::string rec = dir.file(std::string(stem) + ".txt");
    ASSERT_TRUE(rows.mean_m.count(rec + "|mine")) << csv;
    EXPECT_NEAR(std::stod(rows.mean_m.at(rec + "|mine")), std::stod(rows.mean_m.at(rec + "|rkhd")), 2e-3) << stem;
  }
  EXPECT_NE(csv.find("c.txt,mine,"), std::string::npos);
  EXPECT_NE(csv.find("another clock"), std::string::npos) << csv;
  EXPECT_NE(csv.find("b.txt,gone,"), std::string::npos);
  EXPECT_NE(csv.find("failed: " + dir.file("nowhere") + "/b.csv"), std::string::npos) << csv;
  const auto summary = nlohmann::json::parse(read_file(out + "/summary.json"));
  const auto& methods = summary["datasets"][0]["methods"];
  ASSERT_TRUE(methods.contains("mine")) << methods.dump();
  EXPECT_EQ(methods["mine"]["walks"], 2);
  EXPECT_TRUE(methods["mine"].contains("minus_ghd_m"));
  const std::string html = read_file(out + "/report.html");
  EXPECT_NE(html.find("mine"), std::string::npos);
  EXPECT_NE(read_file(out + "/summary.md").find("| mine |"), std::string::npos);
}

TEST(CliBrought, AManifestColumnBringsATrajectoryAndShardsKeepIt) {
  TempDir dir;
  std::string set = read_file(three_walks(dir));
  // The column, relative to the manifest: a's and b's files; c's row leaves it empty (no file).
  std::string with_column;
  std::istringstream in(set);
  int row = 0;
  for (std::string l; std::getline(in, l); ++row) {
    const std::string cell = row == 0 ? "trajectory_theirs" : row == 3 ? "" : std::string("runs/") + "abc"[row - 1] + "/trajectory_khd.tum";
    with_column += l + "," + cell + "\n";
  }
  set = write_file(dir.file("walks.csv"), with_column);
  const std::string whole = dir.file("whole");
  const auto r = run_cli("evaluate " + set + " --out " + whole + " --jobs 2 --no-report");
  ASSERT_EQ(r.status, 0) << r.output;
  const WalkRows rows = walk_rows(read_file(whole + "/walks.csv"));
  const std::string a = dir.file("a.txt");
  ASSERT_TRUE(rows.mean_m.count(a + "|theirs"));
  EXPECT_NEAR(std::stod(rows.mean_m.at(a + "|theirs")), std::stod(rows.mean_m.at(a + "|khd")), 2e-3);
  EXPECT_NE(read_file(whole + "/walks.csv").find("no trajectory for theirs in the row"), std::string::npos);
  std::string shards;
  for (int k = 1; k <= 2; ++k) {
    const std::string out = dir.file("shard" + std::to_string(k));
    ASSERT_EQ(run_cli("evaluate " + set + " --out " + out + " --jobs 2 --no-report --shard " + std::to_string(k) + "/2").status, 0);
    shards += " " + out;
  }
  const std::string merged = dir.file("merged");
  ASSERT_EQ(run_cli("evaluate --merge" + shards + " --out " + merged).status, 0);
  EXPECT_EQ(read_file(merged + "/walks.csv"), read_file(whole + "/walks.csv"));
}

TEST(CliBrought, ABadSpecOrNameIsAUsageError) {
  TempDir dir;
  const std::string set = write_file(dir.file("w.csv"), "recording\n" + kSamples + "/sessi-4th-floor/walk.txt\n");
  for (const char* spec : {"nopattern", "rkhd=x/{stem}.tum", "bad name=x.tum", "mine="}) {
    const auto r = run_cli("evaluate " + set + " --out " + dir.file("o") + " --trajectory '" + spec + "'");
    EXPECT_EQ(r.status, 2) << spec << ": " << r.output;
    EXPECT_NE(r.output.find("--trajectory"), std::string::npos) << r.output;
  }
}
