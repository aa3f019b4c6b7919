// SPDX-License-Identifier: GPL-3.0-or-later
// The map during a live walk: MPF's cloud as it comes, the view following the walker.
#include "headway/widgets/map_view.hpp"
#include "particle_cloud_layer.hpp"

namespace headway::widgets {

void MapView::set_live_cloud(int step, const std::vector<Particle>& cloud, const std::vector<std::array<double, 4>>& killed,
                             const MapMatchingStepInfo& info) {
  live_cloud_ = true;
  cloud_->set_cloud(step, cloud, killed, info);
  cloud_step_ = step;
  replot(QCustomPlot::rpQueuedReplot);
}

void MapView::clear_live_cloud() {
  if (!live_cloud_) return;
  live_cloud_ = false;
  cloud_->clear_cloud();
  cloud_step_ = -1;
  replot(QCustomPlot::rpQueuedReplot);
}

void MapView::follow(double x_m, double y_m, std::optional<double> zoom_to_m) {
  const QRect r = axisRect()->rect();
  if (zoom_to_m && r.height() > 0) {  // metres square, `zoom_to_m` high, the walker in the middle
    yAxis->setRange(y_m, *zoom_to_m, Qt::AlignCenter);
    xAxis->setRange(x_m, *zoom_to_m * r.width() / r.height(), Qt::AlignCenter);
    replot(QCustomPlot::rpQueuedReplot);
    return;
  }
  const QCPRange x = xAxis->range(), y = yAxis->range();
  const bool inside = x_m > x.lower + 0.25 * x.size() && x_m < x.upper - 0.25 * x.size() &&
                      y_m > y.lower + 0.25 * y.size() && y_m < y.upper - 0.25 * y.size();
  if (inside) return;
  xAxis->setRange(x_m, x.size(), Qt::AlignCenter);
  yAxis->setRange(y_m, y.size(), Qt::AlignCenter);
  replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace headway::widgets
