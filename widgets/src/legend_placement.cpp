// SPDX-License-Identifier: GPL-3.0-or-later
#include "legend_placement.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace headway::widgets {

namespace {

// The trajectories: every curve but the plan's outlines and corridors.
bool is_trajectory(const QCPCurve* c) {
  return c->name() != QLatin1String("plan outlines") && c->name() != QLatin1String("corridor centre lines");
}

struct Corners {
  std::vector<QPointF> points;  ///< the trajectories' points, in pixels
  QRectF data;                  ///< their bounding box, in pixels
  QRectF rect[4];               ///< the legend placed in each corner
};
const Qt::Alignment kCorners[4] = {Qt::AlignTop | Qt::AlignLeft, Qt::AlignTop | Qt::AlignRight,
                                   Qt::AlignBottom | Qt::AlignLeft, Qt::AlignBottom | Qt::AlignRight};

Corners corners_of(QCustomPlot& plot) {
  Corners k;
  QCPAxisRect* r = plot.axisRect();
  // The axes looked up once (a lookup per point was most of the time on a ten-hour walk).
  const QCPAxis* x_axis = r->axis(QCPAxis::atBottom);
  const QCPAxis* y_axis = r->axis(QCPAxis::atLeft);
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  std::size_t count = 0;
  for (int i = 0; i < plot.plottableCount(); ++i) {
    if (auto* c = qobject_cast<QCPCurve*>(plot.plottable(i)); c && is_trajectory(c)) count += static_cast<std::size_t>(c->dataCount());
  }
  k.points.reserve(count);
  for (int i = 0; i < plot.plottableCount(); ++i) {
    auto* c = qobject_cast<QCPCurve*>(plot.plottable(i));
    if (!c || !is_trajectory(c)) continue;
    for (const QCPCurveData& d : *c->data()) {
      if (std::isnan(d.key) || std::isnan(d.value)) continue;
      const QPointF p(x_axis->coordToPixel(d.key), y_axis->coordToPixel(d.value));
      k.points.push_back(p);
      x0 = std::min(x0, p.x());
      x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y());
      y1 = std::max(y1, p.y());
    }
  }
  if (k.points.empty()) return k;
  k.data = QRectF(QPointF(x0, y0), QPointF(x1, y1)).adjusted(-1.0, -1.0, 1.0, 1.0);
  const QRect area = r->rect();
  const QSize size = plot.legend->minimumOuterSizeHint();
  for (int j = 0; j < 4; ++j) {
    QRect q(QPoint(0, 0), size);
    if (kCorners[j].testFlag(Qt::AlignRight)) q.moveRight(area.right());
    else q.moveLeft(area.left());
    if (kCorners[j].testFlag(Qt::AlignBottom)) q.moveBottom(area.bottom());
    else q.moveTop(area.top());
    k.rect[j] = QRectF(q);
  }
  return k;
}

bool has_free_corner(const Corners& k) {
  return std::any_of(std::begin(k.rect), std::end(k.rect), [&](const QRectF& q) { return !q.intersects(k.data); });
}

}  // namespace

void make_room_for_legend(QCustomPlot& plot) {
  QCPAxisRect* r = plot.axisRect();
  if (!r || !plot.legend || !plot.legend->visible()) return;
  const Corners k = corners_of(plot);
  if (k.points.empty() || has_free_corner(k)) return;
  const QRect area = r->rect();
  const double w = area.width(), h = area.height(), pad = 8.0;
  if (w <= 0.0 || h <= 0.0) return;
  QCPAxis* x = r->axis(QCPAxis::atBottom);
  QCPAxis* y = r->axis(QCPAxis::atLeft);
  const double s = w / x->range().size();  // pixels per metre, the same on both axes
  // The trajectories in metres.
  const double x0 = x->pixelToCoord(k.data.left()), x1 = x->pixelToCoord(k.data.right());
  const double y0 = y->pixelToCoord(k.data.bottom()), y1 = y->pixelToCoord(k.data.top());
  const double dx = std::max(1e-6, x1 - x0), dy = std::max(1e-6, y1 - y0);
  const QSize legend = plot.legend->minimumOuterSizeHint();
  // Beside the data (the data moved right), or above it (moved down): whichever zooms out less.
  const double s_beside = std::min((w - legend.width() - 2.0 * pad) / dx, (h - 2.0 * pad) / dy);
  const double s_above = std::min((h - legend.height() - 2.0 * pad) / dy, (w - 2.0 * pad) / dx);
  const double s_new = std::min(s, std::max(s_beside, s_above));
  if (!(s_new > 0.0)) return;  // no room at all: the legend goes where it covers least
  if (s_beside >= s_above) {
    const double upper = x1 + pad / s_new;
    x->setRange(upper - w / s_new, upper);
    y->setRange(0.5 * (y0 + y1), h / s_new, Qt::AlignCenter);
  } else {
    const double lower = y0 - pad / s_new;
    y->setRange(lower, lower + h / s_new);
    x->setRange(0.5 * (x0 + x1), w / s_new, Qt::AlignCenter);
  }
}

void place_legend_off_the_data(QCustomPlot& plot) {
  QCPAxisRect* r = plot.axisRect();
  if (!r || !plot.legend || !plot.legend->visible()) return;
  const Corners k = corners_of(plot);
  if (k.points.empty()) return;
  Qt::Alignment best = kCorners[0];
  std::size_t fewest = k.points.size() + 1;
  for (int j = 0; j < 4; ++j) {
    if (!k.rect[j].intersects(k.data)) {  // a free corner: the first one wins
      best = kCorners[j];
      break;
    }
    const auto covered = static_cast<std::size_t>(
        std::count_if(k.points.begin(), k.points.end(), [&](const QPointF& p) { return k.rect[j].contains(p); }));
    if (covered < fewest) {
      fewest = covered;
      best = kCorners[j];
    }
  }
  r->insetLayout()->setInsetAlignment(0, best);
}

}  // namespace headway::widgets
