// SPDX-License-Identifier: GPL-3.0-or-later
// The build's identity: --version on both programs, the version and commit in summary.json.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "headway/version.hpp"
#include "test_support.hpp"

using headway::test::read_file;
using headway::test::run_command;
using headway::test::TempDir;

namespace {
const std::string kSamples = std::string(HEADWAY_SOURCE_DIR) + "/sample_data";
}

TEST(Version, TheGeneratedHeaderNamesTheProjectVersionAndACommit) {
  EXPECT_EQ(std::string(headway::kVersion), HEADWAY_PROJECT_VERSION);
  const std::string commit = headway::kGitCommit;
  EXPECT_TRUE(commit == "unknown" || std::regex_match(commit, std::regex("[0-9a-f]{40}"))) << commit;
  EXPECT_EQ(std::string(headway::kVersionLine),
            std::string(headway::kVersion) + " (git " + headway::kGitDescribe + ")");
  if (commit != "unknown") {  // describe ends in the commit's abbreviation (or is a tag on it)
    EXPECT_NE(std::string(headway::kGitDescribe), "unknown");
  }
}

TEST(Version, CliPrintsItsVersionLine) {
  const auto r = run_command(std::string(HEADWAY_CLI_PATH) + " --version");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output, std::string("headway-cli ") + headway::kVersionLine + "\n");
}

TEST(Version, GuiPrintsItsVersionLine) {
  const auto r = run_command("QT_QPA_PLATFORM=offscreen " + std::string(HEADWAY_GUI_PATH) + " --version");
  ASSERT_EQ(r.status, 0) << r.output;
  // (Qt may add a note on stderr, e.g. about XDG_RUNTIME_DIR: the version is a line of its own)
  EXPECT_NE(("\n" + r.output).find(std::string("\nHeadway ") + headway::kVersionLine + "\n"), std::string::npos) << r.output;
}

TEST(Version, RunWritesTheVersionAndCommitIntoTheSummary) {
  TempDir out;
  const auto r = run_command(std::string(HEADWAY_CLI_PATH) + " run " + kSamples + "/circle-at-corner/walk.txt --plan " +
                             kSamples + "/circle-at-corner/plan.json --out " + out.str());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto s = nlohmann::json::parse(read_file(out.file("summary.json")));
  ASSERT_TRUE(s.contains("headway")) << s.dump(2);
  EXPECT_EQ(s["headway"]["version"], headway::kVersion);
  EXPECT_EQ(s["headway"]["commit"], headway::kGitCommit);
}
