// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The main window: it only wires the session to the panels (the map, the plots, the corridors,
// the parameters, the metrics, the log) and the actions.
#include <QMainWindow>
#include <QTimer>
#include <array>
#include <memory>
#include <vector>

#include "headway/evaluation/brought_trajectory.hpp"
#include "headway/evaluation/walk_manifest.hpp"
#include "headway/widgets/analysis_plot.hpp"
#include "headway/plan/plan_import.hpp"
#include "session.hpp"
#include "settings_writer.hpp"

class QAction;
class QComboBox;
class QDoubleSpinBox;
class QDockWidget;
class QLabel;
class QTextBrowser;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QTabWidget;
class QToolButton;

namespace headway::gui {
class LiveWalk;
}
namespace headway::phone {
class ExperimentServer;
}
namespace headway::widgets {
class AnalysisPlot;
struct PlotContext;
class CorridorTable;
class MapView;
class MetricsTable;
class ParameterPanel;
class PipelinePanel;
class PlaybackBar;
class WalkSetPanel;
}  // namespace headway::widgets

namespace headway::gui {

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  /// `interactive` false: no dialogs (tests, --screenshot); questions take their safe default.
  explicit MainWindow(bool interactive = true, QWidget* parent = nullptr);
  ~MainWindow() override;

  Session& session() { return session_; }
  widgets::MapView* map() const { return map_; }
  widgets::CorridorTable* corridor_table() const { return corridors_; }
  widgets::ParameterPanel* parameters() const { return parameters_; }
  widgets::MetricsTable* metrics_table() const { return metrics_; }
  QPlainTextEdit* log_panel() const { return log_; }
  const std::vector<widgets::AnalysisPlot*>& plots() const { return plots_; }
  QComboBox* kalman_source() const { return kalman_source_; }
  QAction* undo_action() const { return undo_; }
  QAction* redo_action() const { return redo_; }
  QAction* draw_action() const { return draw_; }
  QAction* delete_action() const { return delete_; }
  widgets::PlaybackBar* playback() const { return playback_; }
  widgets::PipelinePanel* pipeline() const { return pipeline_; }
  QTextBrowser* lesson_panel() const { return lesson_; }
  QAction* teaching_action() const { return teaching_; }
  /// Teach › Show MPF particles: the particle cloud at the cursor's step in teaching mode (default on).
  QAction* particles_action() const { return particles_; }
  QAction* zoom_walk_action() const { return zoom_walk_; }  ///< View › Zoom to the walk
  QAction* zoom_all_action() const { return zoom_all_; }    ///< View › Zoom to the whole plan
  /// Plan › Walls: the walls layer shown over the floor image, its brush (paint, erase) and radius.
  QAction* walls_action() const { return walls_shown_; }
  QAction* paint_walls_action() const { return paint_walls_; }
  QAction* erase_walls_action() const { return erase_walls_; }
  QAction* discard_walls_action() const { return discard_walls_; }
  QDoubleSpinBox* brush_radius() const { return brush_radius_; }
  bool method_shown(Method m) const;

  /// Teaching mode: the step-by-step explanation and the lesson beside the map, trails on the map.
  void set_teaching(bool on);
  /// Moves the playback to the end of step `index` (0-based).
  void playback_to_step(int index);
  void show_plot_tab(const QString& name);
  /// The guided lessons found beside the application (sample_data/lessons), by title.
  static QStringList lesson_paths();

  void open_path(const QString& path);  ///< a recording, or a project (.headway)
  /// A walk set (a manifest or a folder) in the Walks dock, raised: found, read and evaluated with
  /// the current parameters in the background; a set that cannot be read is a message.
  void open_walk_set(const QString& path);
  /// Opens one walk of a set with its row's directions, declination and plan.
  void open_walk(const WalkEntry& walk);
  widgets::WalkSetPanel* walk_set() const { return walk_set_; }
  /// NAME=PATTERN: trajectories of the user's own method, brought beside Headway's in the walk
  /// sets opened from now on (scored in the Walks panel, drawn on the map of a walk opened from
  /// it). Throws std::invalid_argument for a spec parse_brought_trajectory refuses.
  void bring_trajectory(const std::string& spec);
  /// Draws a trajectory file (TUM, or CSV t_s,x_m,y_m) over the open recording's map as a brought
  /// method named after the file; false, with the error in the log, when it cannot be read.
  bool overlay_trajectory(const QString& path);
  /// The brought trajectories drawn over the open recording.
  const std::vector<widgets::PlotContext::BroughtTrack>& overlaid() const { return overlay_; }
  bool save_to(const QString& path);

  // Live from a phone (main_window_live.cpp).
  /// Connects to phyphox at `address` (host:port) and walks live with the project's plan and
  /// parameters; the recording goes to a new folder under the application's data. False when a
  /// walk is already live.
  bool start_live(const QString& address, int poll_ms = 100);
  /// Ends the live walk; its saved recording then opens as any recording.
  void stop_live();
  LiveWalk* live_walk() const { return live_.get(); }
  /// Frames drawn during the live walk, and for each the time from the arrival of the reply that
  /// brought its last step to the end of its drawing, ms.
  const std::vector<double>& live_latency_ms() const { return live_latency_ms_; }
  QAction* connect_action() const { return connect_; }

  // The plan tools (the menu's dialogs call these; tests too).
  bool import_geojson(const QString& path);
  /// The floor image scaled so that the two points (plan metres, as clicked) lie `distance_m` apart.
  void scale_floor_image(QPointF a_m, QPointF b_m, double distance_m);
  /// The clicked point becomes the plan's (0, 0): the image and the plan's geometry move.
  void set_plan_origin(QPointF p_m);
  void set_plan_north(double up_azimuth_deg);
  /// Dominant directions of the plan's outlines and corridors, or else of its floor image.
  std::vector<SuggestedDirection> suggest_directions() const;
  /// Adds the axes (each direction and its opposite) to the plan's directions (one undo step).
  void accept_directions(const std::vector<double>& axes_deg);

 protected:
  void closeEvent(QCloseEvent* e) override;
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;

 private:
  void build_menus();  // File, Edit, Plan, View, Teach, Help and the toolbar, in that order
  void build_file_menu();
  void build_edit_menu();
  void build_view_menu();
  void build_teach_menu();
  void build_toolbar();
  void show_about();
  void build_walk_set(QMenu* file);  // main_window_walks.cpp
  void raise_walk_set();
  void overlay_walk_trajectories(const WalkEntry& walk);
  void build_docks();  // the plots, corridors, parameters, metrics and log docks, and the corridor actions
  QDockWidget* add_dock(const QString& title, const QString& name, QWidget* w, Qt::DockWidgetArea area);
  QWidget* build_plot_tabs();
  void build_kalman_source();
  QWidget* build_parameter_scroll();
  void build_corridor_actions(QPushButton* draw_button, QPushButton* delete_button);
  void refresh_views(bool new_analysis);
  void refresh_title();
  void log(const QString& text, bool error);
  void add_recent(const QString& path);
  void rebuild_recent_menu();
  void export_plot(widgets::AnalysisPlot* plot);
  void export_all();
  void open_plan();
  void load_floor_image_dialog();
  void build_plan_menu();
  void suggest_directions_dialog();
  void build_walls_tools(QMenu* plan);  // main_window_walls.cpp
  void add_walls_toolbar();
  void brush_changed();
  void refresh_walls();
  bool maybe_save();
  void share_cursor(int step);
  void build_teaching();     // main_window_teaching.cpp
  void build_lessons_menu(QMenu* menu);
  void show_lesson();
  widgets::PlotContext plot_context() const;
  void build_live_menu(QMenu* file);
  void connect_dialog();
  void draw_live_frame();
  void live_ended(const QString& recording_path, const QString& why, bool ok);

  bool interactive_;
  Session session_;
  widgets::MapView* map_ = nullptr;
  widgets::CorridorTable* corridors_ = nullptr;
  widgets::ParameterPanel* parameters_ = nullptr;
  widgets::MetricsTable* metrics_ = nullptr;
  QPlainTextEdit* log_ = nullptr;
  QTabWidget* plot_tabs_ = nullptr;
  QComboBox* kalman_source_ = nullptr;  ///< KHD's or RKHD's filter in the Kalman tabs
  std::vector<widgets::AnalysisPlot*> plots_;
  QAction *undo_ = nullptr, *redo_ = nullptr, *draw_ = nullptr, *delete_ = nullptr;
  std::array<QAction*, kMethodCount> method_visible_{};
  QMenu* recent_menu_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QToolButton* cancel_ = nullptr;
  QLabel* status_ = nullptr;
  QTimer autosave_timer_;
  SettingsWriter settings_;  ///< recent files, the last folder, the layout: written off the GUI thread
  widgets::PlaybackBar* playback_ = nullptr;
  widgets::PipelinePanel* pipeline_ = nullptr;
  QTextBrowser* lesson_ = nullptr;
  QDockWidget *pipeline_dock_ = nullptr, *lesson_dock_ = nullptr;
  QAction* teaching_ = nullptr;
  QAction* particles_ = nullptr;
  QAction *zoom_walk_ = nullptr, *zoom_all_ = nullptr;
  QAction *walls_shown_ = nullptr, *paint_walls_ = nullptr, *erase_walls_ = nullptr, *discard_walls_ = nullptr;
  QDoubleSpinBox* brush_radius_ = nullptr;
  bool lesson_just_opened_ = false;
  widgets::WalkSetPanel* walk_set_ = nullptr;
  QDockWidget* walk_set_dock_ = nullptr;
  std::string walk_set_key_;  ///< the options the walk set was last evaluated with
  std::vector<BroughtTrajectory> brought_;  ///< bring_trajectory's, for the sets opened
  std::vector<widgets::PlotContext::BroughtTrack> overlay_;  ///< drawn while overlay_for_ is the recording open
  QString overlay_for_;
  std::unique_ptr<LiveWalk> live_;
  std::unique_ptr<phone::ExperimentServer> experiment_server_;  ///< the experiment for the phone, once asked for
  QAction *connect_ = nullptr, *stop_live_ = nullptr;
  std::vector<double> live_latency_ms_;
};

}  // namespace headway::gui
