// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The open document: the project, its undo stack, the loaded recording and the latest analysis.
// Loading and recomputation run off the GUI thread; every edit schedules a recomputation
// (debounced) and results of superseded runs are dropped.
#include <QFutureWatcher>
#include <QImage>
#include <QObject>
#include <QThreadPool>
#include <QTimer>
#include <QUndoStack>
#include <atomic>
#include <memory>

#include "headway/pipeline/analysis.hpp"
#include "headway/pipeline/project.hpp"
#include "headway/plan/plan_beside.hpp"

namespace headway::gui {

class Session : public QObject {
  Q_OBJECT
 public:
  explicit Session(QObject* parent = nullptr);
  ~Session() override;

  const Project& project() const { return project_; }
  QString project_path() const { return project_path_; }
  QString recording_path() const;  ///< resolved
  bool modified() const { return !undo_.isClean() || unsaved_new_; }
  QUndoStack* undo_stack() { return &undo_; }
  std::shared_ptr<const Analysis> analysis() const { return analysis_; }
  std::shared_ptr<const Recording> recording() const { return recording_; }
  const QImage& floor_image() const { return floor_image_; }
  bool busy() const { return loading_ || computing_; }

  /// A new project on a recording. Loads in the background; then the plan found beside it
  /// (find_plan_beside: a plan.json, the MS ILC floor files, an IPIN .cal) is applied as one
  /// undoable step, and plan_status() says where it came from.
  void open_recording(const QString& path);
  /// For the status line: where the project's plan came from, or, with no plan and no
  /// directions, the walk's own axes proposed (proposed_directions()); empty otherwise.
  QString plan_status() const;
  /// The walk's own axes (directions_from_walk) when the latest analysis had no directions.
  const std::vector<double>& proposed_directions() const { return proposed_directions_; }
  /// Opens a project file; false (and a message) when it cannot be read.
  bool open_project(const QString& path);
  /// The project's recording moved: point it at `path` (undoable) and load it.
  void relocate_recording(const QString& path);
  /// Replaces the plan (undoable).
  void set_plan(const Plan& plan, const QString& label);
  /// Atomically (core's write_project); false and a message on failure.
  bool save(const QString& path);
  /// Writes the autosave file beside the project (or in the app data folder when untitled): the
  /// project as it is now, written on a thread of its own (the atomic write's fsync would stall the
  /// window while the disk is busy); a failure is reported by message().
  void autosave();
  /// Waits until the autosave scheduled last is on disk (tests; before a save removes it).
  void wait_for_autosave() { autosave_writer_.waitForDone(); }
  QString autosave_path() const;
  /// Abandons the load or computation under way (its result is dropped).
  void cancel();

  /// The options a live walk is analysed with: the project's (its plan, corridors and parameters).
  AnalysisOptions live_options() const;
  /// A live walk's analysis so far, drawn as any analysis (no recording is loaded meanwhile).
  void show_live(std::shared_ptr<const Analysis> analysis);
  /// The saved recording of a live walk, opened as any recording but keeping the project's plan,
  /// corridors and parameters (the walk was made on them).
  void open_live_recording(const QString& path);

  // Edits, each an undo command.
  void add_corridor(const Corridor& c);
  void delete_corridor(int index);
  void move_corridor_end(int index, int end, double x_m, double y_m, int drag_id);
  void set_corridor_direction(int index, double direction_deg);
  /// The parameters and directions the parameter panel edits, as one undoable edit.
  void set_parameters(const Parameters& parameters, const std::optional<std::vector<double>>& typed_directions,
                      bool directions_from_walk = false);

  // The walls layer (session_walls.cpp).
  /// The walls over the floor image: those painted, else the image's own (its walls mask, else found
  /// from its colours with the project's extraction options). Null, `why` saying why, where the plan
  /// has no floor image or its image gives no walls.
  std::shared_ptr<const PaintedWalls> walls_layer(QString* why = nullptr);
  /// The floor image's own walls (its mask, else its colours), painted or not; null as walls_layer.
  std::shared_ptr<const PaintedWalls> image_walls(QString* why = nullptr);
  /// One brush stroke on the walls layer: one undo step; nothing where it changes no cell.
  void paint_walls(const WallStroke& stroke);
  /// Back to the image's own walls: the painted walls and the plan's walls mask let go (undoable).
  void discard_painted_walls();
  /// Where a save to `project_file` writes the painted walls: STEM.walls.png beside it.
  static QString walls_mask_path(const QString& project_file);

  // Used by the undo commands.
  Project& project_for_edit() { return project_; }
  void project_edited();

 Q_SIGNALS:
  void projectChanged();               ///< the project's content changed (plan, options, path)
  void analysisReady();                ///< a new analysis() is there
  void busyChanged(bool busy);
  void loadProgress(int percent);      ///< how far the recording's reader is; -1: not known (or not loading)
  void message(const QString& text, bool error);  ///< for the log panel

 private:
  void start_load();
  void schedule_recompute();
  void start_recompute();
  void load_floor_image();
  void apply_plan_beside(const PlanBeside& found);
  QString plan_file() const;  ///< what the plan's relative paths are resolved against
  /// Writes the painted walls as `project_file`'s walls mask and names it in `p` (relative to `dir`),
  /// or moves `p`'s walls mask's name to `dir`; false, and a message, when the mask cannot be written.
  bool save_walls(Project& p, const QString& project_file);
  /// A project opened from its autosave: the walls painted since its last save held as painted again.
  void adopt_autosaved_walls();

  Project project_;
  QString project_path_;
  bool unsaved_new_ = false;
  QUndoStack undo_;
  std::shared_ptr<const Recording> recording_;
  std::shared_ptr<const Analysis> analysis_;
  AnalysisOptions analysis_options_;  ///< what analysis_ was computed with
  QImage floor_image_;
  QString floor_image_path_;  ///< the path floor_image_ was read from
  QString plan_source_;  ///< where the plan found on open came from; empty when none was found
  bool find_plan_on_load_ = false;  ///< open_recording: look for a plan once the recording is read
  std::vector<double> proposed_directions_;
  std::shared_ptr<const WallGrid> image_walls_grid_;   ///< the image's walls the layer showed last
  std::shared_ptr<const PaintedWalls> image_walls_;  ///< the same, as the layer paints on them
  bool told_walls_from_outlines_ = false;
  QTimer debounce_;
  bool loading_ = false, computing_ = false, recompute_pending_ = false;
  int load_generation_ = 0, compute_generation_ = 0;
  std::shared_ptr<std::atomic<bool>> load_cancelled_;  ///< set to stop the load under way
  QThreadPool autosave_writer_;  ///< one thread; last, so it is gone (its writes done) before the rest
};

}  // namespace headway::gui
