// SPDX-License-Identifier: GPL-3.0-or-later
// The map's curves drawn decimated to half a pixel (DecimatedCurve): they keep their whole data,
// draw few points where the screen cannot tell more apart, every point when zoomed in close, look
// the same as the whole curve, and grow, shrink and move their tip as a curve made afresh would.
#include <gtest/gtest.h>

#include <QApplication>
#include <QBuffer>
#include <QSvgGenerator>
#include <cmath>
#include <random>

#include "decimated_curve.hpp"

#include "widgets_test_support.hpp"

namespace {

using headway::widgets::DecimatedCurve;

QApplication& app() { return headway::test::widgets_test_app(); }
using headway::test::pixels_differing;
using headway::test::pixels_drawn;

struct Walk {
  QVector<double> t, x_m, y_m;
};

// A walk over a 100 m floor: 0.7 m steps, the heading wandering, a corner now and then.
Walk walk(std::size_t steps, std::uint32_t seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> wobble_rad(0.0, 0.03);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Walk w;
  double x = 0.0, y = 0.0, heading = 0.0;
  for (std::size_t i = 0; i <= steps; ++i) {
    w.t.push_back(static_cast<double>(i));
    w.x_m.push_back(x);
    w.y_m.push_back(y);
    heading += wobble_rad(rng);
    if (u(rng) < 0.03 || std::abs(x) > 50.0 || std::abs(y) > 50.0) heading += 0.5 * 3.14159265358979;
    x += 0.7 * std::cos(heading);
    y += 0.7 * std::sin(heading);
  }
  return w;
}

// A plot of 900 × 560 pixels showing the walk's floor.
struct Plot {
  QApplication& application = app();  // before the widget
  QCustomPlot plot;
  Plot() {
    plot.resize(900, 560);
    plot.xAxis->setRange(-70.0, 70.0);
    plot.yAxis->setRange(-45.0, 45.0);
  }
  QImage render() { return plot.toPixmap(900, 560).toImage().convertToFormat(QImage::Format_RGB32); }
};

template <class Curve>
Curve* add(Plot& p, const Walk& w) {
  auto* c = new Curve(p.plot.xAxis, p.plot.yAxis);
  c->setData(w.t, w.x_m, w.y_m, true);
  c->setPen(QPen(QColor(30, 90, 200), 1.0));
  return c;
}

TEST(DecimatedCurve, AStraightTrajectoryDrawsItsEndsAndKeepsItsData) {
  Plot p;
  Walk w;
  for (int i = 0; i < 10000; ++i) {
    w.t.push_back(i);
    w.x_m.push_back(-60.0 + 0.012 * i);
    w.y_m.push_back(-30.0 + 0.006 * i);
  }
  auto* c = add<DecimatedCurve>(p, w);
  p.render();
  EXPECT_EQ(c->drawn_points(), 2);
  EXPECT_EQ(c->dataCount(), 10000);
}

TEST(DecimatedCurve, ALongWalkLooksTheSameWithFarFewerPoints) {
  const Walk w = walk(40000);
  Plot whole, decimated;
  add<QCPCurve>(whole, w);
  auto* c = add<DecimatedCurve>(decimated, w);
  const QImage a = whole.render(), b = decimated.render();
  if (qEnvironmentVariableIsSet("HEADWAY_TEST_SAVE_IMAGES")) {
    a.save(QStringLiteral("decimated_curve_whole.png"));
    b.save(QStringLiteral("decimated_curve_decimated.png"));
  }
  EXPECT_LT(c->drawn_points(), static_cast<int>(w.t.size()) / 3);
  EXPECT_EQ(c->dataCount(), w.t.size());
  // Antialiased lines moved by less than half a pixel: shades change, hardly a pixel appears or goes
  // (a change of more than half the range), and seen from a little further (blurred) the
  // drawings are the same.
  const int drawn = pixels_drawn(a);
  ASSERT_GT(drawn, 10000);
  EXPECT_LT(pixels_differing(a, b, 128), drawn / 1000) << c->drawn_points() << " points drawn";
  EXPECT_EQ(pixels_differing(a, b, 64, true), 0);
  EXPECT_LT(pixels_differing(a, b, 32, true), drawn / 100);
}

// Vector output is zoomed into later: PDF and SVG get every point.
TEST(DecimatedCurve, SvgGetsEveryPoint) {
  Plot p;
  Walk w;
  for (int i = 0; i < 5000; ++i) {
    w.t.push_back(i);
    w.x_m.push_back(-60.0 + 0.024 * i);
    w.y_m.push_back(-30.0 + 0.012 * i);
  }
  auto* c = add<DecimatedCurve>(p, w);
  p.render();
  ASSERT_EQ(c->drawn_points(), 2);
  auto svg_bytes = [&p] {
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator svg;
    svg.setOutputDevice(&buffer);
    svg.setSize(QSize(900, 560));
    QCPPainter painter;
    painter.begin(&svg);
    p.plot.toPainter(&painter, 900, 560);
    painter.end();
    return buffer.data().size();
  };
  const auto with_line = svg_bytes();
  c->setVisible(false);
  const auto without = svg_bytes();
  EXPECT_GT(with_line - without, 5000 * 8);  // two coordinates of a few digits each a point
}

// Reference points passed again and again (a log of one walk repeated) draw their markers once.
TEST(DecimatedCurve, MarkersAtTheSamePlacesDrawOnce) {
  const double x_m[] = {-40.0, 30.0, 30.0, 10.0, -40.0, -40.0}, y_m[] = {-30.0, -30.0, 20.0, 35.0, 35.0, -30.0};
  Walk w;
  for (int lap = 0; lap < 400; ++lap) {
    for (int k = 0; k < 6; ++k) {
      w.t.push_back(static_cast<double>(w.t.size()));
      w.x_m.push_back(x_m[k]);
      w.y_m.push_back(y_m[k]);
    }
  }
  Plot whole, decimated;
  const QCPScatterStyle circle(QCPScatterStyle::ssCircle, QColor(40, 40, 40), Qt::white, 6);
  add<QCPCurve>(whole, w)->setScatterStyle(circle);
  auto* c = add<DecimatedCurve>(decimated, w);
  c->setScatterStyle(circle);
  const QImage a = whole.render(), b = decimated.render();
  if (qEnvironmentVariableIsSet("HEADWAY_TEST_SAVE_IMAGES")) {
    a.save(QStringLiteral("decimated_marks_whole.png"));
    b.save(QStringLiteral("decimated_marks_decimated.png"));
  }
  EXPECT_EQ(c->drawn_marks(), 5);  // the loop closes on its first place
  EXPECT_EQ(c->dataCount(), w.t.size());
  // Drawn once, a marker's antialiased edge is lighter than drawn 400 times over: a shade, no more.
  EXPECT_EQ(pixels_differing(a, b, 64, true), 0);
}

TEST(DecimatedCurve, ZoomedInCloseItDrawsEveryPointInView) {
  const Walk w = walk(2000);
  Plot p;
  auto* c = add<DecimatedCurve>(p, w);
  p.render();
  const int whole_floor = c->drawn_points();
  p.plot.xAxis->setRange(-2.0, 2.0);  // 0.02 m a pixel: the tolerance is 1 cm
  p.plot.yAxis->setRange(-1.25, 1.25);
  p.render();
  EXPECT_GT(c->drawn_points(), whole_floor);
  p.plot.xAxis->setRange(-0.0009, 0.0009);  // 2 µm a pixel: no step is straight enough to drop
  p.plot.yAxis->setRange(-0.0006, 0.0006);
  p.render();
  EXPECT_EQ(c->drawn_points(), c->dataCount());
}

// A trail grown a step at a time, cut back and with its tip moved draws as one made at once.
TEST(DecimatedCurve, GrowingCuttingAndTheTipDrawAsACurveMadeAfresh) {
  const Walk w = walk(3000, 4);
  Plot p;
  auto* trail = new DecimatedCurve(p.plot.xAxis, p.plot.yAxis);
  std::mt19937 rng(2);
  for (int frame = 0; frame < 60; ++frame) {
    // forward by up to 100 steps, or now and then back
    const std::size_t n = trail->points();
    const std::size_t target = frame % 7 == 6 ? n / 2 : std::min<std::size_t>(static_cast<std::size_t>(w.t.size()) - 1, n + rng() % 100);
    trail->truncate(target);
    for (std::size_t i = trail->points(); i < target; ++i) trail->append(w.x_m[int(i)], w.y_m[int(i)]);
    const double tip_x = w.x_m[int(target)] + 0.3, tip_y = w.y_m[int(target)] - 0.2;
    trail->set_tip(tip_x, tip_y);
    const QImage incremental = p.render();
    ASSERT_EQ(trail->dataCount(), static_cast<int>(target) + 1);
    EXPECT_EQ((trail->data()->constEnd() - 1)->key, tip_x);

    Plot fresh_plot;
    auto* fresh = new DecimatedCurve(fresh_plot.plot.xAxis, fresh_plot.plot.yAxis);
    for (std::size_t i = 0; i < target; ++i) fresh->append(w.x_m[int(i)], w.y_m[int(i)]);
    fresh->set_tip(tip_x, tip_y);
    const QImage made_at_once = fresh_plot.render();
    ASSERT_EQ(trail->drawn_points(), fresh->drawn_points()) << frame;
    ASSERT_EQ(pixels_differing(incremental, made_at_once, 0), 0) << frame;
  }
  trail->clear_tip();
  EXPECT_EQ(trail->dataCount(), static_cast<int>(trail->points()));
}

}  // namespace
