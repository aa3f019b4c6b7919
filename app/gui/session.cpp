// SPDX-License-Identifier: GPL-3.0-or-later
#include "session.hpp"

#include <QDir>
#include <QFileInfo>
#include <QPointer>
#include <QStandardPaths>
#include <QtConcurrent/QtConcurrent>
#include <cmath>
#include <filesystem>
#include <utility>

#include "edit_commands.hpp"
#include "headway/base/angles.hpp"
#include "headway/io/file_output.hpp"
#include "headway/io/read_recording.hpp"
#include "headway/plan/plan_beside.hpp"
#include "headway/plan/wall_mask.hpp"

namespace headway::gui {
namespace {

struct LoadResult {
  int generation = 0;
  std::shared_ptr<const Recording> recording;
  std::optional<PlanBeside> plan_beside;  ///< when asked for
  QString error;
  bool cancelled = false;
};
// Thrown from the reader's progress callback when the load was cancelled: the reader stops there.
struct LoadCancelled {};
struct ComputeResult {
  int generation = 0;
  std::shared_ptr<const Analysis> analysis;
  std::vector<double> proposed_directions;  ///< the walk's own directions, where it has no corridors
  QString error;
};

}  // namespace

Session::Session(QObject* parent) : QObject(parent) {
  autosave_writer_.setMaxThreadCount(1);
  debounce_.setSingleShot(true);
  debounce_.setInterval(120);
  connect(&debounce_, &QTimer::timeout, this, &Session::start_recompute);
  connect(&undo_, &QUndoStack::cleanChanged, this, &Session::projectChanged);
}

Session::~Session() { QThreadPool::globalInstance()->waitForDone(); }

QString Session::recording_path() const {
  if (project_.recording_path.empty()) return {};
  if (project_path_.isEmpty()) return QString::fromStdString(project_.recording_path);
  return QString::fromStdString(resolve_project_path(project_path_.toStdString(), project_.recording_path));
}

void Session::open_recording(const QString& path) {
  Project p;
  p.recording_path = QFileInfo(path).absoluteFilePath().toStdString();
  undo_.clear();
  project_ = p;
  project_path_.clear();
  unsaved_new_ = true;
  plan_source_.clear();
  find_plan_on_load_ = true;
  load_floor_image();
  Q_EMIT projectChanged();
  start_load();
}

QString Session::plan_status() const {
  if (project_.plan && !plan_source_.isEmpty()) return tr("plan from %1").arg(plan_source_);
  if (!proposed_directions_.empty()) {
    QStringList d;
    for (double v : proposed_directions_) d << QString::number(v, 'f', 1);
    return tr("no plan or directions: the walk's own axes %1° are proposed (Parameters: \"Use the walk's axes\")")
        .arg(d.join(QStringLiteral("°, ")));
  }
  return {};
}

void Session::apply_plan_beside(const PlanBeside& found) {
  for (const Diagnostic& d : found.warnings) Q_EMIT message(QString::fromStdString(d.to_string()), false);
  if (!found.plan || project_.plan || project_.directions_deg || project_.directions_from_walk) return;
  plan_source_ = QString::fromStdString(found.source);
  Project after = project_;
  after.plan = found.plan;
  undo_.push(new ProjectEditCommand(this, project_, after, tr("Plan found beside the recording")));
  Q_EMIT message(tr("Using %1").arg(plan_source_), false);
}

bool Session::open_project(const QString& path) {
  try {
    project_ = read_project(path.toStdString());
  } catch (const std::exception& e) {
    Q_EMIT message(QString::fromStdString(e.what()), true);
    return false;
  }
  undo_.clear();
  project_path_ = QFileInfo(path).absoluteFilePath();
  unsaved_new_ = false;
  adopt_autosaved_walls();
  load_floor_image();
  Q_EMIT projectChanged();
  Q_EMIT message(tr("Opened project %1").arg(project_path_), false);
  start_load();
  return true;
}

void Session::relocate_recording(const QString& path) {
  Project after = project_;
  after.recording_path = QFileInfo(path).absoluteFilePath().toStdString();
  undo_.push(new ProjectEditCommand(this, project_, after, tr("Relocate the recording")));
  start_load();
}

void Session::set_plan(const Plan& plan, const QString& label) {
  Project after = project_;
  after.plan = plan;
  const bool same_image = plan.image && project_.plan && project_.plan->image && plan.image->path == project_.plan->image->path;
  if (!same_image) after.painted_walls.reset();  // painted over another image
  undo_.push(new ProjectEditCommand(this, project_, after, label));
}

void Session::load_floor_image() {
  QString path;
  if (project_.plan && project_.plan->image && !project_.plan->image->path.empty()) {
    const std::string base = project_path_.isEmpty() ? recording_path().toStdString() : project_path_.toStdString();
    path = QString::fromStdString(resolve_project_path(base, project_.plan->image->path));
  }
  if (path == floor_image_path_) return;  // read once, not at every edit
  floor_image_path_ = path;
  floor_image_ = QImage();
  if (!path.isEmpty() && !floor_image_.load(path)) Q_EMIT message(tr("%1: cannot read the floor image").arg(path), true);
}

bool Session::save(const QString& path) {
  // Paths are stored relative to the project file when they can be.
  Project p = project_;
  const QDir dir = QFileInfo(path).absoluteDir();
  const QString rec = recording_path();
  if (!rec.isEmpty()) p.recording_path = dir.relativeFilePath(QFileInfo(rec).absoluteFilePath()).toStdString();
  if (p.plan && p.plan->image && !p.plan->image->path.empty()) {
    const std::string base = project_path_.isEmpty() ? recording_path().toStdString() : project_path_.toStdString();
    const QString img = QString::fromStdString(resolve_project_path(base, p.plan->image->path));
    p.plan->image->path = dir.relativeFilePath(img).toStdString();
  }
  if (!save_walls(p, path)) return false;  // the mask first: the project names it
  // Core's atomic write, not QSaveFile: Qt 6.4's QSaveFile commits a truncated file after a
  // write fails with EFBIG (a full disk or a file size limit); tests/gui/test_reliability_gui.cpp.
  try {
    write_project(path.toStdString(), p);
  } catch (const std::exception& e) {
    Q_EMIT message(tr("%1: cannot save: %2").arg(path, QString::fromStdString(e.what())), true);
    return false;
  }
  project_ = p;
  project_path_ = QFileInfo(path).absoluteFilePath();
  unsaved_new_ = false;
  undo_.setClean();
  wait_for_autosave();  // one still being written would come back after the remove
  QFile::remove(autosave_path());
  QFile::remove(autosave_path() + QStringLiteral(".walls.png"));
  Q_EMIT projectChanged();
  Q_EMIT message(tr("Saved %1").arg(project_path_), false);
  return true;
}

QString Session::autosave_path() const {
  if (!project_path_.isEmpty()) return project_path_ + QStringLiteral(".autosave");
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  return QDir(dir).filePath(QStringLiteral("untitled.headway.autosave"));
}

void Session::autosave() {
  if (!modified() || project_.recording_path.empty()) return;
  QDir().mkpath(QFileInfo(autosave_path()).absolutePath());
  Project p = project_;
  p.recording_path = recording_path().toStdString();  // absolute: the autosave may live elsewhere
  // The walls painted go beside it, named by it (absolute); reopened, they are painted walls again.
  const std::string mask = (autosave_path() + QStringLiteral(".walls.png")).toStdString();
  std::shared_ptr<const PaintedWalls> walls = p.plan && p.plan->image ? p.painted_walls : nullptr;
  if (walls) p.plan->image->walls_mask = mask;
  std::string content = project_to_json(p);
  autosave_writer_.start([this, path = autosave_path().toStdString(), content = std::move(content), walls, mask] {
    try {
      if (walls) write_wall_mask(mask, walls->grid());  // first: the project names it
      write_file_atomically(path, content);
    } catch (const std::exception& e) {  // the edit is still in memory; say why the autosave is missing
      const QString why = QString::fromStdString(e.what());
      // Queued to the GUI thread; the Session outlives the job (its pool waits in the destructor).
      QMetaObject::invokeMethod(this, [this, why] { Q_EMIT message(tr("autosave failed: %1").arg(why), true); },
                                Qt::QueuedConnection);
    }
  });
}

void Session::cancel() {
  if (load_cancelled_) load_cancelled_->store(true);
  ++load_generation_;
  ++compute_generation_;
  recompute_pending_ = false;
  debounce_.stop();
  const bool was = busy();
  loading_ = computing_ = false;
  if (was) {
    Q_EMIT busyChanged(false);
    Q_EMIT message(tr("Cancelled"), false);
  }
}

void Session::start_load() {
  const int generation = ++load_generation_;
  const QString path = recording_path();
  loading_ = true;
  Q_EMIT busyChanged(true);
  Q_EMIT message(tr("Loading %1 …").arg(path), false);
  const std::optional<RecordingFormat> format = project_.format;
  const bool find_plan = std::exchange(find_plan_on_load_, false);
  if (load_cancelled_) load_cancelled_->store(true);  // a load still running stops: it is superseded
  load_cancelled_ = std::make_shared<std::atomic<bool>>(false);
  Q_EMIT loadProgress(-1);
  auto* watcher = new QFutureWatcher<LoadResult>(this);
  connect(watcher, &QFutureWatcher<LoadResult>::finished, this, [this, watcher] {
    const LoadResult r = watcher->result();
    watcher->deleteLater();
    if (r.generation != load_generation_ || r.cancelled) return;  // superseded or cancelled
    loading_ = false;
    Q_EMIT loadProgress(-1);
    if (!r.recording) {
      recording_.reset();
      analysis_.reset();
      Q_EMIT message(r.error, true);
      Q_EMIT busyChanged(busy());
      Q_EMIT analysisReady();
      return;
    }
    recording_ = r.recording;
    analysis_.reset();  // a new recording: nothing to reuse
    for (const Diagnostic& d : recording_->warnings) Q_EMIT message(QString::fromStdString(d.to_string()), false);
    Q_EMIT message(tr("Loaded %1: %2 accelerometer samples, %3 truth points")
                       .arg(QString::fromStdString(recording_->source_path))
                       .arg(recording_->accel.size())
                       .arg(recording_->truth.size()),
                   false);
    if (r.plan_beside) apply_plan_beside(*r.plan_beside);
    debounce_.stop();  // the plan's edit scheduled a recomputation: this one includes it
    start_recompute();
  });
  // The reader reports every few megabytes: the percentage goes to the GUI thread, and a cancelled
  // load stops there (before, the reader went on to the end of a long log after Cancel).
  QPointer<Session> self(this);
  const std::shared_ptr<std::atomic<bool>> cancelled = load_cancelled_;
  const ReadProgress progress = [self, cancelled, generation](std::size_t done, std::size_t total) {
    if (cancelled->load()) throw LoadCancelled{};
    const int percent = total > 0 ? static_cast<int>(100.0 * static_cast<double>(done) / static_cast<double>(total)) : 0;
    QMetaObject::invokeMethod(self, [self, generation, percent] {
      if (self && self->load_generation_ == generation && self->loading_) Q_EMIT self->loadProgress(percent);
    }, Qt::QueuedConnection);
  };
  watcher->setFuture(QtConcurrent::run([generation, path, format, progress, find_plan] {
    LoadResult r;
    r.generation = generation;
    try {
      r.recording = std::make_shared<const Recording>(read_recording(path.toStdString(), format, progress));
      if (find_plan) r.plan_beside = find_plan_beside(path.toStdString(), *r.recording);
    } catch (const LoadCancelled&) {
      r.cancelled = true;
    } catch (const std::exception& e) {
      r.error = QString::fromStdString(e.what());
    }
    return r;
  }));
}

void Session::project_edited() {
  load_floor_image();
  Q_EMIT projectChanged();
  schedule_recompute();
}

void Session::schedule_recompute() {
  if (recording_) debounce_.start();
}

void Session::start_recompute() {
  if (!recording_) return;
  if (computing_) {  // one at a time: run again when this one ends
    recompute_pending_ = true;
    return;
  }
  const int generation = ++compute_generation_;
  computing_ = true;
  Q_EMIT busyChanged(true);
  const std::shared_ptr<const Recording> rec = recording_;
  AnalysisOptions options = analysis_options(project_);
  options.plan_file = plan_file().toStdString();
  // A corridor or method edit keeps the PDR result: only the heading methods run again.
  std::shared_ptr<const Analysis> previous;
  if (analysis_ && analysis_->recording_data && same_pdr_inputs(analysis_options_, options)) previous = analysis_;
  auto* watcher = new QFutureWatcher<ComputeResult>(this);
  connect(watcher, &QFutureWatcher<ComputeResult>::finished, this, [this, watcher, options] {
    const ComputeResult r = watcher->result();
    watcher->deleteLater();
    if (r.generation != compute_generation_) return;
    computing_ = false;
    if (r.analysis) {
      analysis_ = r.analysis;
      analysis_options_ = options;
      proposed_directions_ = r.proposed_directions;
    }
    else Q_EMIT message(r.error, true);
    if (recompute_pending_) {
      recompute_pending_ = false;
      start_recompute();
    } else {
      Q_EMIT busyChanged(busy());
    }
    if (r.analysis) Q_EMIT analysisReady();
  });
  watcher->setFuture(QtConcurrent::run([generation, rec, options, previous] {
    ComputeResult r;
    r.generation = generation;
    try {
      r.analysis = std::make_shared<const Analysis>(previous ? reanalyse(*previous, options) : analyse(*rec, options));
      // Found here, not on the GUI thread: on a ten-hour walk it takes a noticeable moment.
      if (!r.analysis->methods) r.proposed_directions = directions_from_walk(r.analysis->pdr(), r.analysis->raw_track);
    } catch (const std::exception& e) {
      r.error = QString::fromStdString(e.what());
    }
    return r;
  }));
}

void Session::add_corridor(const Corridor& c) {
  Project after = project_;
  if (!after.plan) after.plan = Plan{};
  after.plan->corridors.push_back(c);
  undo_.push(new ProjectEditCommand(this, project_, after, tr("Add corridor")));
}

void Session::delete_corridor(int index) {
  if (!project_.plan || index < 0 || index >= static_cast<int>(project_.plan->corridors.size())) return;
  Project after = project_;
  after.plan->corridors.erase(after.plan->corridors.begin() + index);
  undo_.push(new ProjectEditCommand(this, project_, after, tr("Delete corridor")));
}

void Session::move_corridor_end(int index, int end, double x_m, double y_m, int drag_id) {
  if (!project_.plan || index < 0 || index >= static_cast<int>(project_.plan->corridors.size())) return;
  Project after = project_;
  const Corridor& grabbed = project_.plan->corridors[static_cast<std::size_t>(index)];
  const double gx = end == 0 ? grabbed.x0_m : grabbed.x1_m, gy = end == 0 ? grabbed.y0_m : grabbed.y1_m;
  // A junction moves as one: every corridor end at the grabbed end's place moves with it.
  for (Corridor& c : after.plan->corridors) {
    for (int e = 0; e < 2; ++e) {
      double& cx = e == 0 ? c.x0_m : c.x1_m;
      double& cy = e == 0 ? c.y0_m : c.y1_m;
      if (std::hypot(cx - gx, cy - gy) > 1e-6) continue;
      cx = x_m;
      cy = y_m;
      if (c.x0_m == c.x1_m && c.y0_m == c.y1_m) return;  // a corridor keeps a length
    }
  }
  undo_.push(new MoveCorridorEndCommand(this, project_, after, drag_id));
}

void Session::set_corridor_direction(int index, double direction_deg) {
  if (!project_.plan || index < 0 || index >= static_cast<int>(project_.plan->corridors.size())) return;
  Project after = project_;
  Corridor& c = after.plan->corridors[static_cast<std::size_t>(index)];
  const double len = std::hypot(c.x1_m - c.x0_m, c.y1_m - c.y0_m);
  const double d = deg_to_rad(wrap360(direction_deg));
  c.x1_m = c.x0_m + len * std::sin(d);
  c.y1_m = c.y0_m + len * std::cos(d);
  undo_.push(new ProjectEditCommand(this, project_, after, tr("Set corridor direction")));
}

void Session::set_parameters(const Parameters& parameters, const std::optional<std::vector<double>>& typed_directions,
                             bool directions_from_walk) {
  Project after = project_;
  static_cast<Parameters&>(after) = parameters;
  after.directions_deg = typed_directions;
  after.directions_from_walk = directions_from_walk;
  if (project_to_json(after) == project_to_json(project_)) return;
  undo_.push(new ProjectEditCommand(this, project_, after, tr("Change parameters")));
}

}  // namespace headway::gui
