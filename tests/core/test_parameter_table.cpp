// SPDX-License-Identifier: GPL-3.0-or-later
// The parameter table: one row per option, its names and ranges, and the project file made from it.
#include <gtest/gtest.h>

#include <set>

#include "headway/pipeline/parameter_table.hpp"
#include "headway/pipeline/project.hpp"
#include "other_parameter_values.hpp"

using namespace headway;
using headway::test::every_parameter_changed;
using headway::test::other_value;

TEST(ParameterTable, EveryKeyIsASectionAndANameAndIsUnique) {
  std::set<std::string_view> keys, flags_seen;
  const std::set<std::string_view> sections = {"pdr", "methods", "rkhd", "mpf"};
  for (const ParameterRow& row : parameter_table()) {
    EXPECT_TRUE(keys.insert(row.key).second) << row.key << " twice";
    EXPECT_TRUE(sections.count(section_of(row))) << row.key;
    EXPECT_FALSE(row.help.empty()) << row.key;
    EXPECT_FALSE(row.label.empty()) << row.key;
    EXPECT_FALSE(row.group.empty()) << row.key;
    EXPECT_EQ(find_parameter(row.key), &row);
    EXPECT_EQ(find_parameter_by_flag(flag_name(row)), &row) << "the flags of two keys collide: " << flag_name(row);
    EXPECT_EQ(flag_name(row).find_first_of("._"), std::string::npos);
  }
  EXPECT_EQ(flag_name(*find_parameter("mpf.length_scale_sd")), "mpf-length-scale-sd");
  EXPECT_EQ(find_parameter("mpf.no_such"), nullptr);
}

TEST(ParameterTable, EveryDefaultIsInItsRange) {
  for (const ParameterRow& row : parameter_table()) {
    EXPECT_NO_THROW(check_parameter(row, row.get(Parameters{}))) << row.key << " = " << default_text(row);
    EXPECT_NO_THROW(check_parameter(row, other_value(row))) << row.key;
    EXPECT_NE(parameter_text(row, other_value(row)), default_text(row)) << row.key;
  }
}

TEST(ParameterTable, TextReadsBackToTheSameValue) {
  const Parameters changed = every_parameter_changed();
  for (const ParameterRow& row : parameter_table()) {
    const ParameterValue v = row.get(changed);
    EXPECT_EQ(parse_parameter(row, parameter_text(row, v)), v) << row.key << " = " << parameter_text(row, v);
  }
}

TEST(ParameterTable, ValuesOutsideTheRangeOrOfAnotherKindAreRefusedWithTheRange) {
  const ParameterRow& k = *find_parameter("pdr.step_k");
  EXPECT_EQ(std::get<double>(parse_parameter(k, "0.41")), 0.41);
  for (const char* bad : {"0", "-1", "2.5", "abc", "", "0.4x", "nan", "inf"}) {
    try {
      parse_parameter(k, bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const ParameterError& e) {
      EXPECT_NE(std::string(e.what()).find("must be (0, 2]"), std::string::npos) << e.what();
    }
  }
  const ParameterRow& n = *find_parameter("mpf.particles");
  EXPECT_THROW(parse_parameter(n, "10.5"), ParameterError);
  EXPECT_THROW(parse_parameter(n, "0"), ParameterError);
  EXPECT_EQ(std::get<double>(parse_parameter(n, "400")), 400.0);
  const ParameterRow& t = *find_parameter("mpf.track");
  EXPECT_THROW(parse_parameter(t, "median"), ParameterError);
  EXPECT_EQ(std::get<std::string>(parse_parameter(t, "lineage")), "lineage");
  const ParameterRow& on = *find_parameter("rkhd.smoother");
  EXPECT_EQ(std::get<bool>(parse_parameter(on, "off")), false);
  EXPECT_THROW(parse_parameter(on, "maybe"), ParameterError);
  const ParameterRow& src = *find_parameter("pdr.heading_source");  // optional: auto is unset
  EXPECT_TRUE(std::holds_alternative<std::monostate>(parse_parameter(src, "auto")));
  EXPECT_THROW(parse_parameter(k, "auto"), ParameterError);  // not optional
}

TEST(ParameterTable, EveryParameterSurvivesAProjectSaveAndLoad) {
  Project p;
  p.recording_path = "walk.txt";
  static_cast<Parameters&>(p) = every_parameter_changed();
  const Project q = project_from_json(project_to_json(p), "p.headway");
  for (const ParameterRow& row : parameter_table()) {
    EXPECT_EQ(row.get(q), row.get(p)) << row.key;
    EXPECT_NE(row.get(q), row.get(Parameters{})) << row.key;
  }
  EXPECT_TRUE(static_cast<const Parameters&>(q) == static_cast<const Parameters&>(p));
  // Each under its key: the file's section and name.
  const nlohmann::json j = nlohmann::json::parse(project_to_json(p));
  for (const ParameterRow& row : parameter_table()) {
    EXPECT_TRUE(j[std::string(section_of(row))].contains(std::string(name_of(row)))) << row.key;
  }
}

TEST(ParameterTable, JsonOfEveryParameterReadsBack) {
  const Parameters changed = every_parameter_changed();
  Parameters read;
  parameters_from_json(parameters_to_json(changed), read);
  EXPECT_TRUE(read == changed);
  EXPECT_THROW(parameters_from_json(nlohmann::json::parse(R"({"mpf": {"particles": "many"}})"), read), ParameterError);
  EXPECT_THROW(parameters_from_json(nlohmann::json::parse(R"({"mpf": 3})"), read), ParameterError);
}

TEST(ParameterTable, OptionsCompareByEveryField) {
  // Defaulted operator==: every field counts, so a PDR option can never be forgotten by same_pdr_inputs.
  for (const ParameterRow& row : parameter_table()) {
    Parameters p;
    set_parameter(row, p, other_value(row));
    EXPECT_FALSE(p == Parameters{}) << row.key;
    AnalysisOptions a, b;
    static_cast<Parameters&>(b) = p;
    EXPECT_EQ(same_pdr_inputs(a, b), section_of(row) != "pdr") << row.key;
  }
}
