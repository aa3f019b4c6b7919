// SPDX-License-Identifier: GPL-3.0-or-later
// Markers at the same place drawn once (DistinctMarks): repeats collapse, markers apart stay, what
// is dropped lies within the tolerance of what is kept, and a cut-back set is as if never longer.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "headway/widgets/distinct_marks.hpp"

namespace {

using headway::widgets::DistinctMarks;

TEST(DistinctMarks, RepeatedPlacesAreMarkedOnce) {
  const double x_px[] = {10.0, 40.0, 40.0, 90.5, 12.25, 300.0}, y_px[] = {5.0, 5.0, 60.0, 60.0, 200.0, 7.0};
  DistinctMarks m(0.5);
  for (int lap = 0; lap < 400; ++lap) {  // a loop walked 400 times, each time within 0.1 px
    for (int k = 0; k < 6; ++k) m.add(x_px[k] + 0.1 * std::sin(lap), y_px[k] + 0.1 * std::cos(lap));
  }
  EXPECT_LE(m.kept().size(), 6u * 4u);  // a place on a cell's corner may take its four cells
  DistinctMarks exact(0.5);
  for (int lap = 0; lap < 400; ++lap) {
    for (int k = 0; k < 6; ++k) exact.add(x_px[k], y_px[k]);
  }
  EXPECT_EQ(exact.kept(), (std::vector<std::size_t>{0, 1, 2, 3, 4, 5}));
}

TEST(DistinctMarks, MarksHalfAPixelApartAreAllKept) {
  DistinctMarks m(0.5);
  std::size_t n = 0;
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < 40; ++j, ++n) m.add(0.5 * i, 0.5 * j);
  }
  EXPECT_EQ(m.kept().size(), n);
}

TEST(DistinctMarks, WhatIsDroppedLiesWithinTheToleranceOfAMarkKept) {
  std::mt19937 rng(1);
  std::normal_distribution<double> jitter_px(0.0, 0.4);
  std::uniform_int_distribution<int> place(0, 49);
  std::vector<double> x, y;
  for (int i = 0; i < 20000; ++i) {  // fifty places, each visited again and again with a jitter
    const int p = place(rng);
    x.push_back(17.0 * p + jitter_px(rng));
    y.push_back(11.0 * (p % 7) + jitter_px(rng));
  }
  DistinctMarks m(0.5);
  std::vector<bool> kept(x.size(), false);
  for (std::size_t i = 0; i < x.size(); ++i) kept[i] = m.add(x[i], y[i]);
  EXPECT_LT(m.kept().size(), x.size() / 10);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (kept[i]) continue;
    double nearest = INFINITY;
    for (std::size_t k : m.kept()) {
      if (k < i) nearest = std::min(nearest, std::hypot(x[i] - x[k], y[i] - y[k]));
    }
    ASSERT_LE(nearest, 0.5) << i;
  }
}

TEST(DistinctMarks, GapsAreNotMarkedAndNoToleranceMarksEveryPoint) {
  DistinctMarks m(0.0);
  m.add(1.0, 1.0);
  m.add(1.0, 1.0);
  m.add(std::nan(""), 2.0);
  m.add(1.0, INFINITY);
  m.add(3.0, 1.0);
  EXPECT_EQ(m.kept(), (std::vector<std::size_t>{0, 1, 4}));
  EXPECT_EQ(m.size(), 5u);
}

TEST(DistinctMarks, CutBackThenAddedAgainIsAsIfNeverLonger) {
  std::mt19937 rng(4);
  std::uniform_int_distribution<int> place(0, 30);
  std::vector<double> x, y;
  for (int i = 0; i < 3000; ++i) {
    x.push_back(0.4 * place(rng));
    y.push_back(0.3 * place(rng));
  }
  DistinctMarks m(0.5);
  for (std::size_t i = 0; i < x.size(); ++i) m.add(x[i], y[i]);
  for (int trial = 0; trial < 50; ++trial) {
    const std::size_t count = std::uniform_int_distribution<std::size_t>(0, x.size())(rng);
    m.rewind(count);
    DistinctMarks fresh(0.5);
    for (std::size_t i = 0; i < count; ++i) fresh.add(x[i], y[i]);
    ASSERT_EQ(m.kept(), fresh.kept()) << count;
    for (std::size_t i = count; i < x.size(); ++i) {
      m.add(x[i], y[i]);
      fresh.add(x[i], y[i]);
    }
    ASSERT_EQ(m.kept(), fresh.kept()) << count;
  }
}

}  // namespace
