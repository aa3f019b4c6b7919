// SPDX-License-Identifier: GPL-3.0-or-later
#include "walls_layer.hpp"

#include <cmath>

namespace headway::widgets {

WallsLayer::WallsLayer(QCustomPlot* plot, const QString& layer) : QCPLayerable(plot, layer) {}

WallGrid WallsLayer::placed_geometry() const {
  WallGrid g = walls_->geometry();
  g.placement = placement_;
  return g;
}

QRgb WallsLayer::colour_of(bool blocked, int cx, int cy) const {
  const bool was = image_walls_ ? image_walls_->blocked_at(cx, cy) : blocked;
  const QColor c = blocked ? (was ? wall_colour() : painted_colour()) : (was ? erased_colour() : QColor(0, 0, 0, 0));
  return qPremultiply(c.rgba());
}

void WallsLayer::set_walls(std::shared_ptr<const PaintedWalls> walls, const FloorImage& placement,
                           std::shared_ptr<const PaintedWalls> image_walls) {
  placement_ = placement;
  if (image_walls && walls && (image_walls->width() != walls->width() || image_walls->height() != walls->height())) {
    image_walls.reset();  // another grid: nothing to compare with
  }
  if (walls == walls_ && image_walls == image_walls_ && !cells_.isNull()) return;  // drawn already
  walls_ = std::move(walls);
  image_walls_ = std::move(image_walls);
  cells_ = QImage();
  if (!walls_ || walls_->width() <= 0 || walls_->height() <= 0) return;
  cells_ = QImage(walls_->width(), walls_->height(), QImage::Format_ARGB32_Premultiplied);
  for (int y = 0; y < cells_.height(); ++y) {
    auto* row = reinterpret_cast<QRgb*>(cells_.scanLine(y));
    for (int x = 0; x < cells_.width(); ++x) row[x] = colour_of(walls_->blocked_at(x, y), x, y);
  }
}

void WallsLayer::preview(const WallStroke& stroke) {
  if (cells_.isNull()) return;
  for_each_stroke_cell(placed_geometry(), stroke, [&](int cx, int cy) {
    reinterpret_cast<QRgb*>(cells_.scanLine(cy))[cx] = colour_of(stroke.blocked, cx, cy);
  });
}

void WallsLayer::set_brush(std::optional<QPointF> centre_m, double radius_m, bool erase) {
  brush_m_ = centre_m;
  brush_radius_m_ = radius_m;
  brush_erases_ = erase;
}

bool WallsLayer::drawn_blocked(int cx, int cy) const {
  if (cells_.isNull() || !cells_.rect().contains(cx, cy)) return false;
  const QRgb drawn = reinterpret_cast<const QRgb*>(cells_.constScanLine(cy))[cx];
  return drawn == qPremultiply(wall_colour().rgba()) || drawn == qPremultiply(painted_colour().rgba());
}

void WallsLayer::applyDefaultAntialiasingHint(QCPPainter* painter) const { painter->setAntialiasing(true); }

QRect WallsLayer::clipRect() const { return parentPlot()->axisRect()->rect(); }

void WallsLayer::draw(QCPPainter* painter) {
  const QCPAxis* x = parentPlot()->xAxis;
  const QCPAxis* y = parentPlot()->yAxis;
  auto screen = [&](std::pair<double, double> plan_m) { return QPointF(x->coordToPixel(plan_m.first), y->coordToPixel(plan_m.second)); };
  if (!cells_.isNull()) {
    // Cells to the screen: the placement is affine, so three points give the whole transform.
    const WallGrid g = placed_geometry();
    const QPointF o = screen(g.cell_to_plan(0.0, 0.0)), u = screen(g.cell_to_plan(1.0, 0.0)) - o,
                  v = screen(g.cell_to_plan(0.0, 1.0)) - o;
    painter->save();
    painter->setRenderHint(QPainter::SmoothPixmapTransform, false);  // crisp cells: each one a wall or not
    painter->setTransform(QTransform(u.x(), u.y(), v.x(), v.y(), o.x(), o.y()), true);
    painter->drawImage(QPointF(0.0, 0.0), cells_);
    painter->restore();
  }
  if (brush_m_) {  // the brush: its disc, red to paint, green to erase
    const QPointF c = screen({brush_m_->x(), brush_m_->y()});
    const double r = std::abs(x->coordToPixel(brush_m_->x() + brush_radius_m_) - c.x());
    const QColor edge = brush_erases_ ? QColor(20, 140, 60) : QColor(190, 30, 60);
    painter->setPen(QPen(edge, 1.5));
    painter->setBrush(QColor(edge.red(), edge.green(), edge.blue(), 50));
    painter->drawEllipse(c, r, r);
  }
}

}  // namespace headway::widgets
