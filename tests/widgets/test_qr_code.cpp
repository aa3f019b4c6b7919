// SPDX-License-Identifier: GPL-3.0-or-later
// The experiment's QR code: the version the text needs, the three finder patterns, the quiet zone.
#include <gtest/gtest.h>

#include "headway/widgets/qr_code.hpp"

using headway::widgets::qr_code_image;
using headway::widgets::qr_modules;

namespace {
// A finder pattern at (x, y): a dark 7 × 7 ring, a light ring, a dark 3 × 3 centre.
bool finder_at(const std::vector<std::vector<bool>>& m, int x, int y) {
  for (int dy = 0; dy < 7; ++dy) {
    for (int dx = 0; dx < 7; ++dx) {
      const bool edge = dx == 0 || dy == 0 || dx == 6 || dy == 6;
      const bool centre = dx >= 2 && dx <= 4 && dy >= 2 && dy <= 4;
      if (m[static_cast<std::size_t>(y + dy)][static_cast<std::size_t>(x + dx)] != (edge || centre)) return false;
    }
  }
  return true;
}
}  // namespace

TEST(QrCode, AnAddressTakesTheSmallestVersionWithItsFinderPatterns) {
  // 35 bytes at level M: version 3 (29 modules; version 2 holds 26 bytes, 3 holds 42).
  const auto m = qr_modules(QStringLiteral("http://192.168.1.20:8080/headway.ph"));
  ASSERT_EQ(m.size(), 29u);
  EXPECT_TRUE(finder_at(m, 0, 0));
  EXPECT_TRUE(finder_at(m, 22, 0));
  EXPECT_TRUE(finder_at(m, 0, 22));
  EXPECT_FALSE(finder_at(m, 22, 22));  // the fourth corner has none
  // The timing pattern: row 6 alternates between the finders.
  for (int x = 8; x < 21; ++x) EXPECT_EQ(m[6][static_cast<std::size_t>(x)], x % 2 == 0) << x;
  // 14 bytes fit version 1 (21 modules).
  EXPECT_EQ(qr_modules(QStringLiteral("http://a.b/c.x")).size(), 21u);
}

TEST(QrCode, TheImageHasAQuietZoneAndSquareModules) {
  const QImage img = qr_code_image(QStringLiteral("http://a.b/c.x"), 4);
  ASSERT_EQ(img.width(), (21 + 8) * 4);
  EXPECT_EQ(img.height(), img.width());
  EXPECT_EQ(img.pixelColor(2, 2), QColor(Qt::white));      // quiet zone
  EXPECT_EQ(img.pixelColor(16, 16), QColor(Qt::black));    // the top-left finder's corner module
  EXPECT_EQ(img.pixelColor(20, 17), QColor(Qt::black));    // its dark ring
  EXPECT_EQ(img.pixelColor(21, 21), QColor(Qt::white));    // its light ring
  EXPECT_EQ(img.pixelColor(25, 25), QColor(Qt::black));    // its centre
}

TEST(QrCode, TextBeyondTheLargestVersionGivesNoCode) {
  EXPECT_TRUE(qr_modules(QString(3000, QLatin1Char('x'))).empty());
  EXPECT_TRUE(qr_code_image(QString(3000, QLatin1Char('x'))).isNull());
}
