// SPDX-License-Identifier: GPL-3.0-or-later
// `live` against `serve-phone` on the loopback interface: a shared real recording replayed at 20x,
// streamed, saved and analysed; the saved recording holds the same samples, and its analysis is
// what `run` gives on it. With drops, repeats and late chunks the run still completes and says so.
#include <gtest/gtest.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "headway/io/read_recording.hpp"
#include "test_support.hpp"

using headway::test::read_file;
using headway::test::run_cli;
using headway::test::TempDir;

namespace {

// Starts serve-phone in the background on a free port; returns "127.0.0.1:PORT", or "" after 20 s.
std::string serve(const std::string& recording, const std::string& options, const TempDir& dir) {
  const std::string port_file = dir.file("address.txt");
  const std::string command = std::string(HEADWAY_CLI_PATH) + " serve-phone '" + recording + "' --port 0 --speed 20 " +
                              "--max-seconds 30 --max-requests 20000 " + options + " > '" + port_file + "' 2> '" +
                              dir.file("server.log") + "' &";
  if (std::system(command.c_str()) != 0) return {};
  for (int k = 0; k < 200; ++k) {
    const std::string text = read_file(port_file);
    if (text.find('\n') != std::string::npos) return text.substr(0, text.find('\n'));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return {};
}

nlohmann::json json_file(const std::string& path) { return nlohmann::json::parse(read_file(path)); }

}  // namespace

TEST(CliLive, TheStreamedRecordingHoldsTheSamplesAndItsAnalysisIsRuns) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  TempDir dir;
  const std::string recording = data + "/phyphox-hallway-loop";
  const std::string address = serve(recording, "", dir);
  ASSERT_FALSE(address.empty()) << read_file(dir.file("server.log"));
  // The hallway's own axes as its corridors, so that every heading method runs on both sides.
  const auto r = run_cli("live " + address + " --out " + dir.file("live") +
                         " --poll-ms 50 --idle-s 3 --max-seconds 25 --directions walk");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("live: t "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the walk ended: the phone stopped measuring"), std::string::npos) << r.output;

  const headway::Recording original = headway::read_recording(recording);
  const headway::Recording saved = headway::read_recording(dir.file("live/recording.csv"));
  const double origin = std::min({original.accel.front().t_s, original.gyro.front().t_s, original.mag.front().t_s});
  ASSERT_EQ(saved.accel.size(), original.accel.size());
  ASSERT_EQ(saved.gyro.size(), original.gyro.size());
  ASSERT_EQ(saved.mag.size(), original.mag.size());
  for (std::size_t k = 0; k < original.accel.size(); ++k) {
    ASSERT_NEAR(saved.accel[k].t_s, original.accel[k].t_s - origin, 1e-9) << k;
    ASSERT_EQ(saved.accel[k].x, original.accel[k].x) << k;
    ASSERT_EQ(saved.accel[k].z, original.accel[k].z) << k;
  }
  for (std::size_t k = 0; k < original.gyro.size(); ++k) ASSERT_EQ(saved.gyro[k].z, original.gyro[k].z) << k;
  for (std::size_t k = 0; k < original.mag.size(); ++k) ASSERT_EQ(saved.mag[k].y, original.mag[k].y) << k;

  const auto link = json_file(dir.file("live/link.json"));
  EXPECT_EQ(link["sensors"]["accelerometer"]["duplicates"], 0);
  EXPECT_EQ(link["sensors"]["accelerometer"]["gaps"], 0);
  EXPECT_NEAR(link["sensors"]["accelerometer"]["rate_hz"].get<double>(), 100.0, 5.0);

  const auto again = run_cli("run " + dir.file("live/recording.csv") + " --directions walk --out " + dir.file("run"));
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(read_file(dir.file("live/steps.csv")), read_file(dir.file("run/steps.csv")));
  const auto live_summary = json_file(dir.file("live/summary.json"));
  const auto run_summary = json_file(dir.file("run/summary.json"));
  ASSERT_TRUE(live_summary.contains("methods") && run_summary.contains("methods")) << live_summary.dump(2);
  EXPECT_EQ(live_summary["methods"], run_summary["methods"]);
  EXPECT_EQ(live_summary["rkhd"], run_summary["rkhd"]);
  EXPECT_EQ(live_summary["pdr"], run_summary["pdr"]);
  EXPECT_GT(live_summary["pdr"]["steps"].get<int>(), 100);
}

TEST(CliLive, DropsRepeatsAndLateChunksAreCountedAndTheRunCompletes) {
  HEADWAY_REQUIRE_SHARED_DATA(data);
  TempDir dir;
  const std::string address =
      serve(data + "/phyphox-hallway-loop", "--drop-every 9 --duplicate-every 5 --late-every 3", dir);
  ASSERT_FALSE(address.empty()) << read_file(dir.file("server.log"));
  const auto r = run_cli("live " + address + " --out " + dir.file("live") +
                         " --poll-ms 50 --idle-s 3 --max-seconds 25 --timeout-ms 300");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("live: link lost at"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("live: link back after"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("missed"), std::string::npos) << r.output;
  const auto link = json_file(dir.file("live/link.json"));
  const auto& acc = link["sensors"]["accelerometer"];
  EXPECT_GT(acc["duplicates"].get<int>(), 0) << link.dump(2);
  EXPECT_GT(acc["gaps"].get<int>(), 0) << link.dump(2);
  EXPECT_GT(acc["gap_s"].get<double>(), 0.5) << link.dump(2);
  EXPECT_EQ(acc["stale"], 0) << link.dump(2);
  EXPECT_GT(link["link_losses"].size(), 0u);
  EXPECT_GT(link["failed_requests"].get<int>(), 0);
  const auto summary = json_file(dir.file("live/summary.json"));
  EXPECT_GT(summary["pdr"]["steps"].get<int>(), 100);
}

TEST(CliLive, APhoneThatDoesNotAnswerIsSaidAndNothingHangs) {
  TempDir dir;
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = run_cli("live 127.0.0.1:9 --out " + dir.file("live") + " --idle-s 1 --timeout-ms 300");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("127.0.0.1:9: no answer from phyphox"), std::string::npos) << r.output;
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(10));
}
