// SPDX-License-Identifier: GPL-3.0-or-later
// A recording's series reduced for the signals plot straight from its samples (decimate_series):
// the same points as the series copied, cut where an angle wraps (insert_wrap_gaps) and decimated
// bucket by bucket as before (reference_decimate), for short and long series, with gaps and wraps;
// the envelope keeps every bucket's extremes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "plot_drawing.hpp"

namespace {

using namespace headway::widgets;

struct Series {
  std::vector<double> t_s, y;
};

// A heading sampled at 100 Hz that turns at random and wraps across north, with a few NaN gaps.
Series wrapping_heading(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> turn(0.0, 6.0);
  Series s;
  double h = 350.0;
  for (int i = 0; i < n; ++i) {
    s.t_s.push_back(1000.0 + 0.01 * i);
    h = std::fmod(h + turn(rng) + 360.0, 360.0);
    s.y.push_back(i % 997 < 3 ? std::nan("") : h);
  }
  return s;
}

// The reduction decimate_series replaced (a copy of the series, then per bucket of `per` points
// its lowest and highest point in time order and a NaN after the first where the bucket held a
// gap), written out index by index as the reference.
void reference_decimate(const QVector<double>& x, const QVector<double>& y, QVector<double>& xo, QVector<double>& yo,
                        qsizetype buckets) {
  if (x.size() <= 2 * buckets) {
    xo = x;
    yo = y;
    return;
  }
  const qsizetype per = (x.size() + buckets - 1) / buckets;
  for (qsizetype b = 0; b < x.size(); b += per) {
    const qsizetype e = std::min(x.size(), b + per);
    qsizetype lo = b, hi = b;
    bool gap = false;
    for (qsizetype i = b; i < e; ++i) {
      if (std::isnan(y[i])) {
        gap = true;
        continue;
      }
      if (std::isnan(y[lo]) || y[i] < y[lo]) lo = i;
      if (std::isnan(y[hi]) || y[i] > y[hi]) hi = i;
    }
    const qsizetype first = std::min(lo, hi), second = std::max(lo, hi);
    xo.push_back(x[first]);
    yo.push_back(y[first]);
    if (gap) {
      xo.push_back(x[first]);
      yo.push_back(std::nan(""));
    }
    if (second != first) {
      xo.push_back(x[second]);
      yo.push_back(y[second]);
    }
  }
}

void expect_same(const QVector<double>& a, const QVector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (qsizetype i = 0; i < a.size(); ++i) {
    if (std::isnan(b[i])) EXPECT_TRUE(std::isnan(a[i])) << i;
    else EXPECT_EQ(a[i], b[i]) << i;
  }
}

void expect_as_copied(const Series& s, bool wrap, qsizetype buckets) {
  const double t0 = s.t_s.front();
  QVector<double> x, y;
  for (std::size_t i = 0; i < s.t_s.size(); ++i) {
    x.push_back(s.t_s[i] - t0);
    y.push_back(s.y[i]);
  }
  QVector<double> xs = x, ys = y;
  if (wrap) insert_wrap_gaps(x, y, xs, ys);
  QVector<double> want_x, want_y, got_x, got_y;
  reference_decimate(xs, ys, want_x, want_y, buckets);
  decimate_series(s.t_s, t0, s.y, wrap, got_x, got_y, buckets);
  expect_same(got_x, want_x);
  expect_same(got_y, want_y);
}

TEST(SeriesEnvelope, ALongSeriesGivesWhatItsCopyCutAndDecimatedGives) {
  const Series s = wrapping_heading(200000, 5);
  expect_as_copied(s, true, 4000);
  expect_as_copied(s, false, 4000);
  expect_as_copied(s, true, 777);  // buckets that do not divide the length
}

TEST(SeriesEnvelope, AShortSeriesIsKeptWholeWithItsWrapGaps) {
  const Series s = wrapping_heading(3000, 8);
  expect_as_copied(s, true, 4000);
  QVector<double> x, y;
  decimate_series(s.t_s, s.t_s.front(), s.y, false, x, y, 4000);
  EXPECT_EQ(x.size(), 3000);
}

TEST(SeriesEnvelope, EveryBucketKeepsItsExtremes) {
  const Series s = wrapping_heading(100000, 11);
  QVector<double> x, y;
  decimate_series(s.t_s, s.t_s.front(), s.y, false, x, y, 1000);
  EXPECT_LE(x.size(), 3 * 1000);
  double lo = 1e9, hi = -1e9;
  for (double v : s.y) {
    if (std::isnan(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  double got_lo = 1e9, got_hi = -1e9;
  for (double v : y) {
    if (std::isnan(v)) continue;
    got_lo = std::min(got_lo, v);
    got_hi = std::max(got_hi, v);
  }
  EXPECT_EQ(got_lo, lo);
  EXPECT_EQ(got_hi, hi);
  EXPECT_TRUE(std::is_sorted(x.begin(), x.end()));  // in time order
  EXPECT_LE(x.back(), s.t_s.back() - s.t_s.front());
}

TEST(SeriesEnvelope, AnEmptySeriesGivesNothing) {
  QVector<double> x{1.0}, y{2.0};
  decimate_series({}, 0.0, {}, true, x, y);
  EXPECT_TRUE(x.empty());
  EXPECT_TRUE(y.empty());
}

}  // namespace
