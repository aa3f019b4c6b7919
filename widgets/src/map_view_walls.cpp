// SPDX-License-Identifier: GPL-3.0-or-later
// The map's walls layer and its brush: the walls drawn over the floor image, and the strokes the
// mouse paints on them (shown at once, reported when the button is released).
#include <QMouseEvent>

#include "headway/widgets/map_view.hpp"
#include "walls_layer.hpp"

namespace headway::widgets {

void MapView::set_walls(std::shared_ptr<const PaintedWalls> walls, const FloorImage& placement,
                        std::shared_ptr<const PaintedWalls> image_walls) {
  walls_->set_walls(std::move(walls), placement, std::move(image_walls));
  replot(QCustomPlot::rpQueuedReplot);
}

bool MapView::walls_shown() const { return walls_->walls() != nullptr; }

bool MapView::walls_drawn_blocked(int cx, int cy) const { return walls_->drawn_blocked(cx, cy); }

void MapView::set_wall_brush(WallBrush brush) {
  brush_ = brush;
  if (brush == WallBrush::off) {
    stroke_.reset();
    walls_->set_brush(std::nullopt, brush_radius_m_, false);
  }
  setMouseTracking(true);  // the brush's disc follows the mouse, pressed or not
  update_cursor();
  replot(QCustomPlot::rpQueuedReplot);
}

void MapView::set_brush_radius_m(double radius_m) {
  if (radius_m > 0.0) brush_radius_m_ = radius_m;
}

void MapView::update_cursor() {
  const bool tool = draw_mode_ || brush_ != WallBrush::off;
  setCursor(tool || pick_remaining_ > 0 ? Qt::CrossCursor : Qt::ArrowCursor);
  setInteraction(QCP::iRangeDrag, !tool);  // a press paints or draws, it does not pan
}

void MapView::begin_stroke(double x_m, double y_m) {
  if (brush_ == WallBrush::off) return;
  stroke_ = WallStroke{{{x_m, y_m}}, brush_radius_m_, brush_ == WallBrush::paint};
  walls_->preview(*stroke_);
  replot(QCustomPlot::rpQueuedReplot);
}

void MapView::extend_stroke(double x_m, double y_m) {
  if (!stroke_) return;
  WallStroke piece{{stroke_->points_m.back(), {x_m, y_m}}, stroke_->brush_radius_m, stroke_->blocked};
  stroke_->points_m.emplace_back(x_m, y_m);
  walls_->preview(piece);  // the new piece only: a long stroke costs the same per move
  replot(QCustomPlot::rpQueuedReplot);
}

void MapView::finish_stroke() {
  if (!stroke_) return;
  const WallStroke done = std::move(*stroke_);
  stroke_.reset();
  Q_EMIT wallStroke(done);
}

bool MapView::brush_mouse(QMouseEvent* e) {
  if (brush_ == WallBrush::off) return false;
  const double x_m = xAxis->pixelToCoord(e->position().x()), y_m = yAxis->pixelToCoord(e->position().y());
  walls_->set_brush(QPointF(x_m, y_m), brush_radius_m_, brush_ == WallBrush::erase);
  switch (e->type()) {
    case QEvent::MouseButtonPress:
      if (e->button() != Qt::LeftButton) return false;
      begin_stroke(x_m, y_m);
      return true;
    case QEvent::MouseMove:
      if (stroke_) extend_stroke(x_m, y_m);
      else replot(QCustomPlot::rpQueuedReplot);  // the disc moved
      return stroke_.has_value();
    case QEvent::MouseButtonRelease:
      if (e->button() != Qt::LeftButton || !stroke_) return false;
      finish_stroke();
      return true;
    default:
      return false;
  }
}

}  // namespace headway::widgets
