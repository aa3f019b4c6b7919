// SPDX-License-Identifier: GPL-3.0-or-later
// The heading plot's graphs drawn with a few points a column of device pixels (DecimatedGraph):
// they keep their whole data, draw a ten-hour walk's headings as the whole series draws at screen
// resolution, draw every point zoomed in, give SVG every point, and draw their markers once a place.
#include <gtest/gtest.h>

#include <QApplication>
#include <QBuffer>
#include <QSvgGenerator>
#include <algorithm>
#include <cmath>
#include <random>

#include "decimated_graph.hpp"

#include "widgets_test_support.hpp"

namespace {

using headway::widgets::DecimatedGraph;

QApplication& app() { return headway::test::widgets_test_app(); }
using headway::test::pixels_differing;
using headway::test::pixels_drawn;

struct Series {
  QVector<double> step, heading_deg;
};

// Headings of a walk along corridors at 0, 90, 180 and 270° plus a compass error, turning every
// few dozen steps; unwrapped, and folded back (with a NaN gap) when it leaves [−180°, 540°), as
// the heading plot draws them.
Series walk_headings(int steps, std::uint32_t seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise_deg(0.0, 4.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Series s;
  double corridor_deg = 0.0, heading_deg = 0.0;
  for (int i = 0; i < steps; ++i) {
    if (u(rng) < 0.04) corridor_deg += u(rng) < 0.6 ? 90.0 : -90.0;
    heading_deg += 0.5 * (corridor_deg + 10.0 * std::sin(0.001 * i) - heading_deg) + noise_deg(rng);
    double shown = heading_deg;
    if (shown < -180.0 || shown >= 540.0) shown = std::fmod(std::fmod(shown, 360.0) + 360.0, 360.0);
    if (!s.heading_deg.isEmpty() && std::abs(shown - s.heading_deg.back()) > 180.0) {
      s.step.push_back(i - 0.5);
      s.heading_deg.push_back(std::nan(""));
    }
    s.step.push_back(i);
    s.heading_deg.push_back(shown);
  }
  return s;
}

// A plot of 1280 × 260 pixels, the heading plot's size in the benchmark.
struct Plot {
  QApplication& application = app();  // before the widget
  QCustomPlot plot;
  explicit Plot(double steps) {
    plot.resize(1280, 260);
    plot.xAxis->setRange(-1.0, steps);
    plot.yAxis->setRange(-210.0, 570.0);
  }
  QImage render() { return plot.toPixmap(1280, 260).toImage().convertToFormat(QImage::Format_RGB32); }
};

// The graph type under test, or a plain graph drawing every point (its adaptive sampling off).
template <class Graph>
Graph* add(Plot& p, const Series& s) {
  auto* g = new Graph(p.plot.xAxis, p.plot.yAxis);
  g->setData(s.step, s.heading_deg, true);
  g->setPen(QPen(QColor(30, 90, 200), 1.0));
  g->setAdaptiveSampling(false);
  return g;
}

void save(const QImage& a, const QImage& b, const char* name) {
  if (!qEnvironmentVariableIsSet("HEADWAY_TEST_SAVE_IMAGES")) return;
  a.save(QStringLiteral("%1_whole.png").arg(QLatin1String(name)));
  b.save(QStringLiteral("%1_decimated.png").arg(QLatin1String(name)));
}

TEST(DecimatedGraph, TenHoursOfHeadingsLookTheSameWithAFewPointsAColumn) {
  const Series s = walk_headings(38000);
  Plot whole(38000), decimated(38000);
  add<QCPGraph>(whole, s);
  auto* g = add<DecimatedGraph>(decimated, s);
  const QImage a = whole.render(), b = decimated.render();
  save(a, b, "decimated_graph");
  const auto gaps = std::count_if(s.heading_deg.begin(), s.heading_deg.end(), [](double v) { return std::isnan(v); });
  // four a column, and about three more at each gap (a run's ends and the gap)
  EXPECT_LT(g->drawn_points(), 4 * 1280 + 3 * gaps);
  EXPECT_LT(g->drawn_points(), g->dataCount() / 3);
  EXPECT_EQ(g->dataCount(), s.step.size());
  const int drawn = pixels_drawn(a);
  ASSERT_GT(drawn, 50000);
  // Each column covers the same values, entered and left where the whole line does; only the
  // shades of antialiasing differ where the whole line stacks thirty segments on a pixel.
  EXPECT_LT(pixels_differing(a, b, 128), drawn / 50) << g->drawn_points() << " points drawn";
  EXPECT_LT(pixels_differing(a, b, 64, true), drawn / 100);
}

// An hour on the same plot has three steps a column: every point is drawn, the drawing the same.
TEST(DecimatedGraph, AnHourDrawsEveryPoint) {
  const Series s = walk_headings(3800, 2);
  Plot whole(3800), decimated(3800);
  add<QCPGraph>(whole, s);
  auto* g = add<DecimatedGraph>(decimated, s);
  const QImage a = whole.render(), b = decimated.render();
  EXPECT_EQ(g->drawn_points(), g->dataCount());
  EXPECT_EQ(pixels_differing(a, b, 0), 0);
}

TEST(DecimatedGraph, ZoomedInItDrawsEveryPoint) {
  const Series s = walk_headings(38000, 3);
  Plot p(38000);
  auto* g = add<DecimatedGraph>(p, s);
  p.render();
  const int whole_walk = g->drawn_points();
  p.plot.xAxis->setRange(10000.0, 11000.0);  // 1.2 pixels a step
  p.render();
  EXPECT_GT(g->drawn_points(), whole_walk);
  EXPECT_EQ(g->drawn_points(), g->dataCount());
}

// Vector output is zoomed into later: PDF and SVG get every point.
TEST(DecimatedGraph, SvgGetsEveryPoint) {
  const Series s = walk_headings(5000, 4);
  Plot p(5000);
  auto* g = add<DecimatedGraph>(p, s);
  p.render();
  ASSERT_LT(g->drawn_points(), 4 * 1280 + 200);
  auto svg_bytes = [&p] {
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator svg;
    svg.setOutputDevice(&buffer);
    svg.setSize(QSize(1280, 260));
    QCPPainter painter;
    painter.begin(&svg);
    p.plot.toPainter(&painter, 1280, 260);
    painter.end();
    return buffer.data().size();
  };
  const auto with_line = svg_bytes();
  g->setVisible(false);
  const auto without = svg_bytes();
  EXPECT_GT(with_line - without, 5000 * 8);  // two coordinates of a few digits each a point
}

// The turning-step triangles: thousands stacked along ten hours draw as the whole set does, each
// place once (the one drawn last, on top).
TEST(DecimatedGraph, MarkersLookTheSameDrawnOnceAPlace) {
  app();  // a scatter style holds a pixmap
  const Series s = walk_headings(38000, 5);
  Series turns;
  for (qsizetype i = 1; i < s.step.size(); ++i) {
    if (std::isfinite(s.heading_deg[i]) && std::isfinite(s.heading_deg[i - 1]) &&
        std::abs(s.heading_deg[i] - s.heading_deg[i - 1]) > 12.0) {
      turns.step.push_back(s.step[i]);
      turns.heading_deg.push_back(s.heading_deg[i]);
    }
  }
  ASSERT_GT(turns.step.size(), 3000);
  const QCPScatterStyle triangle(QCPScatterStyle::ssTriangle, QPen(Qt::black), QBrush(Qt::white), 7);
  Plot whole(38000), decimated(38000);
  auto* w = add<QCPGraph>(whole, turns);
  w->setLineStyle(QCPGraph::lsNone);
  w->setScatterStyle(triangle);
  auto* g = add<DecimatedGraph>(decimated, turns);
  g->setLineStyle(QCPGraph::lsNone);
  g->setScatterStyle(triangle);
  const QImage a = whole.render(), b = decimated.render();
  save(a, b, "decimated_graph_marks");
  EXPECT_EQ(g->dataCount(), turns.step.size());
  EXPECT_LE(g->drawn_marks(), turns.step.size());
  const int drawn = pixels_drawn(a);
  EXPECT_LT(pixels_differing(a, b, 128), drawn / 100) << g->drawn_marks() << " marks drawn";
}

// On the screen a redraw at the same scale (a playback frame moving the cursor) draws the image
// kept from an earlier draw: the same pixels as drawn afresh; a drag draws afresh at each scale.
TEST(DecimatedGraph, ARedrawWithNothingChangedDrawsTheKeptImage) {
  const Series s = walk_headings(38000, 6);
  Plot p(38000);
  auto* g = add<DecimatedGraph>(p, s);
  auto* marks = add<DecimatedGraph>(p, s);
  marks->setLineStyle(QCPGraph::lsNone);
  marks->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssTriangle, QPen(Qt::black), QBrush(Qt::white), 7));
  auto* cursor = new QCPItemStraightLine(&p.plot);
  cursor->point1->setCoords(0.0, 0.0);
  cursor->point2->setCoords(0.0, 1.0);
  auto on_screen = [&p] {
    p.plot.replot(QCustomPlot::rpImmediateRefresh);
    return p.plot.grab().toImage().convertToFormat(QImage::Format_RGB32);
  };
  p.plot.grab();  // a hidden widget takes its size at its first grab
  const QImage first = on_screen();  // drawn alike more than once: kept
  const int fills = g->cache_fills();
  ASSERT_EQ(fills, 1);
  ASSERT_EQ(marks->cache_fills(), 1);
  for (int frame = 0; frame < 5; ++frame) {
    cursor->point1->setCoords(1000.0 * frame, 0.0);
    cursor->point2->setCoords(1000.0 * frame, 1.0);
    on_screen();
  }
  EXPECT_EQ(g->cache_fills(), fills);
  EXPECT_EQ(marks->cache_fills(), fills);
  cursor->point1->setCoords(0.0, 0.0);
  cursor->point2->setCoords(0.0, 1.0);
  const QImage kept = on_screen();
  EXPECT_EQ(pixels_differing(first, kept, 0), 0);
  // Inside the axis rect (the tick labels of an export are drawn, not cached), the same as an
  // export, which draws afresh (its polylines through another path of QCustomPlot's: a few
  // pixels' shades apart).
  const QImage afresh = p.render();
  const QRect inside = p.plot.axisRect()->rect().adjusted(1, 1, -1, -1);
  ASSERT_EQ(kept.size(), afresh.size());
  EXPECT_LT(pixels_differing(kept.copy(inside), afresh.copy(inside), 2), 50);
  EXPECT_EQ(pixels_differing(kept.copy(inside), afresh.copy(inside), 32), 0);
  for (int frame = 0; frame < 5; ++frame) {  // a drag: a new scale each frame, drawn afresh
    p.plot.xAxis->setRange(5000.0 + 10.0 * frame, 6000.0 + 10.0 * frame);
    p.plot.replot();
  }
  EXPECT_EQ(g->cache_fills(), fills);
  on_screen();  // the drag stopped: kept
  EXPECT_EQ(g->cache_fills(), fills + 1);
  g->setPen(QPen(Qt::red));
  on_screen();
  on_screen();
  EXPECT_EQ(g->cache_fills(), fills + 2);
}

// Styles changed after a draw are drawn: a line turned on at the same scale is reduced then.
TEST(DecimatedGraph, ALineTurnedOnAfterADrawIsDrawn) {
  const Series s = walk_headings(20000, 7);
  Plot p(20000);
  auto* g = add<DecimatedGraph>(p, s);
  g->setLineStyle(QCPGraph::lsNone);
  g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, 4));
  p.render();
  EXPECT_EQ(g->drawn_points(), 0);
  EXPECT_GT(g->drawn_marks(), 0);
  g->setLineStyle(QCPGraph::lsLine);
  p.render();
  EXPECT_GT(g->drawn_points(), 1000);
}

}  // namespace
