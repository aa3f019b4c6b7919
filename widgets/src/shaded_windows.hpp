// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Ranges of the key shaded across a band of values, behind the lines (the heading plot's training
// windows), drawn as one strip of device pixel columns: each column's colour is what the windows
// over it paint there one after another (an opaque colour over the part of the column each covers),
// so a window narrower than a pixel shades its column as it would drawn alone, and ten hours'
// thousand windows cost one image however many share a column. Made again only at a new scale;
// PDF and SVG get one rectangle a window. The colours are opaque on purpose: Qt's raster engine
// blends translucent fills slowly (a hundred translucent windows took 40 ms to draw on a one-hour
// walk, opaque ones 1 ms), and on the white background a pale opaque colour looks the same.
// Private to headway_widgets.
#include <vector>

#include <QImage>
#include <qcustomplot.h>

namespace headway::widgets {

class ShadedWindows : public QCPAbstractItem {
 public:
  /// Shades between values lo and hi of the plot's axes, on its background layer.
  ShadedWindows(QCustomPlot* plot, double lo, double hi);
  /// A window from key x0 to x1, opaque (translucent colours are drawn opaque).
  void add(double x0, double x1, const QColor& colour);
  std::size_t size() const { return windows_.size(); }
  /// The device pixel columns the last draw shaded as one strip (0: drawn as rectangles).
  int drawn_columns() const { return strip_.width(); }
  double selectTest(const QPointF&, bool, QVariant* = nullptr) const override { return -1.0; }

 protected:
  void draw(QCPPainter* painter) override;

 private:
  struct Window {
    double x0, x1;
    QRgb colour;
  };
  void update_strip(const QTransform& transform, double device_pixel_ratio);

  double lo_, hi_;
  std::vector<Window> windows_;
  QImage strip_;  // one row of device pixels from left_ (a device pixel), premultiplied
  bool built_ = false;
  std::size_t built_size_ = 0;
  double key0_ = 0.0, key1_ = 0.0, left_ = 0.0, right_ = 0.0, scale_ = 0.0;  // what the strip was made for
};

}  // namespace headway::widgets
