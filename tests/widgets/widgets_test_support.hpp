// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the widgets tests share: their one QApplication (one binary, several files: an inline
// function's static is one object across them), and counting pixels of rendered images.
#include <QApplication>
#include <QImage>
#include <cstdlib>

namespace headway::test {

inline QApplication& widgets_test_app() {
  static int argc = 1;
  static char name[] = "headway_widgets_tests";
  static char* argv[] = {name, nullptr};
  static QApplication a(argc, argv);
  return a;
}

// The pixels where two images differ by more than `threshold` in any channel; with `blur`, each
// pixel is first the mean of its 3 × 3 neighbourhood (what the eye makes of a sub-pixel shift).
inline int pixels_differing(const QImage& a, const QImage& b, int threshold, bool blur = false) {
  auto channel = [](const QImage& im, int x, int y, int c) {
    const QRgb p = im.pixel(x, y);
    return c == 0 ? qRed(p) : c == 1 ? qGreen(p) : qBlue(p);
  };
  auto value = [&](const QImage& im, int x, int y, int c) {
    if (!blur) return channel(im, x, y, c);
    int sum = 0;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) sum += channel(im, x + dx, y + dy, c);
    }
    return sum / 9;
  };
  int n = 0;
  for (int y = 1; y + 1 < a.height(); ++y) {
    for (int x = 1; x + 1 < a.width(); ++x) {
      for (int c = 0; c < 3; ++c) {
        if (std::abs(value(a, x, y, c) - value(b, x, y, c)) > threshold) {
          ++n;
          break;
        }
      }
    }
  }
  return n;
}

inline int pixels_drawn(const QImage& a) {
  int n = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) n += a.pixel(x, y) != qRgb(255, 255, 255);
  }
  return n;
}

}  // namespace headway::test
