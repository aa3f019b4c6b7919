// SPDX-License-Identifier: GPL-3.0-or-later
// The bash completion of headway-cli: commands, each command's options (read from its --help) and values.
#include <gtest/gtest.h>

#include "test_support.hpp"

using headway::test::run_command;
using headway::test::write_file;
using headway::test::TempDir;

namespace {
// The words bash would offer for the command line `words` (the last word is being completed).
std::string complete(const std::string& words) {
  TempDir dir;
  const std::string script = write_file(dir.file("complete.sh"),
      "source '" HEADWAY_COMPLETION_PATH "'\n"
      "COMP_WORDS=(" + words + ")\n"
      "COMP_CWORD=$(( ${#COMP_WORDS[@]} - 1 ))\n"
      "_headway_cli\n"
      "printf '%s\\n' \"${COMPREPLY[@]}\"\n");
  const auto r = run_command("cd '" + dir.str() + "' && bash --norc --noprofile '" + script + "'");
  EXPECT_EQ(r.status, 0) << r.output;
  return r.output;
}
const std::string kCli = std::string("'") + HEADWAY_CLI_PATH + "'";
}  // namespace

TEST(Completion, OffersTheCommandsOfTheUsage) {
  const std::string all = complete(kCli + " ''");
  for (const char* c : {"run\n", "export\n", "batch\n", "simulate\n", "calibrate\n", "new-project\n", "--version\n"}) {
    EXPECT_NE(all.find(c), std::string::npos) << c << " in\n" << all;
  }
  EXPECT_EQ(complete(kCli + " ru"), "run\n");
}

TEST(Completion, OffersACommandsOptionsFromItsHelp) {
  const std::string run = complete(kCli + " run walk.txt --p");
  EXPECT_NE(run.find("--plan\n"), std::string::npos) << run;
  EXPECT_NE(run.find("--profile\n"), std::string::npos) << run;
  EXPECT_EQ(run.find("--px-per-m"), std::string::npos) << run << ": plan-image's option, not run's";
  EXPECT_NE(complete(kCli + " plan-image p.json --p").find("--px-per-m\n"), std::string::npos);
}

TEST(Completion, OffersTheValuesOfAnOption) {
  EXPECT_EQ(complete(kCli + " run walk.txt --pdr-heading-source c"), "compass\n");
  // Every parameter with named values, from its help line: the parameter table's choices.
  EXPECT_EQ(complete(kCli + " run walk.txt --mpf-track l"), "lineage\n");
  EXPECT_EQ(complete(kCli + " evaluate set.csv --rkhd-smoother o"), "on\noff\n");
  // The advanced parameters too (listed by --help-all only).
  EXPECT_NE(complete(kCli + " run walk.txt --mpf-rec").find("--mpf-recovery-patience\n"), std::string::npos);
  EXPECT_EQ(complete(kCli + " run walk.txt --format ip"), "ipin\n");
  const std::string scenarios = complete(kCli + " simulate --scenario ''");
  EXPECT_NE(scenarios.find("rectangle"), std::string::npos) << scenarios;
}

TEST(Completion, OffersFilesForArguments) {
  EXPECT_EQ(complete(kCli + " run comp"), "complete.sh\n");
}
