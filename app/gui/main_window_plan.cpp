// SPDX-License-Identifier: GPL-3.0-or-later
// The main window's plan tools (the Plan menu): open a plan, import GeoJSON, load, scale and place
// a floor image, set the plan's north, suggest corridor directions.
#include <QDialog>
#include <QDialogButtonBox>
#include <QFile>
#include <QFileDialog>
#include <QInputDialog>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QVBoxLayout>
#include <cmath>
#include <cstring>

#include "headway/base/angles.hpp"
#include "headway/widgets/map_view.hpp"
#include "main_window.hpp"

namespace headway::gui {

void MainWindow::open_plan() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open a Headway plan"), QString(), tr("Plans (*.json)"));
  if (path.isEmpty()) return;
  try {
    Plan p = read_plan(path.toStdString());
    if (p.image && !p.image->path.empty()) {
      p.image->path = resolve_project_path(path.toStdString(), p.image->path);  // absolute until saved
    }
    session_.set_plan(p, tr("Open plan"));
  } catch (const std::exception& e) {
    log(QString::fromStdString(e.what()), true);
  }
}

void MainWindow::build_plan_menu() {
  QMenu* plan = menuBar()->addMenu(tr("&Plan"));
  plan->addAction(tr("&Import a GeoJSON floor plan (lon/lat)…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Import a GeoJSON floor plan"), QString(),
                                                      tr("GeoJSON (*.json *.geojson)"));
    if (!path.isEmpty()) import_geojson(path);
  });
  plan->addAction(tr("Load floor &image…"), this, &MainWindow::load_floor_image_dialog);
  plan->addAction(tr("&Scale the floor image by two points…"), this, [this] {
    log(tr("Click two points of the floor image whose distance you know."), false);
    map_->pick_points(2);
  });
  plan->addAction(tr("Set the &origin by a click…"), this, [this] {
    log(tr("Click the point that becomes (0, 0): where the walk starts."), false);
    map_->pick_points(1);
  });
  plan->addAction(tr("Set the plan's &north…"), this, [this] {
    bool ok = false;
    const double v = QInputDialog::getDouble(this, tr("The plan's north"),
                                             tr("Azimuth of the plan's up, clockwise from north (°):"),
                                             session_.project().plan ? session_.project().plan->up_azimuth_deg : 0.0,
                                             -360.0, 360.0, 3, &ok);
    if (ok) set_plan_north(v);
  });
  plan->addAction(tr("Suggest corridor &directions…"), this, &MainWindow::suggest_directions_dialog);
  build_walls_tools(plan);
  connect(map_, &widgets::MapView::pointsPicked, this, [this](const QVector<QPointF>& pts) {
    if (pts.size() == 1) {
      set_plan_origin(pts.front());
    } else if (pts.size() == 2 && interactive_) {
      bool ok = false;
      const double d = QInputDialog::getDouble(this, tr("Scale the floor image"), tr("Distance between the points (m):"),
                                               10.0, 0.01, 10000.0, 3, &ok);
      if (ok) scale_floor_image(pts[0], pts[1], d);
    }
  });
}

bool MainWindow::import_geojson(const QString& path) {
  try {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) throw std::runtime_error(path.toStdString() + ": cannot open the file");
    std::optional<std::pair<double, double>> origin;
    if (const auto rec = session_.recording(); rec && rec->origin_lat_deg) {
      origin = std::make_pair(*rec->origin_lat_deg, *rec->origin_lon_deg);  // aligned with the geodetic truth
    }
    const GeoJsonPlan g = import_geojson_plan(f.readAll().toStdString(), path.toStdString(), origin);
    Plan p = session_.project().plan.value_or(Plan{});
    p.outlines = g.plan.outlines;
    session_.set_plan(p, tr("Import GeoJSON plan"));
    log(tr("Imported %1 shapes from %2, about %3° N, %4° E").arg(g.plan.outlines.size()).arg(path)
            .arg(g.origin_lat_deg, 0, 'f', 6).arg(g.origin_lon_deg, 0, 'f', 6), false);
    return true;
  } catch (const std::exception& e) {
    log(QString::fromStdString(e.what()), true);
    return false;
  }
}

void MainWindow::scale_floor_image(QPointF a, QPointF b, double distance_m) {
  Plan p = session_.project().plan.value_or(Plan{});
  const double measured = std::hypot(b.x() - a.x(), b.y() - a.y());
  if (!p.image || !(measured > 0.0) || !(distance_m > 0.0)) {
    log(tr("Scaling needs a floor image and two distinct points."), true);
    return;
  }
  p.image->metres_per_pixel *= distance_m / measured;
  session_.set_plan(p, tr("Scale floor image"));
  log(tr("Floor image scale: %1 m per pixel").arg(p.image->metres_per_pixel, 0, 'g', 6), false);
}

void MainWindow::set_plan_origin(QPointF o) {
  Plan p = session_.project().plan.value_or(Plan{});
  if (p.image) {
    p.image->origin_x_px += o.x() / p.image->metres_per_pixel;
    p.image->origin_y_px -= o.y() / p.image->metres_per_pixel;
  }
  for (Corridor& c : p.corridors) {
    c.x0_m -= o.x();
    c.x1_m -= o.x();
    c.y0_m -= o.y();
    c.y1_m -= o.y();
  }
  for (PlanOutline& outline : p.outlines) {
    for (auto& [x, y] : outline.points_m) {
      x -= o.x();
      y -= o.y();
    }
  }
  session_.set_plan(p, tr("Set plan origin"));
}

void MainWindow::set_plan_north(double up_azimuth_deg) {
  Plan p = session_.project().plan.value_or(Plan{});
  p.up_azimuth_deg = up_azimuth_deg;
  session_.set_plan(p, tr("Set the plan's north"));
}

std::vector<SuggestedDirection> MainWindow::suggest_directions() const {
  const auto& plan = session_.project().plan;
  if (plan) {
    const auto segments = plan_segments(*plan);
    if (!segments.empty()) return headway::suggest_directions(segments);
  }
  const QImage& img = session_.floor_image();
  if (img.isNull()) return {};
  const QImage grey = img.convertToFormat(QImage::Format_Grayscale8);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(grey.width()) * static_cast<std::size_t>(grey.height()));
  for (int y = 0; y < grey.height(); ++y) {
    std::memcpy(bytes.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(grey.width()), grey.constScanLine(y),
                static_cast<std::size_t>(grey.width()));
  }
  return suggest_directions_from_image(bytes, grey.width(), grey.height());
}

void MainWindow::accept_directions(const std::vector<double>& axes_deg) {
  if (axes_deg.empty()) return;
  Plan p = session_.project().plan.value_or(Plan{});
  for (double a : axes_deg) {
    p.extra_directions_deg.push_back(wrap360(a));
    p.extra_directions_deg.push_back(wrap360(a + 180.0));
  }
  session_.set_plan(p, tr("Accept suggested directions"));
}

void MainWindow::suggest_directions_dialog() {
  const auto suggested = suggest_directions();
  if (suggested.empty()) {
    log(tr("Nothing to suggest from: the plan has no outlines or corridors and no floor image."), true);
    return;
  }
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Suggested corridor directions"));
  auto* layout = new QVBoxLayout(&dialog);
  layout->addWidget(new QLabel(tr("Dominant directions of the plan's geometry. Tick the ones the walk follows:")));
  auto* list = new QListWidget;
  for (const SuggestedDirection& s : suggested) {
    auto* item = new QListWidgetItem(tr("%1° and %2°  (strength %3)")
                                         .arg(s.direction_deg, 0, 'f', 1)
                                         .arg(wrap360(s.direction_deg + 180.0), 0, 'f', 1)
                                         .arg(s.strength, 0, 'f', 2));
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(s.strength > 0.5 ? Qt::Checked : Qt::Unchecked);
    item->setData(Qt::UserRole, s.direction_deg);
    list->addItem(item);
  }
  layout->addWidget(list);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  layout->addWidget(buttons);
  if (dialog.exec() != QDialog::Accepted) return;
  std::vector<double> chosen;
  for (int i = 0; i < list->count(); ++i) {
    if (list->item(i)->checkState() == Qt::Checked) chosen.push_back(list->item(i)->data(Qt::UserRole).toDouble());
  }
  accept_directions(chosen);
}

void MainWindow::load_floor_image_dialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Load a floor image"), QString(), tr("Images (*.png *.jpg *.jpeg)"));
  if (path.isEmpty()) return;
  bool ok = false;
  const double mpp = QInputDialog::getDouble(this, tr("Image scale"), tr("Metres per pixel:"), 0.05, 1e-4, 10.0, 4, &ok);
  if (!ok) return;
  Plan p = session_.project().plan.value_or(Plan{});
  FloorImage image;
  image.path = path.toStdString();
  image.metres_per_pixel = mpp;
  p.image = image;
  session_.set_plan(p, tr("Load floor image"));
  log(tr("Floor image placed with its top-left corner at (0, 0); edit the plan's origin_px to move it."), false);
}

}  // namespace headway::gui
