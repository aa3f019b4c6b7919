#include "headway/widgets/map_view.hpp"

#include <QKeyEvent>
#include <QMouseEvent>
#include <cmath>

#include "headway/widgets/method_style.hpp"

namespace headway::widgets {

MapView::MapView(QWidget* parent) : TrajectoryPlot(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(320, 240);
}

void MapView::show_analysis(const Analysis& a, const PlotContext& ctx) {
  const QCPRange xr = xAxis->range(), yr = yAxis->range();
  TrajectoryPlot::show_analysis(a, ctx);  // clears items: the helpers are made anew
  rubber_ = nullptr;
  cursor_ = nullptr;
  selection_ = nullptr;
  plan_ = ctx.plan;
  if (view_set_) {  // keep the user's zoom and pan across recomputations
    xAxis->setRange(xr);
    yAxis->setRange(yr);
  }
  view_set_ = true;
  const Track& t = a.methods ? a.khd.track : a.raw_track;
  cursor_track_.clear();
  for (std::size_t i = 0; i < a.pdr().steps.size(); ++i) cursor_track_.emplace_back(t.x_m[i], t.y_m[i]);
  if (selected_ && (!plan_ || *selected_ >= static_cast<int>(plan_->corridors.size()))) selected_.reset();
  draw_selection();
  replot(QCustomPlot::rpQueuedReplot);
}

void MapView::set_draw_mode(bool on) {
  draw_mode_ = on;
  setCursor(on ? Qt::CrossCursor : Qt::ArrowCursor);
  setInteraction(QCP::iRangeDrag, !on);
}

void MapView::pick_points(int count) {
  pick_remaining_ = count;
  picked_.clear();
  setCursor(count > 0 ? Qt::CrossCursor : (draw_mode_ ? Qt::CrossCursor : Qt::ArrowCursor));
}

void MapView::click_at(double x_m, double y_m) {
  if (pick_remaining_ <= 0) return;
  picked_.push_back(QPointF(x_m, y_m));
  if (--pick_remaining_ == 0) {
    setCursor(draw_mode_ ? Qt::CrossCursor : Qt::ArrowCursor);
    Q_EMIT pointsPicked(picked_);
  }
}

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

void MapView::set_cursor_step(int step) {
  AnalysisPlot::set_cursor_step(step);  // records the step (the map draws its own marker)
  if (!cursor_) {
    cursor_ = new QCPCurve(xAxis, yAxis);
    cursor_->setLineStyle(QCPCurve::lsNone);
    cursor_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(Qt::black, 2), QBrush(QColor(255, 230, 0)), 13));
    cursor_->removeFromLegend();
  }
  cursor_->data()->clear();
  if (step >= 0 && step < static_cast<int>(cursor_track_.size())) {
    const auto [x, y] = cursor_track_[static_cast<std::size_t>(step)];
    cursor_->addData(0, x, y);
  }
  replot(QCustomPlot::rpQueuedReplot);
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

void MapView::mousePressEvent(QMouseEvent* e) {
  const QPointF px = e->position();
  if (e->button() == Qt::LeftButton && pick_remaining_ > 0) {
    click_at(xAxis->pixelToCoord(px.x()), yAxis->pixelToCoord(px.y()));
    return;
  }
  if (e->button() == Qt::LeftButton && draw_mode_) {
    draw_start_ = QPointF(xAxis->pixelToCoord(px.x()), yAxis->pixelToCoord(px.y()));
    rubber_ = new QCPItemLine(this);
    rubber_->setPen(QPen(QColor(255, 140, 0), 2, Qt::DashLine));
    rubber_->start->setCoords(*draw_start_);
    rubber_->end->setCoords(*draw_start_);
    return;
  }
  if (e->button() == Qt::LeftButton) {
    if (const auto end = end_near(px)) {
      setInteraction(QCP::iRangeDrag, false);
      begin_end_drag(end->first, end->second);
      set_selected_corridor(end->first);
      Q_EMIT corridorSelected(end->first);
      return;
    }
    const auto c = corridor_near(px);
    set_selected_corridor(c);
    Q_EMIT corridorSelected(c ? *c : -1);
  }
  TrajectoryPlot::mousePressEvent(e);
}

void MapView::mouseMoveEvent(QMouseEvent* e) {
  const QPointF px = e->position();
  if (draw_start_ && rubber_) {
    rubber_->end->setCoords(xAxis->pixelToCoord(px.x()), yAxis->pixelToCoord(px.y()));
    replot(QCustomPlot::rpQueuedReplot);
    return;
  }
  if (dragging_) {
    drag_end_to(xAxis->pixelToCoord(px.x()), yAxis->pixelToCoord(px.y()));
    return;
  }
  TrajectoryPlot::mouseMoveEvent(e);
}

void MapView::mouseReleaseEvent(QMouseEvent* e) {
  if (draw_start_) {
    const QPointF end(xAxis->pixelToCoord(e->position().x()), yAxis->pixelToCoord(e->position().y()));
    if (rubber_) removeItem(rubber_);
    rubber_ = nullptr;
    const QPointF start = *draw_start_;
    draw_start_.reset();
    if (std::hypot(end.x() - start.x(), end.y() - start.y()) >= 0.5) {
      Q_EMIT corridorDrawn(start.x(), start.y(), end.x(), end.y());
    }
    replot(QCustomPlot::rpQueuedReplot);
    return;
  }
  if (dragging_) {
    finish_end_drag();
    setInteraction(QCP::iRangeDrag, !draw_mode_);
    return;
  }
  TrajectoryPlot::mouseReleaseEvent(e);
}

void MapView::keyPressEvent(QKeyEvent* e) {
  if ((e->key() == Qt::Key_Delete || e->key() == Qt::Key_Backspace) && selected_) {
    Q_EMIT corridorDeleteRequested(*selected_);
    return;
  }
  TrajectoryPlot::keyPressEvent(e);
}

}  // namespace headway::widgets
