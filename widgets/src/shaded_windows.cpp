// SPDX-License-Identifier: GPL-3.0-or-later
// Windows shaded as one strip of device pixel columns (shaded_windows.hpp).
#include "shaded_windows.hpp"

#include <algorithm>
#include <cmath>

namespace headway::widgets {

ShadedWindows::ShadedWindows(QCustomPlot* plot, double lo, double hi) : QCPAbstractItem(plot), lo_(lo), hi_(hi) {
  setLayer(QStringLiteral("background"));
  setSelectable(false);
}

void ShadedWindows::add(double x0, double x1, const QColor& colour) {
  windows_.push_back({std::min(x0, x1), std::max(x0, x1), colour.rgb()});
  built_ = false;
}

// Each column starts transparent; a window covering a fraction f of it paints its colour over
// what is there with weight f (how an antialiased opaque fill blends its edge), in the windows'
// order. The columns are the device's, through the painter's transform (QCPPainter shifts an
// antialiased drawing by half a pixel; an export may scale), across the clip rect.
void ShadedWindows::update_strip(const QTransform& transform, double device_pixel_ratio) {
  const QCPAxis* key = mParentPlot->xAxis;
  const QRect rect = clipRect();
  auto device_x = [&](double px) { return transform.map(QPointF(px, 0.0)).x() * device_pixel_ratio; };
  const double k0 = key->coordToPixel(0.0), k1 = key->coordToPixel(1.0);
  const double left_dev = std::floor(device_x(rect.left() - 1.0)), right_dev = std::ceil(device_x(rect.right() + 2.0));
  const double per_px = device_x(1.0) - device_x(0.0);
  if (built_ && built_size_ == windows_.size() && k0 == key0_ && k1 == key1_ && left_dev == left_ &&
      right_dev == right_ && per_px == scale_) {
    return;
  }
  built_ = true;
  built_size_ = windows_.size();
  key0_ = k0, key1_ = k1, left_ = left_dev, right_ = right_dev, scale_ = per_px;
  const int columns = static_cast<int>(right_dev - left_dev);
  if (columns <= 0 || columns > 1 << 16) {
    strip_ = QImage();
    return;
  }
  std::vector<float> r(static_cast<std::size_t>(columns)), g(r.size()), b(r.size()), a(r.size());
  for (const Window& w : windows_) {
    double d0 = device_x(key->coordToPixel(w.x0)) - left_dev;
    double d1 = device_x(key->coordToPixel(w.x1)) - left_dev;
    if (d0 > d1) std::swap(d0, d1);
    d0 = std::max(d0, 0.0);
    d1 = std::min(d1, static_cast<double>(columns));
    if (d1 <= d0) continue;
    const float cr = static_cast<float>(qRed(w.colour)) / 255.0f, cg = static_cast<float>(qGreen(w.colour)) / 255.0f,
                cb = static_cast<float>(qBlue(w.colour)) / 255.0f;
    for (int c = static_cast<int>(std::floor(d0)); c < columns && c < d1; ++c) {
      const auto f = static_cast<float>(std::min(d1, c + 1.0) - std::max(d0, static_cast<double>(c)));
      const auto i = static_cast<std::size_t>(c);
      r[i] = cr * f + r[i] * (1.0f - f);
      g[i] = cg * f + g[i] * (1.0f - f);
      b[i] = cb * f + b[i] * (1.0f - f);
      a[i] = f + a[i] * (1.0f - f);
    }
  }
  strip_ = QImage(columns, 1, QImage::Format_ARGB32_Premultiplied);
  auto* row = reinterpret_cast<QRgb*>(strip_.scanLine(0));
  auto byte = [](float v) { return std::clamp(static_cast<int>(std::lround(v * 255.0f)), 0, 255); };
  for (std::size_t i = 0; i < r.size(); ++i) row[i] = qRgba(byte(r[i]), byte(g[i]), byte(b[i]), byte(a[i]));
}

void ShadedWindows::draw(QCPPainter* painter) {
  const QCPAxis* value = mParentPlot->yAxis;
  const double top = std::min(value->coordToPixel(lo_), value->coordToPixel(hi_));
  const double bottom = std::max(value->coordToPixel(lo_), value->coordToPixel(hi_));
  const QPaintEngine* engine = painter->paintEngine();
  const bool pixels = engine && (engine->type() == QPaintEngine::Raster || engine->type() == QPaintEngine::OpenGL2);
  const QTransform transform = painter->transform();
  if (!pixels || painter->modes().testFlag(QCPPainter::pmVectorized) || transform.isRotating()) {
    const QCPAxis* key = mParentPlot->xAxis;  // vector: a rectangle a window
    painter->setPen(Qt::NoPen);
    for (const Window& w : windows_) {
      const double x0 = key->coordToPixel(w.x0), x1 = key->coordToPixel(w.x1);
      painter->setBrush(QColor(w.colour));
      painter->drawRect(QRectF(QPointF(std::min(x0, x1), top), QPointF(std::max(x0, x1), bottom)));
    }
    strip_ = QImage();
    built_ = false;
    return;
  }
  const double ratio = painter->device()->devicePixelRatioF();
  update_strip(transform, ratio);
  if (strip_.isNull()) return;
  const QRect clip = clipRect();  // zoomed in on the values, the band may reach far beyond the rect
  const double shown_top = std::max(top, clip.top() - 1.0), shown_bottom = std::min(bottom, clip.bottom() + 2.0);
  if (shown_bottom <= shown_top) return;
  auto device_y = [&](double px) { return transform.map(QPointF(0.0, px)).y() * ratio; };
  // One row stretched down the band in device pixels, each column onto its own (no smoothing:
  // the columns stay as made), the band's partly covered first and last rows at the part covered;
  // the painter's clip keeps it within the axis rect.
  const double y0 = std::min(device_y(shown_top), device_y(shown_bottom));
  const double y1 = std::max(device_y(shown_top), device_y(shown_bottom));
  painter->save();
  painter->resetTransform();
  painter->setRenderHint(QPainter::SmoothPixmapTransform, false);
  auto rows = [&](double from_dev, double to_dev, double coverage) {
    if (to_dev <= from_dev || coverage <= 0.0) return;
    painter->setOpacity(coverage);
    painter->drawImage(QRectF(left_ / ratio, from_dev / ratio, strip_.width() / ratio, (to_dev - from_dev) / ratio), strip_);
  };
  const double first_full = std::ceil(y0), last_full = std::floor(y1);
  if (last_full < first_full) {  // the band within one row
    rows(std::floor(y0), std::floor(y0) + 1.0, y1 - y0);
  } else {
    rows(first_full - 1.0, first_full, first_full - y0);
    rows(first_full, last_full, 1.0);
    rows(last_full, last_full + 1.0, y1 - last_full);
  }
  painter->restore();
}

}  // namespace headway::widgets
