// SPDX-License-Identifier: GPL-3.0-or-later
// The methods as data: a row per method, in kMethods order, each name read back, each colour its own.
#include <gtest/gtest.h>

#include <set>

#include "headway/pipeline/method_registry.hpp"

using namespace headway;

TEST(MethodRegistry, EveryMethodHasOneRowInOrder) {
  ASSERT_EQ(method_registry().size(), kMethodCount);
  std::set<std::uint32_t> colours;
  std::set<std::string_view> names;
  for (std::size_t k = 0; k < kMethodCount; ++k) {
    const MethodInfo& i = method_registry()[k];
    EXPECT_EQ(i.id, kMethods[k]);
    EXPECT_EQ(&method_info(i.id), &i);
    EXPECT_EQ(parse_method(i.name), i.id);
    EXPECT_EQ(std::string_view(to_string(i.id)), i.name);
    EXPECT_TRUE(colours.insert(i.rgb).second) << i.name << ": a colour of its own";
    EXPECT_TRUE(names.insert(i.name).second);
    EXPECT_NE(i.result, nullptr);
  }
  EXPECT_EQ(paper_methods(), (std::vector<Method>{Method::ohd, Method::ghd, Method::lhd, Method::khd}));
  EXPECT_EQ(method_names(), "ohd, ghd, lhd, khd, rkhd, mpf");
  EXPECT_EQ(method_names(true), "ohd, ghd, lhd, khd, rkhd");  // MPF walks another method's heading
  EXPECT_FALSE(parse_mpf_heading_source("mpf"));
  EXPECT_FALSE(parse_method("MPF"));
}

TEST(MethodRegistry, AnAnalysisResultIsTheMethodsOwnField) {
  Analysis a;
  a.rkhd.end_to_start_m = 4.0;
  a.mpf.end_to_start_m = 7.0;
  EXPECT_EQ(a.result(Method::rkhd).end_to_start_m, 4.0);
  EXPECT_EQ(a.result(Method::mpf).end_to_start_m, 7.0);
  EXPECT_EQ(&a.result(Method::ohd), &a.ohd);
}
