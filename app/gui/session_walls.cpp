// SPDX-License-Identifier: GPL-3.0-or-later
// The session's walls layer: the walls shown over the floor image, the brush strokes painted on
// them (each one undo step), and the painted walls written as a walls mask beside the project when
// it is saved.
#include <QDir>
#include <QFileInfo>

#include "edit_commands.hpp"
#include "headway/pipeline/mpf_walls.hpp"
#include "headway/plan/wall_mask.hpp"
#include "session.hpp"

namespace headway::gui {
namespace {

const std::string kNotRun = ": MPF did not run";

// MPF's reason, said of the walls layer.
QString why_no_walls(const MpfWalls& w) {
  std::string why = w.why_not;
  if (why.size() > kNotRun.size() && why.compare(why.size() - kNotRun.size(), kNotRun.size(), kNotRun) == 0) {
    why.resize(why.size() - kNotRun.size());
  }
  return QString::fromStdString(w.why_not_file.empty() ? why : w.why_not_file + ": " + why);
}

bool has_image(const Project& p) { return p.plan && p.plan->image && !p.plan->image->path.empty(); }

}  // namespace

QString Session::plan_file() const { return project_path_.isEmpty() ? recording_path() : project_path_; }

QString Session::walls_mask_path(const QString& project_file) {
  const QFileInfo f(project_file);
  return f.absoluteDir().filePath(f.completeBaseName() + QStringLiteral(".walls.png"));
}

std::shared_ptr<const PaintedWalls> Session::walls_layer(QString* why) {
  if (has_image(project_) && project_.painted_walls) return project_.painted_walls;
  return image_walls(why);
}

std::shared_ptr<const PaintedWalls> Session::image_walls(QString* why) {
  if (!has_image(project_)) {
    if (why) *why = tr("the plan has no floor image (Plan › Load floor image)");
    return nullptr;
  }
  MpfOptions o = project_.mpf;
  o.walls = WallSource::image;  // the image's walls, whichever walls MPF takes
  const MpfWalls w = mpf_walls(*project_.plan, o, plan_file().toStdString());
  if (!w.grid) {
    if (why) *why = why_no_walls(w);
    return nullptr;
  }
  if (w.grid != image_walls_grid_) {  // another image, mask or extraction: made again
    image_walls_grid_ = w.grid;
    image_walls_ = std::make_shared<const PaintedWalls>(*w.grid);
  }
  return image_walls_;
}

void Session::paint_walls(const WallStroke& stroke) {
  QString why;
  const auto base = walls_layer(&why);
  if (!base) {
    Q_EMIT message(tr("No walls to paint on: %1").arg(why), true);
    return;
  }
  std::size_t changed = 0;
  auto painted = std::make_shared<const PaintedWalls>(base->placed(*project_.plan->image).painted(stroke, &changed));
  if (changed == 0) return;  // nothing to undo
  Project after = project_;
  after.painted_walls = std::move(painted);
  undo_.push(new ProjectEditCommand(this, project_, after, stroke.blocked ? tr("Paint walls") : tr("Erase walls")));
  const bool outlines = project_.mpf.walls == WallSource::outlines ||
                        (project_.mpf.walls == WallSource::automatic && !project_.plan->outlines.empty());
  if (outlines && !std::exchange(told_walls_from_outlines_, true)) {
    Q_EMIT message(tr("MPF takes its walls from the plan's outlines: set the parameter \"MPF walls\" to image for it "
                      "to walk in the walls painted"),
                   false);
  }
}

void Session::discard_painted_walls() {
  if (!has_image(project_) || (!project_.painted_walls && project_.plan->image->walls_mask.empty())) {
    Q_EMIT message(tr("The walls are the floor image's own already"), false);
    return;
  }
  Project after = project_;
  after.painted_walls.reset();
  after.plan->image->walls_mask.clear();
  undo_.push(new ProjectEditCommand(this, project_, after, tr("Discard the painted walls")));
}

bool Session::save_walls(Project& p, const QString& project_file) {
  if (!has_image(p)) return true;
  std::string& mask = p.plan->image->walls_mask;
  const QDir dir = QFileInfo(project_file).absoluteDir();
  if (p.painted_walls) {
    const QString path = walls_mask_path(project_file);
    try {
      write_wall_mask(path.toStdString(), p.painted_walls->grid());
    } catch (const std::exception& e) {
      Q_EMIT message(tr("%1: cannot save the walls painted: %2").arg(project_file, QString::fromStdString(e.what())), true);
      return false;
    }
    mask = dir.relativeFilePath(path).toStdString();
  } else if (!mask.empty()) {  // a mask named already: named from the project's new folder
    const QString path = QString::fromStdString(resolve_project_path(plan_file().toStdString(), mask));
    mask = dir.relativeFilePath(path).toStdString();
  }
  return true;
}

void Session::adopt_autosaved_walls() {
  if (!has_image(project_) || !QString::fromStdString(project_.plan->image->walls_mask).endsWith(QStringLiteral(".autosave.walls.png"))) {
    return;
  }
  FloorImage image = *project_.plan->image;
  image.path = resolve_project_path(project_path_.toStdString(), image.path);
  const std::string mask = resolve_project_path(project_path_.toStdString(), image.walls_mask);
  try {
    project_.painted_walls = std::make_shared<const PaintedWalls>(read_wall_mask(mask, image).grid);
  } catch (const std::exception& e) {
    Q_EMIT message(tr("The walls painted before the autosave cannot be read: %1").arg(QString::fromStdString(e.what())), true);
  }
}

}  // namespace headway::gui
