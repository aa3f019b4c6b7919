// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/map_view.hpp"

#include <QKeyEvent>
#include <QMouseEvent>
#include <algorithm>
#include <cmath>

#include "decimated_curve.hpp"
#include "headway/widgets/method_style.hpp"
#include "legend_placement.hpp"
#include "particle_cloud_layer.hpp"
#include "walls_layer.hpp"

namespace headway::widgets {

MapView::MapView(QWidget* parent) : TrajectoryPlot(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(320, 240);
  // Above the trajectories: MPF's particles, then the walkers' markers.
  addLayer(QStringLiteral("particles"), layer(QStringLiteral("main")), QCustomPlot::limAbove);
  addLayer(QStringLiteral("walkers"), layer(QStringLiteral("particles")), QCustomPlot::limAbove);
  cloud_ = new ParticleCloudLayer(this, QStringLiteral("particles"));
  // The walls over the floor image, under the grid lines and the trajectories.
  addLayer(QStringLiteral("walls"), layer(QStringLiteral("background")), QCustomPlot::limAbove);
  walls_ = new WallsLayer(this, QStringLiteral("walls"));
}

QCPCurve* MapView::new_path_curve() { return new DecimatedCurve(xAxis, yAxis); }

void MapView::show_analysis(const Analysis& a, const PlotContext& ctx) {
  const QCPRange xr = xAxis->range(), yr = yAxis->range();
  const bool first_view = !view_set_;
  TrajectoryPlot::show_analysis(a, ctx);  // clears items: the helpers are made anew
  rubber_ = nullptr;
  selection_ = nullptr;
  plan_ = ctx.plan;
  if (view_set_) {  // keep the user's zoom and pan across recomputations
    xAxis->setRange(xr);
    yAxis->setRange(yr);
    place_legend_off_the_data(*this);
  }
  view_set_ = true;
  walkers_.clear();
  auto add_walker = [&](const Track& t, const QString& name, const QColor& color) {
    Walker w;
    w.name = name;
    w.color = color;
    w.x_m = t.x_m;
    w.y_m = t.y_m;
    w.x0_m = a.pdr().start_x_m;
    w.y0_m = a.pdr().start_y_m;
    for (int k = 0; k < plottableCount(); ++k) {  // the trajectory TrajectoryPlot drew under that name
      if (auto* c = qobject_cast<QCPCurve*>(plottable(k)); c && c->name() == name) {
        w.full = c;
        w.full_pen = c->pen();
      }
    }
    walkers_.push_back(std::move(w));
  };
  if (a.methods) {
    for (Method m : kMethods) {
      if (a.has(m) && ctx.visible_method(m)) add_walker(a.result(m).track, method_label(m), method_color(m));
    }
  } else {
    add_walker(a.raw_track, QStringLiteral("raw heading"), method_color(Method::ohd));
  }
  apply_trail_style();
  // The cloud is replayed from the analysis; one shown again (a method toggled) keeps its replay.
  const bool mpf_shown = a.has(Method::mpf) && ctx.visible_method(Method::mpf);
  if (!mpf_shown) {
    replay_.clear();
    replayed_walls_.reset();
  } else if (a.walls != replayed_walls_) {
    replay_.reset(a);
    replayed_walls_ = a.walls;
  }
  if (!live_cloud_) {
    cloud_step_ = -1;
    cloud_->clear_cloud();
  }
  if (first_view && cloud_on_ && !replay_.empty()) frame_walk();
  if (cursor_step() >= 0) set_cursor_step(std::min(cursor_step(), static_cast<int>(a.pdr().steps.size()) - 1));
  if (selected_ && (!plan_ || *selected_ >= static_cast<int>(plan_->corridors.size()))) selected_.reset();
  draw_selection();
  replot(QCustomPlot::rpQueuedReplot);
}

void MapView::set_draw_mode(bool on) {
  draw_mode_ = on;
  update_cursor();
}

void MapView::pick_points(int count) {
  pick_remaining_ = count;
  picked_.clear();
  update_cursor();
}

void MapView::click_at(double x_m, double y_m) {
  if (pick_remaining_ <= 0) return;
  picked_.push_back(QPointF(x_m, y_m));
  if (--pick_remaining_ == 0) {
    update_cursor();
    Q_EMIT pointsPicked(picked_);
  }
}

void MapView::set_cursor_step(int step) { set_cursor_progress(step, 1.0); }

void MapView::set_cursor_progress(int step, double fraction) {
  AnalysisPlot::set_cursor_step(step);  // records the step (the map draws its own markers)
  fraction = std::clamp(std::isfinite(fraction) ? fraction : 1.0, 0.0, 1.0);
  for (Walker& w : walkers_) {
    const int n = static_cast<int>(w.x_m.size());
    const bool shown = step >= 0 && step < n;
    if (!w.head) {
      w.head = new QCPCurve(xAxis, yAxis);
      w.head->setLineStyle(QCPCurve::lsNone);
      w.head->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(Qt::black, 1.5), QBrush(w.color), 12));
      w.head->removeFromLegend();
      w.head->setLayer(QStringLiteral("walkers"));
    }
    w.head->data()->clear();
    double hx = 0.0, hy = 0.0;
    if (shown) {  // between the position after the previous step and after this one
      const auto k = static_cast<std::size_t>(step);
      const double px = k == 0 ? w.x0_m : w.x_m[k - 1], py = k == 0 ? w.y0_m : w.y_m[k - 1];
      hx = px + fraction * (w.x_m[k] - px);
      hy = py + fraction * (w.y_m[k] - py);
      w.head->addData(0, hx, hy);
    }
    if (!trails_) continue;
    if (!w.trail) {
      w.trail = new DecimatedCurve(xAxis, yAxis);
      w.trail->setName(w.name);
      if (w.full) w.full->removeFromLegend();
    }
    // The start and the position after each earlier step, then the walker: only the steps since
    // the last frame are added (a step back cuts the trail), so a frame costs the same at any length.
    const std::size_t before_walker = shown ? static_cast<std::size_t>(step) + 1 : 0;
    w.trail->truncate(before_walker);
    for (std::size_t i = w.trail->points(); i < before_walker; ++i) {
      w.trail->append(i == 0 ? w.x0_m : w.x_m[i - 1], i == 0 ? w.y0_m : w.y_m[i - 1]);
    }
    if (shown) w.trail->set_tip(hx, hy);
    else w.trail->clear_tip();
    const int points = shown ? step + 2 : 0;
    w.trail->setPen(QPen(w.color, points > 1500 ? 1.0 : 2.5));  // wide pens are slow on long curves
  }
  update_cloud(step);
  replot(QCustomPlot::rpQueuedReplot);
}

void MapView::set_particle_cloud(bool on) {
  if (cloud_on_ == on) return;
  cloud_on_ = on;
  if (on && !replay_.empty()) frame_walk();
  update_cloud(cursor_step());
  replot(QCustomPlot::rpQueuedReplot);
}

void MapView::frame_walk() {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const Walker& w : walkers_) {
    for (std::size_t k = 0; k <= w.x_m.size(); ++k) {
      const double x = k == 0 ? w.x0_m : w.x_m[k - 1], y = k == 0 ? w.y0_m : w.y_m[k - 1];
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  }
  const QRect r = axisRect()->rect();
  if (!(x1 >= x0) || r.width() <= 0 || r.height() <= 0) return;
  // Metres square, with a strip on the left as wide as the legend: it then covers no trajectory.
  const double pad_m = 0.1 * std::max(x1 - x0, y1 - y0) + 4.0;
  const double legend_px = legend && legend->visible() ? legend->outerRect().width() + 12.0 : 0.0;
  const double free_px = std::max(r.width() - legend_px, 0.5 * r.width());
  const double m_per_px = std::max((x1 - x0 + 2.0 * pad_m) / free_px, (y1 - y0 + 2.0 * pad_m) / r.height());
  const double right_m = x1 + pad_m + 0.5 * (free_px * m_per_px - (x1 - x0 + 2.0 * pad_m));
  xAxis->setRange(right_m - r.width() * m_per_px, right_m);
  yAxis->setRange(0.5 * (y0 + y1), r.height() * m_per_px, Qt::AlignCenter);
  place_legend_off_the_data(*this);
  replot(QCustomPlot::rpQueuedReplot);
}

void MapView::update_cloud(int step) {
  if (live_cloud_) return;  // a live walk's cloud is drawn as it comes
  if (!cloud_on_ || replay_.empty() || step < 0 || step >= static_cast<int>(replay_.step_count())) {
    cloud_->clear_cloud();
    cloud_step_ = -1;
    return;
  }
  if (step == cloud_step_) return;  // playback moves the walkers within a step: the cloud stays
  const MapMatchingFilter* f = replay_.seek(static_cast<std::size_t>(step));
  cloud_->set_cloud(step, f->particles(), f->killed_moves(), replay_.step_info());
  cloud_step_ = step;
}

MapView::CloudShown MapView::cloud_shown() const {
  CloudShown c;
  if (cloud_step_ < 0) return c;
  c.step = cloud_step_;
  c.live_points = cloud_->live_points();
  c.killed_moves = cloud_->killed_moves();
  c.caption = cloud_->caption();
  return c;
}

void MapView::set_trails(bool on) {
  if (trails_ == on) return;
  trails_ = on;
  apply_trail_style();
  set_cursor_step(cursor_step());
}

void MapView::apply_trail_style() {
  for (Walker& w : walkers_) {
    if (w.full) {
      QPen pen = w.full_pen;
      if (trails_) {  // faint, yet opaque: translucent strokes are slow in the raster engine
        const QColor c = w.full_pen.color();
        pen.setColor(QColor((c.red() + 3 * 255) / 4, (c.green() + 3 * 255) / 4, (c.blue() + 3 * 255) / 4));
        pen.setWidthF(1.0);
      }
      w.full->setPen(pen);
    }
    if (w.trail) w.trail->setVisible(trails_);
    if (w.full && w.trail) {  // the legend names what is drawn boldly
      if (trails_) {
        w.full->removeFromLegend();
        w.trail->addToLegend();
      } else {
        w.trail->removeFromLegend();
        w.full->addToLegend();
      }
    }
  }
}

std::vector<MapView::WalkerMark> MapView::walker_marks() const {
  std::vector<WalkerMark> out;
  for (const Walker& w : walkers_) {
    if (!w.head || w.head->data()->isEmpty()) continue;
    WalkerMark m;
    m.name = w.name;
    m.x_m = w.head->data()->begin()->key;
    m.y_m = w.head->data()->begin()->value;
    m.trail_points = trails_ && w.trail ? w.trail->dataCount() : 0;
    m.trail_points_drawn = trails_ && w.trail ? w.trail->drawn_points() : 0;
    if (m.trail_points > 0) {
      m.trail_tip_x_m = (w.trail->data()->constEnd() - 1)->key;
      m.trail_tip_y_m = (w.trail->data()->constEnd() - 1)->value;
    }
    out.push_back(m);
  }
  return out;
}

void MapView::mousePressEvent(QMouseEvent* e) {
  const QPointF px = e->position();
  if (e->button() == Qt::LeftButton && pick_remaining_ > 0) {
    click_at(xAxis->pixelToCoord(px.x()), yAxis->pixelToCoord(px.y()));
    return;
  }
  if (brush_mouse(e)) return;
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
  if (brush_mouse(e)) return;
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
  if (brush_mouse(e)) return;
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
    update_cursor();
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
