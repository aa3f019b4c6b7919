// SPDX-License-Identifier: GPL-3.0-or-later
// The main window's walls tools (Plan › Walls and the Walls toolbar): the walls layer shown over
// the floor image, the brush that paints or erases walls on it, the brush's radius, and going back
// to the image's own walls.
#include <QActionGroup>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMenu>
#include <QToolBar>

#include "headway/widgets/map_view.hpp"
#include "main_window.hpp"

namespace headway::gui {

void MainWindow::build_walls_tools(QMenu* plan) {
  QMenu* walls = plan->addMenu(tr("&Walls"));
  walls_shown_ = walls->addAction(tr("Show the &walls layer"));
  walls_shown_->setCheckable(true);
  walls_shown_->setToolTip(tr("The walls MPF can walk in, over the floor image: painted ones, else the image's mask, "
                              "else found from its colours"));
  paint_walls_ = walls->addAction(tr("&Paint walls"));
  paint_walls_->setCheckable(true);
  paint_walls_->setToolTip(tr("Press and drag on the map to paint a wall (one stroke, one undo step)"));
  erase_walls_ = walls->addAction(tr("&Erase walls (open a door)"));
  erase_walls_->setCheckable(true);
  erase_walls_->setToolTip(tr("Press and drag on the map to make walls walkable: a door, a passage"));
  walls->addSeparator();
  discard_walls_ = walls->addAction(tr("&Discard the painted walls"), &session_, &Session::discard_painted_walls);
  // One tool at a time on the map: drawing a corridor, painting or erasing walls.
  auto* tools = new QActionGroup(this);
  tools->setExclusionPolicy(QActionGroup::ExclusionPolicy::ExclusiveOptional);
  for (QAction* a : {draw_, paint_walls_, erase_walls_}) tools->addAction(a);
  brush_radius_ = new QDoubleSpinBox;
  brush_radius_->setRange(0.1, 10.0);
  brush_radius_->setSingleStep(0.1);
  brush_radius_->setDecimals(2);
  brush_radius_->setValue(map_->brush_radius_m());
  brush_radius_->setSuffix(tr(" m"));
  brush_radius_->setToolTip(tr("The brush's radius, in metres of the plan"));
  connect(brush_radius_, &QDoubleSpinBox::valueChanged, map_, &widgets::MapView::set_brush_radius_m);
  connect(walls_shown_, &QAction::toggled, this, [this](bool on) {
    if (!on) {  // no brush on walls that are not shown
      paint_walls_->setChecked(false);
      erase_walls_->setChecked(false);
    }
    refresh_walls();
  });
  connect(paint_walls_, &QAction::toggled, this, &MainWindow::brush_changed);
  connect(erase_walls_, &QAction::toggled, this, &MainWindow::brush_changed);
  connect(map_, &widgets::MapView::wallStroke, this, [this](const WallStroke& stroke) {
    session_.paint_walls(stroke);
    refresh_walls();  // also where the stroke changed nothing: the preview goes
  });
}

void MainWindow::add_walls_toolbar() {
  QToolBar* tb = addToolBar(tr("Walls"));
  tb->setObjectName(QStringLiteral("walls toolbar"));
  tb->addAction(walls_shown_);
  tb->addAction(paint_walls_);
  tb->addAction(erase_walls_);
  tb->addWidget(new QLabel(tr(" Brush radius ")));
  tb->addWidget(brush_radius_);
}

void MainWindow::brush_changed() {
  const bool on = paint_walls_->isChecked() || erase_walls_->isChecked();
  if (on && !walls_shown_->isChecked()) walls_shown_->setChecked(true);  // the brush paints what is shown
  if (on && !map_->walls_shown()) {  // no walls to paint on: said by refresh_walls
    paint_walls_->setChecked(false);
    erase_walls_->setChecked(false);
    return;
  }
  map_->set_wall_brush(paint_walls_->isChecked()   ? widgets::WallBrush::paint
                       : erase_walls_->isChecked() ? widgets::WallBrush::erase
                                                   : widgets::WallBrush::off);
}

void MainWindow::refresh_walls() {
  if (!walls_shown_ || !walls_shown_->isChecked()) {
    map_->set_walls(nullptr, {});
    return;
  }
  QString why;
  const auto walls = session_.walls_layer(&why);
  if (!walls) {
    map_->set_walls(nullptr, {});
    log(tr("No walls layer: %1").arg(why), true);
    walls_shown_->setChecked(false);
    return;
  }
  // Where walls were painted, the image's own tell the corrections apart.
  map_->set_walls(walls, *session_.project().plan->image, session_.project().painted_walls ? session_.image_walls() : nullptr);
}

}  // namespace headway::gui
