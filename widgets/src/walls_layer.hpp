// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The map's walls layer: a walls grid (painted, or the floor image's) drawn over the image, its
// blocked cells in a translucent red, placed as the plan places the image (rotation included); the
// corrections stand out (walls painted in a strong red, walls erased in green); a stroke being
// painted shows at once; and the brush's disc follows the mouse.
#include <QImage>
#include <memory>
#include <optional>
#include <qcustomplot.h>

#include "headway/plan/wall_paint.hpp"

namespace headway::widgets {

class WallsLayer : public QCPLayerable {
 public:
  WallsLayer(QCustomPlot* plot, const QString& layer);
  /// The walls drawn, placed as `placement`; null: none. `image_walls`, when given (the image's own
  /// walls, of the same size), tell the cells painted or erased apart.
  void set_walls(std::shared_ptr<const PaintedWalls> walls, const FloorImage& placement,
                 std::shared_ptr<const PaintedWalls> image_walls = nullptr);
  const std::shared_ptr<const PaintedWalls>& walls() const { return walls_; }
  /// Draws the stroke's cells as painted (or erased) until the next set_walls.
  void preview(const WallStroke& stroke);
  /// The brush's disc at a plan point; nullopt: none.
  void set_brush(std::optional<QPointF> centre_m, double radius_m, bool erase);
  /// What is drawn at a cell, for tests: blocked (true) or walkable.
  bool drawn_blocked(int cx, int cy) const;
  static QColor wall_colour() { return {200, 40, 70, 120}; }
  static QColor painted_colour() { return {215, 20, 40, 225}; }
  static QColor erased_colour() { return {30, 160, 80, 150}; }

 protected:
  void applyDefaultAntialiasingHint(QCPPainter* painter) const override;
  void draw(QCPPainter* painter) override;
  QRect clipRect() const override;

 private:
  WallGrid placed_geometry() const;
  QRgb colour_of(bool blocked, int cx, int cy) const;  // premultiplied
  std::shared_ptr<const PaintedWalls> walls_, image_walls_;
  FloorImage placement_;
  QImage cells_;  // one pixel a cell: the wall colour where blocked, transparent where walkable
  std::optional<QPointF> brush_m_;
  double brush_radius_m_ = 0.5;
  bool brush_erases_ = false;
};

}  // namespace headway::widgets
