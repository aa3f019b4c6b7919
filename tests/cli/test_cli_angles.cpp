// SPDX-License-Identifier: GPL-3.0-or-later
// Every azimuth headway-cli writes is in [0, 360) as written (rounded, then wrapped), and a metric
// with nothing to average says so instead of 0.00.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"

using headway::test::read_file;
using headway::test::run_cli;
using headway::test::TempDir;
using headway::test::write_file;

namespace {

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    for (std::string c; std::getline(l, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

bool is_azimuth_column(const std::string& name) {
  for (const char* n : {"heading_raw_deg", "ohd_deg", "ghd_deg", "lhd_deg", "khd_deg", "rkhd_deg"}) {
    if (name == n) return true;
  }
  return false;
}

/// Checks every azimuth cell of a CSV as text: a number in [0, 360) that never reads 360.
/// Returns how many cells were checked.
std::size_t expect_azimuths_in_range(const std::string& csv, const std::string& what) {
  const auto rows = csv_rows(csv);
  EXPECT_GT(rows.size(), 1u) << what;
  if (rows.empty()) return 0;
  std::size_t checked = 0, columns = 0;
  for (std::size_t c = 0; c < rows[0].size(); ++c) {
    if (!is_azimuth_column(rows[0][c])) continue;
    ++columns;
    for (std::size_t r = 1; r < rows.size(); ++r) {
      if (c >= rows[r].size() || rows[r][c].empty()) continue;
      const std::string& cell = rows[r][c];
      const double v = std::stod(cell);
      EXPECT_GE(v, 0.0) << what << " line " << r + 1 << " " << rows[0][c] << " = " << cell;
      EXPECT_LT(v, 360.0) << what << " line " << r + 1 << " " << rows[0][c] << " = " << cell;
      EXPECT_NE(cell.rfind("360", 0), 0u) << what << " line " << r + 1 << " " << rows[0][c] << " = " << cell;
      EXPECT_NE(cell.rfind("-0", 0), 0u) << what << " line " << r + 1 << " " << rows[0][c] << " = " << cell;
      ++checked;
    }
  }
  EXPECT_GE(columns, 1u) << what << ": no azimuth column in " << csv.substr(0, csv.find('\n'));
  return checked;
}

}  // namespace

TEST(CliAngles, HeadingsOnA0DegreeCorridorNeverWrite360) {
  // Raw headings just either side of north, a still gyro: every method's heading is within a few
  // hundred-thousandths of a degree of 0 or 360, the case that wrote "360.0000".
  TempDir dir;
  std::string steps = "heading_deg,gyro_z_sum_deg,length_m\n";
  const double near_north[] = {359.99996, 0.00002, 359.99997, 359.99999, 0.00004, 359.99995, 359.99998, 0.00001};
  for (int k = 0; k < 40; ++k) steps += std::to_string(near_north[k % 8]) + ",0,0.7\n";
  write_file(dir.file("steps.csv"), steps);
  const auto r = run_cli("headings " + dir.file("steps.csv") + " --directions 0,90,180,270 --out " + dir.file("out.csv"));
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string out = read_file(dir.file("out.csv"));
  EXPECT_GE(expect_azimuths_in_range(out, "headings"), 40u * 3u);  // OHD, GHD, RKHD at least; LHD and KHD where fitted
  EXPECT_EQ(out.find(",360.0000"), std::string::npos) << out;
}

TEST(CliAngles, RunWritesEveryAzimuthInRange) {
  // A sample walk with a 0° corridor among the directions: steps.csv's raw heading and the five
  // methods' headings, and summary.json's azimuths.
  TempDir out;
  const std::string walk = std::string(HEADWAY_SOURCE_DIR) + "/sample_data/rectangle-3rd-floor/walk.txt";
  const auto r = run_cli("run " + walk + " --directions 0,90,180,270 --trajectory-format tum --out " + out.str());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_GT(expect_azimuths_in_range(read_file(out.file("steps.csv")), "steps.csv"), 100u);
  const auto s = nlohmann::json::parse(read_file(out.file("summary.json")));
  for (const auto& seg : s["segments"]) {
    for (const char* key : {"mean_heading_deg", "direction_deg"}) {
      if (!seg.contains(key) || seg[key].is_null()) continue;
      EXPECT_GE(seg[key].get<double>(), 0.0) << seg.dump();
      EXPECT_LT(seg[key].get<double>(), 360.0) << seg.dump();
    }
  }
  for (double d : s["options"]["directions_deg"].get<std::vector<double>>()) {
    EXPECT_GE(d, 0.0);
    EXPECT_LT(d, 360.0);
  }
}

TEST(CliAngles, NoTruthAfterTheStartSaysSoInsteadOfZero) {
  // Starting after the walk's last truth point leaves no truth point to score.
  TempDir out;
  const std::string walk = std::string(HEADWAY_SOURCE_DIR) + "/sample_data/rectangle-3rd-floor/walk.txt";
  const auto r = run_cli("run " + walk + " --directions 0,90,180,270 --pdr-start-time-s 100000 --out " + out.str());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("no truth point after the start"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("mean position error"), std::string::npos) << r.output;
  const auto s = nlohmann::json::parse(read_file(out.file("summary.json")));
  for (const char* m : {"ohd", "ghd", "lhd", "khd", "rkhd"}) {
    const auto& e = s["methods"][m]["position_error_m"];
    ASSERT_TRUE(e.is_object()) << m << ": " << s["methods"][m].dump();
    EXPECT_EQ(e["count"].get<int>(), 0) << m;
    EXPECT_TRUE(e["mean"].is_null()) << m << ": " << e.dump();
    EXPECT_TRUE(e["rmse"].is_null()) << m << ": " << e.dump();
    EXPECT_NE(e.value("note", "").find("nothing to average"), std::string::npos) << e.dump();
  }
}
