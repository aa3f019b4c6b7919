// SPDX-License-Identifier: GPL-3.0-or-later
// The parameter table on the command line: every parameter accepted by its flag, written to
// summary.json under its key, listed by `headway-cli parameters` and `run --help-all`.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "headway/pipeline/parameter_table.hpp"
#include "other_parameter_values.hpp"
#include "test_support.hpp"

using namespace headway;
using headway::test::other_value;
using headway::test::read_file;
using headway::test::run_cli;
using headway::test::TempDir;

namespace {
// A JSON value of the summary as the table's value.
ParameterValue value_of(const nlohmann::json& v) {
  if (v.is_null()) return {};
  if (v.is_boolean()) return v.get<bool>();
  if (v.is_string()) return v.get<std::string>();
  return v.get<double>();
}
}  // namespace

TEST(CliParameters, EveryParameterIsTakenByItsFlagAndWrittenUnderItsKey) {
  TempDir dir;
  std::string flags;
  for (const ParameterRow& row : parameter_table()) {
    flags += " --" + flag_name(row) + " " + parameter_text(row, other_value(row));
  }
  const std::string walk = std::string(HEADWAY_SOURCE_DIR) + "/sample_data/rectangle-3rd-floor/walk.txt";
  const auto r = run_cli("run " + walk + " --directions 0,90,180,270 --out " + dir.str() + flags);
  ASSERT_EQ(r.status, 0) << r.output;
  const auto summary = nlohmann::json::parse(read_file(dir.file("summary.json")));
  const nlohmann::json& p = summary["parameters"];
  std::size_t checked = 0;
  for (const ParameterRow& row : parameter_table()) {
    const nlohmann::json& v = p[std::string(section_of(row))][std::string(name_of(row))];
    EXPECT_EQ(value_of(v), other_value(row)) << row.key << " = " << v.dump();
    ++checked;
  }
  EXPECT_EQ(checked, parameter_table().size());
  EXPECT_EQ(r.output.find("warning: --"), std::string::npos) << "no old names were given: " << r.output;
}

TEST(CliParameters, TheListAndTheHelpNameEveryParameter) {
  const auto list = run_cli("parameters --format json");
  ASSERT_EQ(list.status, 0) << list.output;
  const auto rows = nlohmann::json::parse(list.output);
  ASSERT_EQ(rows.size(), parameter_table().size());
  const auto help = run_cli("run --help-all");
  const auto short_help = run_cli("run --help");
  ASSERT_EQ(help.status, 0);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ParameterRow& row = parameter_table()[i];
    EXPECT_EQ(rows[i]["key"], std::string(row.key));
    EXPECT_EQ(rows[i]["flag"], "--" + flag_name(row));
    EXPECT_EQ(rows[i]["default"], default_text(row));
    EXPECT_NE(help.output.find("  --" + flag_name(row) + " "), std::string::npos) << row.key;
    EXPECT_EQ(short_help.output.find("  --" + flag_name(row) + " ") != std::string::npos, !row.advanced) << row.key;
  }
  EXPECT_NE(short_help.output.find("--help-all lists them"), std::string::npos);
}

TEST(CliParameters, ASweepTakesAKeyAndChecksItsRange) {
  TempDir dir;
  const std::string walk = std::string(HEADWAY_SOURCE_DIR) + "/sample_data/rectangle-3rd-floor/walk.txt";
  const auto r = run_cli("evaluate " + walk + " --directions 0,90,180,270 --out " + dir.file("o") +
                         " --no-report --methods ohd --sweep pdr.step_k=5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--sweep pdr.step_k: must be (0, 2], not '5'"), std::string::npos) << r.output;
  const auto choice = run_cli("evaluate " + walk + " --out " + dir.file("o") + " --sweep mpf.track=1");
  EXPECT_EQ(choice.status, 2);
  EXPECT_NE(choice.output.find("'mpf.track' is not a numeric parameter"), std::string::npos) << choice.output;
}

TEST(CliParameters, TheDocsTableIsUpToDate) {
  const auto table = run_cli("parameters --format markdown");
  ASSERT_EQ(table.status, 0);
  const std::string cli_md = read_file(std::string(HEADWAY_SOURCE_DIR) + "/docs/cli.md");
  EXPECT_NE(cli_md.find("<!-- parameters:begin -->\n" + table.output + "<!-- parameters:end -->"), std::string::npos)
      << "docs/cli.md's parameter table is stale: run scripts/make-man-pages";
}
