// SPDX-License-Identifier: GPL-3.0-or-later
// The map's polylines decimated to a pixel tolerance (PolylineDecimator): what is dropped stays
// within the tolerance of what is drawn, straight runs collapse, corners above it stay, and the
// incremental and rewound decimations are the whole one's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <span>
#include <vector>

#include "headway/widgets/polyline_decimator.hpp"

namespace {

using headway::widgets::decimate_polyline;
using headway::widgets::PolylineDecimator;

struct Polyline {
  std::vector<double> x_px, y_px;
  void add(double x, double y) {
    x_px.push_back(x);
    y_px.push_back(y);
  }
};

double distance_to_segment_px(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
  const double t = len2 > 0.0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(ax + t * dx - px, ay + t * dy - py);
}

// Every point dropped lies within the tolerance of the segment drawn across it; the ends are kept.
void expect_within_tolerance(const Polyline& p, const std::vector<std::size_t>& kept, double tolerance_px) {
  ASSERT_FALSE(kept.empty());
  EXPECT_EQ(kept.front(), 0u);
  EXPECT_EQ(kept.back(), p.x_px.size() - 1);
  for (std::size_t k = 1; k < kept.size(); ++k) {
    ASSERT_LT(kept[k - 1], kept[k]);
    const std::size_t a = kept[k - 1], b = kept[k];
    for (std::size_t i = a + 1; i < b; ++i) {
      const double d = distance_to_segment_px(p.x_px[i], p.y_px[i], p.x_px[a], p.y_px[a], p.x_px[b], p.y_px[b]);
      ASSERT_LE(d, tolerance_px * (1.0 + 1e-9)) << "point " << i << " between " << a << " and " << b;
    }
  }
}

// A walk as the map draws one: steps of a few pixels, the heading wandering, now and then a turn
// or a halt, sometimes a step back.
Polyline walk(std::uint32_t seed, std::size_t steps, double step_px) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> wobble_rad(0.0, 0.05);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Polyline p;
  double x = 0.0, y = 0.0, heading = 0.0;
  p.add(x, y);
  for (std::size_t i = 0; i < steps; ++i) {
    heading += wobble_rad(rng);
    const double r = u(rng);
    if (r < 0.02) heading += (u(rng) < 0.5 ? 0.5 : -0.5) * std::numbers::pi;  // a corner
    const double len = r < 0.05 ? 0.0 : r < 0.07 ? -0.5 * step_px : step_px * (0.8 + 0.4 * u(rng));
    x += len * std::cos(heading);
    y += len * std::sin(heading);
    p.add(x, y);
  }
  return p;
}

TEST(PolylineDecimator, AStraightLineCollapsesToItsEnds) {
  Polyline p;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> step(0.01, 5.0);  // some steps far below the tolerance
  double s = 0.0;
  for (int i = 0; i < 2000; ++i, s += step(rng)) p.add(10.0 + 0.6 * s, -4.0 + 0.8 * s);
  EXPECT_EQ(decimate_polyline(p.x_px, p.y_px, 0.5), (std::vector<std::size_t>{0, 1999}));
}

TEST(PolylineDecimator, AZigZagAboveTheToleranceKeepsEveryVertex) {
  for (double spacing_px : {0.3, 1.0, 4.0}) {
    Polyline p;  // peak to peak 1.2 px: no line passes within 0.5 px of both a top and a bottom
    for (int i = 0; i < 500; ++i) p.add(i * spacing_px, i % 2 == 0 ? 0.0 : 1.2);
    const auto kept = decimate_polyline(p.x_px, p.y_px, 0.5);
    EXPECT_EQ(kept.size(), p.x_px.size()) << spacing_px;
  }
}

TEST(PolylineDecimator, AZigZagBelowTheToleranceCollapses) {
  Polyline p;
  for (int i = 0; i < 500; ++i) p.add(i * 1.0, i % 2 == 0 ? 0.0 : 0.3);  // peak to peak 0.3 px
  const auto kept = decimate_polyline(p.x_px, p.y_px, 0.5);
  EXPECT_LT(kept.size(), 10u);
  expect_within_tolerance(p, kept, 0.5);
}

TEST(PolylineDecimator, TheDecimatedWalkStaysWithinTheTolerance) {
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    for (double step_px : {0.2, 1.0, 3.0, 12.0}) {
      const Polyline p = walk(seed, 3000, step_px);
      for (double tolerance_px : {0.25, 0.5, 2.0}) {
        const auto kept = decimate_polyline(p.x_px, p.y_px, tolerance_px);
        expect_within_tolerance(p, kept, tolerance_px);
        if (step_px <= 1.0) {
          EXPECT_LT(kept.size(), p.x_px.size() / 2) << seed << " " << step_px;
        }
      }
    }
  }
}

TEST(PolylineDecimator, ATurnBackIsKept) {
  Polyline p;  // out and straight back along the same line: the far end is a vertex
  for (int i = 0; i <= 10; ++i) p.add(i * 2.0, 0.0);
  for (int i = 9; i >= 0; --i) p.add(i * 2.0, 0.0);
  EXPECT_EQ(decimate_polyline(p.x_px, p.y_px, 0.5), (std::vector<std::size_t>{0, 10, 20}));
}

TEST(PolylineDecimator, ZeroToleranceKeepsEveryPoint) {
  const Polyline p = walk(7, 200, 1.0);
  EXPECT_EQ(decimate_polyline(p.x_px, p.y_px, 0.0).size(), p.x_px.size());
}

TEST(PolylineDecimator, GapsAreKeptWithTheirNeighbours) {
  Polyline p;
  for (int i = 0; i < 10; ++i) p.add(i, 0.0);
  p.add(std::nan(""), std::nan(""));
  for (int i = 0; i < 10; ++i) p.add(i, 5.0);
  EXPECT_EQ(decimate_polyline(p.x_px, p.y_px, 0.5), (std::vector<std::size_t>{0, 9, 10, 11, 20}));
}

// What is settled while the polyline grows never changes, and at every length the settled
// vertices and the last point are the whole decimation of the points so far.
TEST(PolylineDecimator, GrowingOnePointAtATimeIsTheWholeDecimationAtEveryLength) {
  const Polyline p = walk(11, 600, 2.0);
  PolylineDecimator d(0.5);
  std::vector<std::size_t> settled_before;
  for (std::size_t n = 1; n <= p.x_px.size(); ++n) {
    d.add(p.x_px[n - 1], p.y_px[n - 1]);
    std::vector<std::size_t> settled, drawn;
    for (const auto& v : d.settled()) settled.push_back(v.index);
    drawn = settled;
    if (drawn.back() != d.last().index) drawn.push_back(d.last().index);
    ASSERT_EQ(drawn, decimate_polyline(std::span(p.x_px).first(n), std::span(p.y_px).first(n), 0.5)) << n;
    ASSERT_TRUE(std::equal(settled_before.begin(), settled_before.end(), settled.begin())) << n;
    settled_before = settled;
  }
}

TEST(PolylineDecimator, RewindingThenAddingAgainIsAsIfNeverLonger) {
  const Polyline p = walk(5, 800, 1.5);
  std::mt19937 rng(9);
  PolylineDecimator d(0.5);
  for (std::size_t i = 0; i < p.x_px.size(); ++i) d.add(p.x_px[i], p.y_px[i]);
  for (int trial = 0; trial < 100; ++trial) {
    const std::size_t count = std::uniform_int_distribution<std::size_t>(0, p.x_px.size())(rng);
    for (std::size_t i = d.rewind(count); i < count; ++i) d.add(p.x_px[i], p.y_px[i]);
    ASSERT_EQ(d.size(), count);
    PolylineDecimator fresh(0.5);
    for (std::size_t i = 0; i < count; ++i) fresh.add(p.x_px[i], p.y_px[i]);
    ASSERT_EQ(d.settled().size(), fresh.settled().size()) << count;
    for (std::size_t k = 0; k < d.settled().size(); ++k) ASSERT_EQ(d.settled()[k].index, fresh.settled()[k].index);
    if (count > 0) {
      ASSERT_EQ(d.last().index, fresh.last().index);
    }
    // and it grows on from there as the fresh one does
    const std::size_t more = std::min(p.x_px.size(), count + 50);
    for (std::size_t i = count; i < more; ++i) {
      d.add(p.x_px[i], p.y_px[i]);
      fresh.add(p.x_px[i], p.y_px[i]);
    }
    ASSERT_EQ(d.settled().size(), fresh.settled().size());
    for (std::size_t k = 0; k < d.settled().size(); ++k) ASSERT_EQ(d.settled()[k].index, fresh.settled()[k].index);
  }
}

}  // namespace
