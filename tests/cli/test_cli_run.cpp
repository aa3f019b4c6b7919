// SPDX-License-Identifier: GPL-3.0-or-later
// headway-cli end to end: run the real binary, check its files and exit status.
#include <gtest/gtest.h>

#include <filesystem>

#include <array>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "test_support.hpp"

using headway::test::read_file;
using headway::test::TempDir;
using headway::test::write_file;

namespace {
using Result = headway::test::CommandResult;
using headway::test::run_cli;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}
}  // namespace

TEST(CliRun, WritesStepsAndSummaryForARealRecording) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  TempDir out;
  const Result r = run_cli("run " + data + "/phyphox-hallway-loop --out " + out.str());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto lines = lines_of(read_file(out.file("steps.csv")));
  ASSERT_GT(lines.size(), 100u);
  EXPECT_EQ(lines[0].rfind("step,t_s,length_m,heading_raw_deg,gyro_z_sum_deg,x_m,y_m", 0), 0u) << lines[0];
  const auto summary = nlohmann::json::parse(read_file(out.file("summary.json")));
  EXPECT_EQ(summary["recording"]["format"], "phyphox");
  EXPECT_EQ(summary["pdr"]["steps"].get<std::size_t>(), lines.size() - 1);
  EXPECT_GT(summary["pdr"]["distance_m"].get<double>(), 85.0);  // 116 m walked; 94 m with the default K (its walker's K is 0.46)
  EXPECT_TRUE(summary["warnings"].is_array());
}

TEST(CliRun, DirectionsFromTheWalkItselfWithoutAPlan) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  TempDir out;
  const Result r = run_cli("run " + data + "/phyphox-hallway-loop --directions walk --out " + out.str());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto s = nlohmann::json::parse(read_file(out.file("summary.json")));
  const auto d = s["options"]["directions_deg"].get<std::vector<double>>();
  ASSERT_GE(d.size(), 4u);  // at least the loop's two axes, each with its opposite
  for (std::size_t k = 0; k + 1 < d.size(); k += 2) EXPECT_NEAR(std::fmod(d[k + 1] - d[k] + 360.0, 360.0), 180.0, 1e-9);
  // The hallway's long axis, about 28° / 208° on this walk, is among them.
  bool long_axis = false;
  for (double v : d) long_axis = long_axis || std::abs(v - 28.0) < 5.0 || std::abs(v - 208.0) < 5.0;
  EXPECT_TRUE(long_axis);
  for (const char* m : {"ohd", "ghd", "lhd", "khd", "rkhd"}) {
    EXPECT_GE(s["methods"][m]["end_to_start_m"].get<double>(), 0.0) << m;
  }
  // A loop: snapping to its own axes closes it better than the raw heading.
  EXPECT_LT(s["methods"]["ghd"]["end_to_start_m"].get<double>(), s["methods"]["ohd"]["end_to_start_m"].get<double>());
}

TEST(CliRun, OptionsChangeTheResult) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  TempDir out;
  const std::string log = data + "/ipin2023-t3/IPIN2023_T3_TrainingTrial22_repetition01.txt";
  ASSERT_EQ(run_cli("run " + log + " --out " + out.file("a")).status, 0);
  ASSERT_EQ(run_cli("run " + log + " --out " + out.file("b") + " --pdr-step-k 0.9 --pdr-heading-source compass "
                    "--pdr-declination-deg 4 --pdr-start-x-m 1 --pdr-start-y-m 2 --pdr-start-time-s 100")
                .status,
            0);
  const auto a = nlohmann::json::parse(read_file(out.file("a/summary.json")));
  const auto b = nlohmann::json::parse(read_file(out.file("b/summary.json")));
  EXPECT_EQ(b["pdr"]["heading_source"], "compass");
  EXPECT_DOUBLE_EQ(b["pdr"]["start"]["x_m"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(b["pdr"]["start"]["t_s"].get<double>(), 100.0);
  EXPECT_LT(b["pdr"]["steps_after_start"].get<int>(), a["pdr"]["steps_after_start"].get<int>());
}

TEST(CliRun, BadInputExitsWithStatus2AndAMessage) {
  TempDir dir;
  const auto bad = write_file(dir.file("bad.txt"), "ACCE;0.01;100;0;0;9.8;3\nACCE;0.02;100.02;x;0;9.8;3\n");
  const Result r = run_cli("run " + bad + " --out " + dir.file("out"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("bad.txt:2: error: ACCE field 3: not a number: 'x'"), std::string::npos) << r.output;
}

TEST(CliRun, UsageErrorsExitWith2) {
  EXPECT_EQ(run_cli("run").status, 2);
  EXPECT_EQ(run_cli("run x.txt").status, 2);  // no --out
  EXPECT_EQ(run_cli("frobnicate").status, 2);
  const Result r = run_cli("run x.txt --out /tmp/x --pdr-step-k abc");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--pdr-step-k: must be (0, 2], not 'abc'"), std::string::npos) << r.output;
  // The option's old name still works, with a warning naming the new one.
  const Result old = run_cli("run x.txt --out /tmp/x --step-k abc");
  EXPECT_EQ(old.status, 2);
  EXPECT_NE(old.output.find("warning: --step-k is now --pdr-step-k"), std::string::npos) << old.output;
  EXPECT_NE(old.output.find("--step-k: must be (0, 2], not 'abc'"), std::string::npos) << old.output;
  EXPECT_EQ(run_cli("run x.txt --out /tmp/x --bogus 1").status, 2);
}

TEST(CliRun, HugePagesChangeNoOutput) {
  // headway-cli re-executes itself with glibc.malloc.hugetlb=1 (app/cli/huge_pages.hpp) unless
  // HEADWAY_HUGE_PAGES=0: the outputs must be the same bytes either way.
  const std::string walk = std::string(HEADWAY_SOURCE_DIR) + "/sample_data/rectangle-3rd-floor/walk.txt";
  TempDir on, off;
  const auto a = headway::test::run_command("env -u HEADWAY_HUGE_PAGES " + std::string(HEADWAY_CLI_PATH) + " run " + walk +
                                            " --directions 0,90,180,270 --out " + on.str());
  const auto b = headway::test::run_command("env HEADWAY_HUGE_PAGES=0 " + std::string(HEADWAY_CLI_PATH) + " run " + walk +
                                            " --directions 0,90,180,270 --out " + off.str());
  ASSERT_EQ(a.status, 0) << a.output;
  ASSERT_EQ(b.status, 0) << b.output;
  EXPECT_EQ(a.output.substr(0, a.output.find(" -> ")), b.output.substr(0, b.output.find(" -> ")));
  for (const char* f : {"steps.csv", "kf_trace.csv", "rkhd_trace.csv", "trajectories.geojson"}) {
    EXPECT_EQ(read_file(on.file(f)), read_file(off.file(f))) << f;
  }
  // And the re-executed program still has its arguments: a usage error is still one.
  EXPECT_EQ(run_cli("run --bogus 1").status, 2);
}

TEST(CliRun, RkhdTraceHasTheFiltersStateAtEveryStep) {
  TempDir out;
  const std::string walk = std::string(HEADWAY_SOURCE_DIR) + "/sample_data/rectangle-3rd-floor/walk.txt";
  ASSERT_EQ(run_cli("run " + walk + " --directions 0,90,180,270 --out " + out.str()).status, 0);
  const auto steps = lines_of(read_file(out.file("steps.csv")));
  const auto trace = lines_of(read_file(out.file("rkhd_trace.csv")));
  ASSERT_EQ(trace[0], "step,h_deg,a_deg,b_deg,c_deg,d_deg,e_deg,p_h,p_a,p_b,p_c,p_d,p_e");
  ASSERT_EQ(trace.size(), steps.size());  // a header and a row per step in both
  // The heading column is RKHD's heading (steps.csv's rkhd_deg); the variances are positive.
  const auto column = [](const std::string& header, const std::string& name) {
    std::size_t k = 0;
    for (std::size_t p = 0; p < header.find(name); ++p) k += header[p] == ',';
    return k;
  };
  const auto cell = [](const std::string& row, std::size_t k) {
    std::size_t p = 0;
    for (std::size_t i = 0; i < k; ++i) p = row.find(',', p) + 1;
    return std::stod(row.substr(p, row.find(',', p) - p));
  };
  const std::size_t rkhd = column(steps[0], "rkhd_deg");
  for (std::size_t i = 1; i < trace.size(); ++i) {
    EXPECT_NEAR(cell(trace[i], 1), cell(steps[i], rkhd), 1e-3) << i;
    for (std::size_t j = 7; j < 13; ++j) EXPECT_GT(cell(trace[i], j), 0.0) << i;
  }
}

TEST(CliRun, TheRetiredRuleBasedRkhdsOptionsAreRefusedWithTheReason) {
  TempDir out;
  const std::string walk = std::string(HEADWAY_SOURCE_DIR) + "/sample_data/rectangle-3rd-floor/walk.txt";
  const Result model = run_cli("run " + walk + " --directions 0,90,180,270 --rkhd-model rules --out " + out.str());
  EXPECT_EQ(model.status, 2);
  EXPECT_NE(model.output.find("--rkhd-model: RKHD's rule-based model was retired (the filter is RKHD); drop the option"),
            std::string::npos)
      << model.output;
  EXPECT_FALSE(std::filesystem::exists(out.file("summary.json")));
  const Result option = run_cli("new-project " + walk + " --rkhd-support-sd-deg 4 --out " + out.file("p.headway"));
  EXPECT_EQ(option.status, 2);
  EXPECT_NE(option.output.find("--rkhd-support-sd-deg: an option of RKHD's rule-based model, which was retired"),
            std::string::npos)
      << option.output;
}

TEST(CliRun, HeadingMethodsOnARealRecording) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  TempDir out;
  // docs/results.md's "Beyond the paper" measures with Weinberg's K = 0.45 and every step a stride.
  const Result r = run_cli("run " + data + "/ipin2023-t3/IPIN2023_T3_TrainingTrial22_repetition01.txt --out " +
                           out.str() + " --directions 339.264,69.264,159.264,249.264 --pdr-declination-deg 4 --pdr-step-k 0.45"
                           " --pdr-min-stride-amplitude-ratio 0 --pdr-step-length-model weinberg");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto lines = lines_of(read_file(out.file("steps.csv")));
  EXPECT_EQ(lines[0],
            "step,t_s,length_m,heading_raw_deg,gyro_z_sum_deg,x_m,y_m,turning,ohd_deg,ghd_deg,lhd_deg,khd_deg,"
            "lhd_delta_deg,khd_delta_deg,x_ohd_m,y_ohd_m,x_ghd_m,y_ghd_m,x_lhd_m,y_lhd_m,x_khd_m,y_khd_m,"
            "rkhd_deg,rkhd_delta_deg,x_rkhd_m,y_rkhd_m");
  const auto trace = lines_of(read_file(out.file("kf_trace.csv")));
  ASSERT_GT(trace.size(), 10u);
  EXPECT_EQ(trace[0].rfind("segment,step,update,p_a,p_b,p_c,p_d,p_e,innovation_deg", 0), 0u);
  const auto s = nlohmann::json::parse(read_file(out.file("summary.json")));
  for (const char* m : {"ohd", "ghd", "lhd", "khd", "rkhd"}) {
    const auto& e = s["methods"][m]["position_error_m"];
    EXPECT_EQ(e["count"].get<int>(), 11) << m;  // 12 marks; the one the walk starts from is not scored
    EXPECT_LE(e["min"].get<double>(), e["mean"].get<double>());
    EXPECT_LE(e["mean"].get<double>(), e["max"].get<double>());
    EXPECT_LE(e["p75"].get<double>(), e["max"].get<double>());
    EXPECT_TRUE(s["methods"][m]["heading_error_per_segment"].is_array());
  }
  EXPECT_EQ(s["parameters"]["methods"]["train_steps"], 10);
  EXPECT_GT(s["rkhd"]["updates"].get<int>(), 20);
  EXPECT_GT(s["rkhd"]["nis_mean"].get<double>(), 0.0);
  // The measured result on this walk (docs/results.md, "Beyond the paper: RKHD measured"): RKHD level
  // with GHD (whose corridors were surveyed from the walk's own marks) and well under the raw
  // heading's error; without the gyro carrying its heading it is no better than the raw heading.
  const auto mean = [](const nlohmann::json& j, const char* m) { return j["methods"][m]["position_error_m"]["mean"].get<double>(); };
  EXPECT_LT(mean(s, "rkhd"), 1.1 * mean(s, "ghd"));
  EXPECT_LT(mean(s, "rkhd"), 0.6 * mean(s, "ohd"));
  EXPECT_TRUE(s["parameters"]["rkhd"]["gyro_propagation"].get<bool>());
  TempDir off;
  ASSERT_EQ(run_cli("run " + data + "/ipin2023-t3/IPIN2023_T3_TrainingTrial22_repetition01.txt --out " + off.str() +
                    " --directions 339.264,69.264,159.264,249.264 --pdr-declination-deg 4 --pdr-step-k 0.45 --rkhd-gyro-propagation off"
                    " --pdr-min-stride-amplitude-ratio 0 --pdr-step-length-model weinberg")
                .status,
            0);
  const auto s_off = nlohmann::json::parse(read_file(off.file("summary.json")));
  EXPECT_FALSE(s_off["parameters"]["rkhd"]["gyro_propagation"].get<bool>());
  EXPECT_GT(mean(s_off, "rkhd"), 1.5 * mean(s, "rkhd"));
  EXPECT_GT(mean(s_off, "rkhd"), 0.9 * mean(s, "ohd"));
  EXPECT_EQ(mean(s_off, "ghd"), mean(s, "ghd"));  // the paper's methods do not change
  EXPECT_EQ(run_cli("run " + data + "/ipin2023-t3/IPIN2023_T3_TrainingTrial22_repetition01.txt --out " + off.str() +
                    " --directions 0 --rkhd-gyro-propagation maybe")
                .status,
            2);
  const Result model = run_cli("run " + data + "/ipin2023-t3/IPIN2023_T3_TrainingTrial22_repetition01.txt --out " + off.str() +
                               " --pdr-step-length-model kim");
  EXPECT_EQ(model.status, 2);
  EXPECT_NE(model.output.find("--pdr-step-length-model: must be excursion|weinberg, not 'kim'"), std::string::npos) << model.output;
  const Result pause = run_cli("run " + data + "/ipin2023-t3/IPIN2023_T3_TrainingTrial22_repetition01.txt --out " + off.str() +
                               " --rkhd-pause-after-s -2");
  EXPECT_EQ(pause.status, 2);
  EXPECT_NE(pause.output.find("--rkhd-pause-after-s: must be 0 to 600, not '-2'"), std::string::npos) << pause.output;
  const Result ramp = run_cli("run " + data + "/ipin2023-t3/IPIN2023_T3_TrainingTrial22_repetition01.txt --out " + off.str() +
                              " --pdr-stride-ramp 1");
  EXPECT_EQ(ramp.status, 2);
  EXPECT_NE(ramp.output.find("--pdr-stride-ramp: must be [0, 1), not '1'"), std::string::npos) << ramp.output;
  const Result period = run_cli("run " + data + "/ipin2023-t3/IPIN2023_T3_TrainingTrial22_repetition01.txt --out " + off.str() +
                                " --pdr-min-stride-period-ratio 1.2");
  EXPECT_EQ(period.status, 2);
  EXPECT_NE(period.output.find("--pdr-min-stride-period-ratio: must be [0, 1), not '1.2'"), std::string::npos) << period.output;
}

TEST(CliHeadings, WritesTheSpecifiedColumns) {
  TempDir dir;
  std::string csv = "step,heading_deg,gyro_z_sum_deg,length_m,extra\n";
  for (int i = 0; i < 14; ++i) {
    csv += std::to_string(i) + ',' + (i % 2 ? "358" : "3") + ',' + (i == 12 ? "40" : "0.5") + ",0.7,x\n";
  }
  write_file(dir.file("steps.csv"), csv);
  const Result r = run_cli("headings " + dir.file("steps.csv") + " --directions 0,90,180,270 --out " +
                           dir.file("out.csv"));
  ASSERT_EQ(r.status, 0) << r.output;
  const auto lines = lines_of(read_file(dir.file("out.csv")));
  ASSERT_EQ(lines.size(), 15u);
  EXPECT_EQ(lines[0],
            "step,turning,ohd_deg,ghd_deg,lhd_deg,khd_deg,lhd_delta_deg,khd_delta_deg,x_ohd_m,y_ohd_m,x_ghd_m,"
            "y_ghd_m,x_lhd_m,y_lhd_m,x_khd_m,y_khd_m,rkhd_deg,rkhd_delta_deg,x_rkhd_m,y_rkhd_m");
  EXPECT_EQ(lines[1].rfind("0,0,3.0000,0.0000,3.0000,3.0000,,,", 0), 0u) << lines[1];  // no correction yet
  EXPECT_EQ(lines[13].rfind("12,1,3.0000,3.0000,3.0000,3.0000,,,", 0), 0u) << lines[13];  // turning
  // step 9 is the 10th training step: LHD and KHD corrected (their deltas, columns 7 and 8, filled)
  std::istringstream cells(lines[10]);
  std::vector<std::string> c;
  for (std::string f; std::getline(cells, f, ',');) c.push_back(f);
  ASSERT_GE(c.size(), 8u);
  EXPECT_FALSE(c[6].empty()) << lines[10];
  EXPECT_FALSE(c[7].empty()) << lines[10];
}

TEST(CliHeadings, BadInputExitsWith2) {
  TempDir dir;
  write_file(dir.file("nohead.csv"), "step,gyro_z_sum_deg\n0,1\n");
  write_file(dir.file("nan.csv"), "heading_deg,gyro_z_sum_deg\n10,1\nabc,2\n");
  write_file(dir.file("ok.csv"), "heading_deg,gyro_z_sum_deg\n10,1\n");
  Result r = run_cli("headings " + dir.file("nohead.csv") + " --directions 0 --out " + dir.file("o.csv"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("no 'heading_deg' column"), std::string::npos) << r.output;
  r = run_cli("headings " + dir.file("nan.csv") + " --directions 0 --out " + dir.file("o.csv"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("nan.csv:3"), std::string::npos) << r.output;
  r = run_cli("headings " + dir.file("ok.csv") + " --directions , --out " + dir.file("o.csv"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("empty"), std::string::npos) << r.output;
  r = run_cli("headings " + dir.file("ok.csv") + " --directions 0,360 --out " + dir.file("o.csv"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("outside [0, 360)"), std::string::npos) << r.output;
  r = run_cli("headings " + dir.file("ok.csv") + " --directions 0,x --out " + dir.file("o.csv"));
  EXPECT_EQ(r.status, 2);
}

TEST(CliCalibrate, FitsAProfileThatRunUses) {
  TempDir dir;
  const std::string walk = std::string(HEADWAY_SOURCE_DIR) + "/sample_data/rectangle-3rd-floor/walk.txt";
  Result r = run_cli("calibrate " + walk + " --out " + dir.file("walker.json") + " --name tester");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto profile = nlohmann::json::parse(read_file(dir.file("walker.json")));
  EXPECT_EQ(profile["format"], "headway-walker");
  EXPECT_NEAR(profile["step_k"].get<double>(), 0.45, 0.03);  // the simulated walker's own K (SimScenario::step_k)
  r = run_cli("run " + walk + " --profile " + dir.file("walker.json") + " --out " + dir.file("out"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(run_cli("run " + walk + " --profile " + dir.file("walker.json") + " --pdr-step-k 0.5 --out " + dir.file("o2")).status, 2);
  write_file(dir.file("notruth.csv"), "t_s,acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z\n0,0,0,9.8,0,0,0\n0.01,0,0,9.8,0,0,0\n");
  r = run_cli("calibrate " + dir.file("notruth.csv") + " --out " + dir.file("p.json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("at least two truth points"), std::string::npos) << r.output;
}
