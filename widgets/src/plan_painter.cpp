// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/plan_painter.hpp"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace headway::widgets {

PlanImage render_plan_image(const Plan& plan, const PlanImageOptions& o) {
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
  bool first = true;
  std::vector<std::pair<double, double>> extent;
  for (const Corridor& c : plan.corridors) {
    extent.emplace_back(c.x0_m, c.y0_m);
    extent.emplace_back(c.x1_m, c.y1_m);
  }
  for (const PlanOutline& outline : plan.outlines) extent.insert(extent.end(), outline.points_m.begin(), outline.points_m.end());
  {
    for (auto [x, y] : extent) {
      xmin = first ? x : std::min(xmin, x);
      xmax = first ? x : std::max(xmax, x);
      ymin = first ? y : std::min(ymin, y);
      ymax = first ? y : std::max(ymax, y);
      first = false;
    }
  }
  const double ppm = o.pixels_per_metre;
  xmin = std::floor(xmin - o.margin_m);
  ymin = std::floor(ymin - o.margin_m);
  xmax = std::ceil(xmax + o.margin_m);
  ymax = std::ceil(ymax + o.margin_m);
  const int w = static_cast<int>(std::lround((xmax - xmin) * ppm));
  const int h = static_cast<int>(std::lround((ymax - ymin) * ppm));

  PlanImage out;
  out.placement.metres_per_pixel = 1.0 / ppm;
  out.placement.origin_x_px = -xmin * ppm;
  out.placement.origin_y_px = ymax * ppm;
  out.image = QImage(std::max(1, w), std::max(1, h), QImage::Format_RGB32);
  out.image.fill(QColor(238, 236, 230));

  QPainter p(&out.image);
  p.setRenderHint(QPainter::Antialiasing, true);
  auto px = [&](double x, double y) { return QPointF((x - xmin) * ppm, (ymax - y) * ppm); };
  // 1 m grid, 5 m lines stronger
  for (double x = xmin; x <= xmax; x += 1.0) {
    p.setPen(QPen(QColor(226, 223, 215), std::fmod(x, 5.0) == 0.0 ? 1.5 : 0.6));
    p.drawLine(px(x, ymin), px(x, ymax));
  }
  for (double y = ymin; y <= ymax; y += 1.0) {
    p.setPen(QPen(QColor(226, 223, 215), std::fmod(y, 5.0) == 0.0 ? 1.5 : 0.6));
    p.drawLine(px(xmin, y), px(xmax, y));
  }
  // Corridors: the union of thick centre lines is the floor; its outline the walls.
  QPainterPath floor;
  floor.setFillRule(Qt::WindingFill);
  const double half = 0.5 * o.corridor_width_m;
  for (const Corridor& c : plan.corridors) {
    const double dx = c.x1_m - c.x0_m, dy = c.y1_m - c.y0_m, len = std::hypot(dx, dy);
    const double ux = dx / len, uy = dy / len, nx = -uy * half, ny = ux * half;
    const double ex = ux * half, ey = uy * half;  // extend past the ends so corners close
    QPolygonF poly;
    poly << px(c.x0_m - ex + nx, c.y0_m - ey + ny) << px(c.x1_m + ex + nx, c.y1_m + ey + ny)
         << px(c.x1_m + ex - nx, c.y1_m + ey - ny) << px(c.x0_m - ex - nx, c.y0_m - ey - ny);
    QPainterPath piece;
    piece.addPolygon(poly);
    piece.closeSubpath();
    floor = floor.united(piece);
  }
  p.setPen(QPen(QColor(70, 70, 78), 0.25 * ppm, Qt::SolidLine, Qt::SquareCap, Qt::MiterJoin));
  p.setBrush(QColor(252, 251, 248));
  p.drawPath(floor);
  p.setPen(QPen(QColor(70, 70, 78), 1.0));
  p.setBrush(Qt::NoBrush);
  for (const PlanOutline& outline : plan.outlines) {
    QPolygonF line;
    for (const auto& [x, y] : outline.points_m) line << px(x, y);
    p.drawPolyline(line);
  }
  p.end();
  return out;
}

}  // namespace headway::widgets
