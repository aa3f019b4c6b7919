// SPDX-License-Identifier: GPL-3.0-or-later
// The map's corridor editing: the selected corridor drawn, the corridor or end under the mouse, an
// end's drag.
#include <algorithm>
#include <cmath>

#include "headway/widgets/map_view.hpp"

namespace headway::widgets {

void MapView::set_selected_corridor(std::optional<int> index) {
  selected_ = index;
  draw_selection();
  replot(QCustomPlot::rpQueuedReplot);
}

void MapView::draw_selection() {
  if (selection_) {
    removePlottable(selection_);
    selection_ = nullptr;
  }
  if (!selected_ || !plan_ || *selected_ >= static_cast<int>(plan_->corridors.size())) return;
  const Corridor& c = plan_->corridors[static_cast<std::size_t>(*selected_)];
  selection_ = new QCPCurve(xAxis, yAxis);
  selection_->setData(QVector<double>{0, 1}, QVector<double>{c.x0_m, c.x1_m}, QVector<double>{c.y0_m, c.y1_m});
  selection_->setPen(QPen(QColor(255, 140, 0), 4));
  selection_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssSquare, QPen(Qt::black), QBrush(QColor(255, 140, 0)), 9));
  selection_->removeFromLegend();
}

std::optional<std::pair<int, int>> MapView::end_near(const QPointF& px) const {
  if (!plan_) return std::nullopt;
  double best = 9.0;  // pixels
  std::optional<std::pair<int, int>> hit;
  for (std::size_t k = 0; k < plan_->corridors.size(); ++k) {
    const Corridor& c = plan_->corridors[k];
    for (int end = 0; end < 2; ++end) {
      const QPointF p(xAxis->coordToPixel(end == 0 ? c.x0_m : c.x1_m), yAxis->coordToPixel(end == 0 ? c.y0_m : c.y1_m));
      const double d = std::hypot(p.x() - px.x(), p.y() - px.y());
      if (d < best) {
        best = d;
        hit = std::make_pair(static_cast<int>(k), end);
      }
    }
  }
  return hit;
}

std::optional<int> MapView::corridor_near(const QPointF& px) const {
  if (!plan_) return std::nullopt;
  double best = 7.0;
  std::optional<int> hit;
  for (std::size_t k = 0; k < plan_->corridors.size(); ++k) {
    const Corridor& c = plan_->corridors[k];
    const QPointF a(xAxis->coordToPixel(c.x0_m), yAxis->coordToPixel(c.y0_m));
    const QPointF b(xAxis->coordToPixel(c.x1_m), yAxis->coordToPixel(c.y1_m));
    const QPointF ab = b - a, ap = px - a;
    const double len2 = QPointF::dotProduct(ab, ab);
    const double t = len2 > 0 ? std::clamp(QPointF::dotProduct(ap, ab) / len2, 0.0, 1.0) : 0.0;
    const QPointF q = a + t * ab;
    const double d = std::hypot(q.x() - px.x(), q.y() - px.y());
    if (d < best) {
      best = d;
      hit = static_cast<int>(k);
    }
  }
  return hit;
}

void MapView::begin_end_drag(int corridor, int end) {
  dragging_ = std::make_pair(corridor, end);
  ++drag_id_;
}

void MapView::drag_end_to(double x_m, double y_m) {
  if (dragging_) Q_EMIT corridorEndMoved(dragging_->first, dragging_->second, x_m, y_m, drag_id_);
}

void MapView::finish_end_drag() { dragging_.reset(); }

}  // namespace headway::widgets
