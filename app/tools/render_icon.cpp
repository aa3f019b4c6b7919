// SPDX-License-Identifier: GPL-3.0-or-later
// headway-render-icon: renders the SVG icon to square PNGs for the desktop's hicolor theme.
//   headway-render-icon ICON.svg OUT_DIR SIZE...   writes OUT_DIR/SIZExSIZE/headway.png
// A build tool, not installed: the PNG sizes are made from the one SVG at build time.
#include <QDir>
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QSvgRenderer>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: headway-render-icon ICON.svg OUT_DIR SIZE...\n";
    return 2;
  }
  if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QGuiApplication app(argc, argv);
  QSvgRenderer svg(QString::fromLocal8Bit(argv[1]));
  if (!svg.isValid()) {
    std::cerr << argv[1] << ":1: error: not a readable SVG image\n";
    return 1;
  }
  const QString out_dir = QString::fromLocal8Bit(argv[2]);
  for (int i = 3; i < argc; ++i) {
    bool ok = false;
    const int size_px = QString::fromLatin1(argv[i]).toInt(&ok);
    if (!ok || size_px < 1 || size_px > 4096) {
      std::cerr << "headway-render-icon: error: size '" << argv[i] << "' is not a number of pixels in [1, 4096]\n";
      return 2;
    }
    QImage image(size_px, size_px, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    svg.render(&painter, QRectF(0, 0, size_px, size_px));
    painter.end();
    const QString dir = QStringLiteral("%1/%2x%2").arg(out_dir).arg(size_px);
    const QString file = dir + QStringLiteral("/headway.png");
    if (!QDir().mkpath(dir) || !image.save(file, "PNG")) {
      std::cerr << file.toStdString() << ":1: error: cannot write the icon\n";
      return 1;
    }
  }
  return 0;
}
