// SPDX-License-Identifier: GPL-3.0-or-later
// headway-cli export, batch and the interchange formats, end to end with no display.
#include <gtest/gtest.h>

#include <QImage>
#include <QSet>
#include <array>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "headway/version.hpp"
#include "test_support.hpp"

using headway::test::read_file;
using headway::test::TempDir;
using headway::test::write_file;

namespace {
using Result = headway::test::CommandResult;
Result run_cli(const std::string& args) { return headway::test::run_cli_without_display(args); }
const std::string kSamples = std::string(HEADWAY_SOURCE_DIR) + "/sample_data";
const char* kFigures[] = {"trajectories", "headings", "kalman_covariance", "kalman_coefficients",
                          "corrections", "position_error", "signals", "rkhd_covariance", "rkhd_coefficients"};
std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}
}  // namespace

TEST(CliExport, EveryFigureInEveryFormatWithoutADisplay) {
  TempDir out;
  const Result r = run_cli("export " + kSamples + "/sessi-4th-floor/walk.txt --plan " + kSamples +
                           "/sessi-4th-floor/plan.json --out " + out.str() + " --formats png,pdf,svg --size 1000x700");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : kFigures) {
    const QImage img(QString::fromStdString(out.file(std::string(f) + ".png")));
    ASSERT_FALSE(img.isNull()) << f;
    EXPECT_EQ(img.width(), 1000) << f;
    EXPECT_EQ(img.height(), 700) << f;
    QSet<QRgb> colours;  // not blank: lines, text and fills of many colours
    for (int y = 0; y < img.height(); y += 7)
      for (int x = 0; x < img.width(); x += 7) colours.insert(img.pixel(x, y));
    EXPECT_GT(colours.size(), 20) << f;
    const std::string pdf = read_file(out.file(std::string(f) + ".pdf"));
    EXPECT_EQ(pdf.rfind("%PDF", 0), 0u) << f;
    const std::string svg = read_file(out.file(std::string(f) + ".svg"));
    EXPECT_GT(count(svg, "<path") + count(svg, "<polyline"), 20u) << f << ": SVG has vector content";
    if (std::string(f) != "trajectories") {  // only the map holds a bitmap: the floor image
      EXPECT_EQ(count(svg, "<image"), 0u) << f << ": SVG is vector, not an embedded bitmap";
      EXPECT_EQ(count(pdf, "/Subtype /Image"), 0u) << f << ": PDF is vector, not an embedded bitmap";
    }
  }
  const std::string html = read_file(out.file("report.html"));
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(count(html, "data:image/png;base64,"), 9u);
  EXPECT_NE(html.find("Position error at the reference points"), std::string::npos);
  EXPECT_NE(html.find("Heading error per corridor direction"), std::string::npos);
  EXPECT_GE(count(html, "<table"), 3u);
  EXPECT_NE(html.find(std::string("Made by Headway ") + headway::kVersionLine + ", commit " + headway::kGitCommit),
            std::string::npos);  // the build that made the report
  EXPECT_TRUE(std::filesystem::exists(out.file("summary.json")));  // and everything run writes
  EXPECT_TRUE(std::filesystem::exists(out.file("trajectories.geojson")));
}

TEST(CliExport, FromAProjectWithDpi) {
  TempDir dir;
  const std::string project = write_file(dir.file("p.headway"),
                                         R"({"format":"headway-project","version":1,"recording":{"path":")" + kSamples +
                                             R"(/rectangle-3rd-floor/walk.txt"},"directions_deg":[0,90,180,270]})");
  const Result r = run_cli("export --project " + project + " --out " + dir.file("out") + " --size 800x600 --dpi 150");
  ASSERT_EQ(r.status, 0) << r.output;
  const QImage img(QString::fromStdString(dir.file("out/headings.png")));
  EXPECT_EQ(img.width(), 800);
  EXPECT_EQ(img.height(), 600);
  EXPECT_NEAR(img.dotsPerMeterX() * 0.0254, 150.0, 1.0);
}

TEST(CliExport, BadOptionsExitWith2) {
  EXPECT_EQ(run_cli("export " + kSamples + "/rectangle-3rd-floor/walk.txt --out /tmp/x --formats gif").status, 2);
  EXPECT_EQ(run_cli("export " + kSamples + "/rectangle-3rd-floor/walk.txt --out /tmp/x --size 10x10").status, 2);
  EXPECT_EQ(run_cli("export --project /nonexistent.headway --out /tmp/x").status, 2);
}

TEST(CliBatch, SharedRecordingsSampleDataAndABrokenFile) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  TempDir dir;
  const std::string broken = write_file(dir.file("broken.txt"), "ACCE;0.01;100;0;0;9.8;3\nACCE;0.02;100.02;x;0;9.8;3\n");
  // The three recordings at the top of the shared folder (its bench/ set is evaluate's), the sample
  // walks and one broken file.
  const std::string shared = data + "/ipin2023-t3 " + data + "/msilc2020-site1-f1 " + data + "/phyphox-hallway-loop";
  const Result r = run_cli("batch " + shared + " " + kSamples + " " + broken + " --out " + dir.file("out"));
  EXPECT_EQ(r.status, 1) << r.output;  // not all succeeded
  EXPECT_NE(r.output.find("broken.txt:2: error"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("9 of 10 recordings succeeded"), std::string::npos) << r.output;
  const std::string csv = read_file(dir.file("out/batch.csv"));
  EXPECT_NE(csv.find("\nbroken,failed,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nphyphox-hallway-loop,ok,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nsessi-4th-floor_walk,ok,314,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nmean,"), std::string::npos) << csv;
  const std::string md = read_file(dir.file("out/batch.md"));
  // The sample walks (and the lesson walk) have plans beside, the IPIN log its .cal and the MS trace
  // its floor files: all but the phyphox loop have directions.
  EXPECT_NE(md.find("| **mean of 8** |"), std::string::npos) << md;
  EXPECT_TRUE(std::filesystem::exists(dir.file("out/sessi-4th-floor_walk/summary.json")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("out/IPIN2023_T3_TrainingTrial22_repetition01/steps.csv")));
}

TEST(CliBatch, AllSucceedingExitsWith0UsingOneWorker) {
  TempDir dir;
  const Result r = run_cli("batch " + kSamples + "/b-to-c-5th-floor/walk.txt " + kSamples +
                           "/c-to-b-5th-floor/walk.txt --directions 0,90,180,270 --jobs 1 --out " + dir.file("out"));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(read_file(dir.file("out/batch.md")).find("| **mean of 2** |"), std::string::npos);
}

TEST(CliInterchange, TumAndGeoJson) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  TempDir out;
  const Result r = run_cli("run " + data + "/ipin2023-t3/IPIN2023_T3_TrainingTrial22_repetition01.txt --out " +
                           out.str() + " --directions 339.264,69.264,159.264,249.264 --pdr-declination-deg 4 --trajectory-format tum");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* m : {"ohd", "ghd", "lhd", "khd"}) {
    std::istringstream in(read_file(out.file(std::string("trajectory_") + m + ".tum")));
    std::string line;
    std::size_t poses = 0;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream f(line);
      std::array<double, 8> v{};
      for (double& x : v) ASSERT_TRUE(static_cast<bool>(f >> x)) << line;
      EXPECT_NEAR(v[4] * v[4] + v[5] * v[5] + v[6] * v[6] + v[7] * v[7], 1.0, 1e-6);  // unit quaternion
      ++poses;
    }
    EXPECT_GT(poses, 100u) << m;
  }
  EXPECT_TRUE(std::filesystem::exists(out.file("truth.tum")));
  const auto geo = nlohmann::json::parse(read_file(out.file("trajectories.geojson")));
  ASSERT_EQ(geo["features"].size(), 6u);  // five methods and the truth
  const auto& first = geo["features"][5]["geometry"]["coordinates"][0];
  EXPECT_EQ(geo["features"][5]["properties"]["method"], "truth");
  EXPECT_NEAR(first[0].get<double>(), 11.111404024309, 1e-7);  // lon of the first reference point
  EXPECT_NEAR(first[1].get<double>(), 49.461282667648, 1e-7);  // lat
}
