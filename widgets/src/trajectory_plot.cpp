// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/trajectory_plot.hpp"

#include <cmath>

#include "headway/widgets/method_style.hpp"
#include "legend_placement.hpp"
#include "plot_drawing.hpp"

namespace headway::widgets {

void TrajectoryPlot::show_analysis(const Analysis& a, const PlotContext& ctx) {
  reset(ctx.title + QStringLiteral(": trajectories"));
  set_axis_titles(QStringLiteral("x (m, east or plan right)"), QStringLiteral("y (m, north or plan up)"));
  if (ctx.plan && ctx.plan->image && !ctx.floor_image.isNull()) {
    const FloorImage& im = *ctx.plan->image;
    auto* pix = new QCPItemPixmap(this);
    pix->setPixmap(QPixmap::fromImage(ctx.floor_image));
    pix->setScaled(true, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
    pix->topLeft->setCoords(-im.origin_x_px * im.metres_per_pixel, im.origin_y_px * im.metres_per_pixel);
    pix->bottomRight->setCoords((ctx.floor_image.width() - im.origin_x_px) * im.metres_per_pixel,
                                (im.origin_y_px - ctx.floor_image.height()) * im.metres_per_pixel);
    pix->setLayer(QStringLiteral("background"));
    pix->setClipToAxisRect(true);
  }
  if (ctx.plan && !ctx.plan->outlines.empty()) {  // a vector plan's shapes, as one curve with gaps
    QVector<double> x, y;
    for (const PlanOutline& o : ctx.plan->outlines) {
      for (const auto& [px, py] : o.points_m) {
        x.push_back(px);
        y.push_back(py);
      }
      x.push_back(std::nan(""));
      y.push_back(std::nan(""));
    }
    add_curve(this, x, y, QPen(QColor(120, 120, 120), 1.0), QStringLiteral("plan outlines"));
  }
  if (ctx.plan) {
    bool first = true;
    for (const Corridor& c : ctx.plan->corridors) {
      QCPCurve* cc = add_curve(this, {c.x0_m, c.x1_m}, {c.y0_m, c.y1_m}, QPen(kCorridorColor, 1.2, Qt::DashLine),
                               QStringLiteral("corridor centre lines"));
      if (!first) cc->removeFromLegend();
      first = false;
    }
  }
  if (!a.recording().truth.empty()) {
    QVector<double> x, y;
    for (const TruthPoint& p : a.recording().truth) {
      x.push_back(p.x_m);
      y.push_back(p.y_m);
    }
    QCPCurve* t = fill_curve(new_path_curve(), x, y, QPen(kTruthColor, 1.5), QStringLiteral("truth (reference points)"));
    t->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, kTruthColor, Qt::white, 6));
  }
  auto track_curve = [&](const Track& tr, const QPen& pen, const QString& name) {
    QVector<double> x{a.pdr().start_x_m}, y{a.pdr().start_y_m};
    for (std::size_t i = 0; i < a.pdr().steps.size(); ++i) {
      if (!a.pdr().steps[i].integrated) continue;
      x.push_back(tr.x_m[i]);
      y.push_back(tr.y_m[i]);
    }
    fill_curve(new_path_curve(), x, y, line_pen(pen.color(), pen.widthF(), x.size()), name);
  };
  if (a.methods) {
    for (Method m : kMethods) {
      if (a.has(m) && ctx.visible_method(m)) track_curve(a.result(m).track, QPen(method_color(m), 1.8), method_label(m));
    }
  } else {
    track_curve(a.raw_track, QPen(method_color(Method::ohd), 1.8), QStringLiteral("raw heading"));
  }
  for (const PlotContext::BroughtTrack& b : ctx.brought) {
    const QVector<double> x(b.track.x_m.begin(), b.track.x_m.end()), y(b.track.y_m.begin(), b.track.y_m.end());
    fill_curve(new_path_curve(), x, y, line_pen(method_color(b.method), 1.8, x.size()), method_label(b.method));
  }
  QCPCurve* start = add_curve(this, {a.pdr().start_x_m}, {a.pdr().start_y_m}, QPen(Qt::black), QStringLiteral("start"));
  start->setLineStyle(QCPCurve::lsNone);
  start->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssStar, QPen(Qt::black, 2), QBrush(Qt::yellow), 14));
  legend->setVisible(true);
  axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignLeft);
  prepare_for_size(width(), height());
}

void TrajectoryPlot::prepare_for_size(int width, int height) {
  rescaleAxes();
  // A margin, then metres square: widen whichever axis is too short for the plot's shape.
  const double pad_x = 0.05 * xAxis->range().size() + 1.0, pad_y = 0.05 * yAxis->range().size() + 1.0;
  xAxis->setRange(xAxis->range().lower - pad_x, xAxis->range().upper + pad_x);
  yAxis->setRange(yAxis->range().lower - pad_y, yAxis->range().upper + pad_y);
  if (width > 0 && height > 0) {
    setViewport(QRect(0, 0, width, height));
    plotLayout()->setOuterRect(QRect(0, 0, width, height));
    plotLayout()->update(QCPLayoutElement::upPreparation);
    plotLayout()->update(QCPLayoutElement::upMargins);
    plotLayout()->update(QCPLayoutElement::upLayout);
  }
  const QRect r = axisRect()->rect();
  if (r.width() <= 0 || r.height() <= 0) return;
  const double mx = xAxis->range().size() / r.width(), my = yAxis->range().size() / r.height();
  if (mx > my) yAxis->setRange(yAxis->range().center(), mx * r.height(), Qt::AlignCenter);
  else xAxis->setRange(xAxis->range().center(), my * r.width(), Qt::AlignCenter);
  make_room_for_legend(*this);
  place_legend_off_the_data(*this);
}

}  // namespace headway::widgets
