// SPDX-License-Identifier: GPL-3.0-or-later
// A series reduced to what a line through it draws in each column of pixels (ColumnEnvelope): each
// column keeps its first, lowest, highest and last point, in order, and nothing else; a column of
// four points or fewer keeps them all; a gap cuts the line and is kept once.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <vector>

#include "headway/widgets/column_envelope.hpp"

namespace {

using headway::widgets::column_envelope;

constexpr double kGap = std::numeric_limits<double>::quiet_NaN();

TEST(ColumnEnvelope, EachColumnKeepsItsFirstLowestHighestAndLast) {
  std::mt19937 rng(3);
  std::normal_distribution<double> turn_deg(0.0, 40.0);
  std::vector<double> key_px, value;
  double heading = 0.0;
  for (int i = 0; i < 40000; ++i) {  // thirty steps a pixel, a heading turning at random
    key_px.push_back(0.033 * i + 0.2);
    heading += turn_deg(rng);
    value.push_back(heading);
  }
  const std::vector<std::size_t> kept = column_envelope(key_px, value);
  ASSERT_TRUE(std::is_sorted(kept.begin(), kept.end()));
  ASSERT_EQ(std::adjacent_find(kept.begin(), kept.end()), kept.end());
  std::map<int, std::vector<std::size_t>> by_column, kept_by_column;
  for (std::size_t i = 0; i < key_px.size(); ++i) by_column[static_cast<int>(std::floor(key_px[i]))].push_back(i);
  for (std::size_t i : kept) kept_by_column[static_cast<int>(std::floor(key_px[i]))].push_back(i);
  ASSERT_EQ(kept_by_column.size(), by_column.size());
  for (const auto& [column, points] : by_column) {
    const auto& k = kept_by_column[column];
    const auto [lo, hi] = std::minmax_element(points.begin(), points.end(),
                                              [&](std::size_t a, std::size_t b) { return value[a] < value[b]; });
    std::vector<std::size_t> want{points.front(), *lo, *hi, points.back()};
    std::sort(want.begin(), want.end());
    want.erase(std::unique(want.begin(), want.end()), want.end());
    EXPECT_EQ(k, want) << "column " << column;
  }
  EXPECT_LE(kept.size(), 4 * by_column.size());
}

TEST(ColumnEnvelope, ColumnsOfFourPointsOrFewerKeepThemAll) {
  std::vector<double> key_px, value;
  for (int i = 0; i < 1000; ++i) {
    key_px.push_back(0.26 * i);  // three or four points a column
    value.push_back(std::sin(0.1 * i));
  }
  EXPECT_EQ(column_envelope(key_px, value).size(), key_px.size());
  key_px.clear();
  value.clear();
  for (int i = 0; i < 1000; ++i) {
    key_px.push_back(0.19 * i);  // five or six: reduced
    value.push_back(std::sin(0.1 * i));
  }
  EXPECT_LT(column_envelope(key_px, value).size(), key_px.size());
}

TEST(ColumnEnvelope, AGapCutsTheColumnAndIsKeptOnce) {
  // One column: a rising run, a gap (two NaN), a falling run; then a column with a lone point.
  const std::vector<double> key_px{0.1, 0.2, 0.3, 0.4, 0.5, 0.55, 0.6, 0.65, 0.7, 0.8, 0.9, 0.95, 1.5};
  const std::vector<double> value{1.0, 2.0, 3.0, 4.0, 5.0, kGap, kGap, 9.0, 8.0, 7.0, 6.0, 5.0, 1.0};
  const std::vector<std::size_t> kept = column_envelope(key_px, value);
  // the first run: first/lowest 0, highest/last 4; one gap; the second run: first/highest 7,
  // lowest/last 11; the lone point
  EXPECT_EQ(kept, (std::vector<std::size_t>{0, 4, 5, 7, 11, 12}));
}

TEST(ColumnEnvelope, LeadingGapsAreNotKept) {
  const std::vector<double> key_px{0.0, 0.1, 0.2, 0.3};
  const std::vector<double> value{kGap, 1.0, kGap, 2.0};
  EXPECT_EQ(column_envelope(key_px, value), (std::vector<std::size_t>{1, 2, 3}));
}

}  // namespace
