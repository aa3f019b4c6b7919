// SPDX-License-Identifier: GPL-3.0-or-later
// The heading plot's training windows drawn as one strip of device pixel columns (ShadedWindows):
// the same pixels as a rectangle a window, whether the windows are wide or a thousand share the
// plot, at a high-resolution screen's scale too; PDF and SVG get a rectangle a window.
#include <gtest/gtest.h>

#include <QApplication>
#include <QBuffer>
#include <QSvgGenerator>
#include <random>

#include "shaded_windows.hpp"

#include "widgets_test_support.hpp"

namespace {

using headway::widgets::ShadedWindows;

QApplication& app() { return headway::test::widgets_test_app(); }

struct Window {
  double x0, x1;
  QColor colour;
};

// Windows of the heading plot along `steps` steps: a few to a dozen steps wide, a few dozen apart,
// yellow (fitted) or grey (rejected), now and then touching the one before (training windows are
// of disjoint segments: they never overlap).
std::vector<Window> windows(double steps, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Window> w;
  for (double x = 2.0; x < steps;) {
    const double width = 3.0 + 12.0 * u(rng);
    w.push_back({x - 0.5, x + width + 0.5, u(rng) < 0.7 ? QColor(255, 238, 196) : QColor(234, 234, 234)});
    x += u(rng) < 0.1 ? width + 1.0 : width + 1.0 + 40.0 * u(rng);
  }
  return w;
}

struct Plot {
  QApplication& application = app();  // before the widget
  QCustomPlot plot;
  explicit Plot(double steps) {
    plot.resize(1280, 260);
    plot.xAxis->setRange(-1.0, steps);
    plot.yAxis->setRange(0.0, 360.0);
  }
  QImage render(double scale = 1.0) {
    return plot.toPixmap(1280, 260, scale).toImage().convertToFormat(QImage::Format_RGB32);
  }
};

// The largest difference of a channel between two images, and where it is.
struct Difference {
  int largest = 0, x = -1, y = -1;
};
Difference largest_difference(const QImage& a, const QImage& b) {
  Difference d;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
      const int here = std::max({std::abs(qRed(p) - qRed(q)), std::abs(qGreen(p) - qGreen(q)), std::abs(qBlue(p) - qBlue(q))});
      if (here > d.largest) d = {here, x, y};
    }
  }
  return d;
}

void rectangles(Plot& p, const std::vector<Window>& w) {  // the windows as the heading plot drew them before
  for (const Window& k : w) {
    auto* r = new QCPItemRect(&p.plot);
    r->topLeft->setCoords(k.x0, 360.0);
    r->bottomRight->setCoords(k.x1, 0.0);
    r->setPen(Qt::NoPen);
    r->setBrush(k.colour);
    r->setLayer(QStringLiteral("background"));
  }
}

ShadedWindows* strip(Plot& p, const std::vector<Window>& w) {
  auto* s = new ShadedWindows(&p.plot, 0.0, 360.0);
  for (const Window& k : w) s->add(k.x0, k.x1, k.colour);
  return s;
}

void expect_same_drawing(double steps, std::uint32_t seed, double scale) {
  const std::vector<Window> w = windows(steps, seed);
  Plot whole(steps), shaded(steps);
  rectangles(whole, w);
  auto* s = strip(shaded, w);
  const QImage a = whole.render(scale), b = shaded.render(scale);
  if (qEnvironmentVariableIsSet("HEADWAY_TEST_SAVE_IMAGES")) {
    a.save(QStringLiteral("shaded_windows_%1_whole.png").arg(steps));
    b.save(QStringLiteral("shaded_windows_%1_strip.png").arg(steps));
  }
  EXPECT_GT(s->drawn_columns(), 1000 * scale);
  // The same coverage of each column: a few levels of rounding apart (at most where two windows
  // touch on the band's half-covered edge row).
  const Difference d = largest_difference(a, b);
  EXPECT_LE(d.largest, 6) << w.size() << " windows; at " << d.x << ", " << d.y;
}

TEST(ShadedWindows, AnHourOfWindowsDrawsAsARectangleAWindow) { expect_same_drawing(3800, 1, 1.0); }
TEST(ShadedWindows, TenHoursOfWindowsNarrowerThanAPixelDrawAsARectangleAWindow) { expect_same_drawing(38000, 2, 1.0); }
TEST(ShadedWindows, AtTwiceTheResolutionToo) { expect_same_drawing(38000, 3, 2.0); }

TEST(ShadedWindows, SvgGetsARectangleAWindow) {
  const std::vector<Window> w = windows(3800, 4);
  Plot p(3800);
  auto* s = strip(p, w);
  auto svg_of = [&p] {
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator generator;
    generator.setOutputDevice(&buffer);
    generator.setSize(QSize(1280, 260));
    QCPPainter painter;
    painter.begin(&generator);
    p.plot.toPainter(&painter, 1280, 260);
    painter.end();
    return buffer.data();
  };
  const QByteArray with = svg_of();
  s->setVisible(false);
  const QByteArray without = svg_of();
  auto shapes = [](const QByteArray& svg) { return svg.count("<path") + svg.count("<rect"); };
  EXPECT_GE(shapes(with) - shapes(without), static_cast<qsizetype>(w.size()));
}

}  // namespace
