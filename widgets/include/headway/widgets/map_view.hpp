// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The map: the trajectory plot made an editor of corridors and walls. Drag a corridor's end to move
// it, click a corridor to select it (Delete removes it), and in draw mode press-drag-release to draw
// a new one. Over the floor image, the walls layer shows the walls grid; with the brush on, a
// press-drag-release paints (or erases) one stroke. It reports what the user did; the owner changes
// the plan (through undo commands) and shows it again.
#include <memory>
#include <optional>

#include "headway/widgets/analysis_plots.hpp"
#include "headway/widgets/particle_replay.hpp"

namespace headway::widgets {

class DecimatedCurve;
class ParticleCloudLayer;
class WallsLayer;

/// What a press-drag-release on the map does to the walls layer.
enum class WallBrush { off, paint, erase };

class MapView : public TrajectoryPlot {
  Q_OBJECT
 public:
  explicit MapView(QWidget* parent = nullptr);

  void show_analysis(const Analysis& a, const PlotContext& ctx) override;
  void set_draw_mode(bool on);
  /// The next `count` clicks pick points (plan metres) instead of editing; then pointsPicked.
  void pick_points(int count);
  /// A click at plan coordinates, as the mouse makes it (also for tests).
  void click_at(double x_m, double y_m);
  bool draw_mode() const { return draw_mode_; }
  std::optional<int> selected_corridor() const { return selected_; }
  void set_selected_corridor(std::optional<int> index);
  /// Marks the walker's position at a step (the shared cursor) for each method shown; −1 hides them.
  void set_cursor_step(int step) override;
  /// The same, the walkers `fraction` (0…1) of the way through the step: playback moves smoothly.
  void set_cursor_progress(int step, double fraction);
  /// Playback: each method's trajectory is drawn faint, and bold up to the cursor (its trail).
  void set_trails(bool on);
  bool trails() const { return trails_; }
  /// What the cursor shows, for tests: the marked positions (method order) and the trails' lengths.
  struct WalkerMark {
    QString name;
    double x_m = 0.0, y_m = 0.0;
    int trail_points = 0;  ///< 0 when trails are off
    int trail_points_drawn = 0;  ///< of them, those the last draw drew (decimated to half a pixel)
    double trail_tip_x_m = 0.0, trail_tip_y_m = 0.0;  ///< the trail's last point (the walker, with trails on)
  };
  std::vector<WalkerMark> walker_marks() const;
  /// Teaching: MPF's particle cloud at the cursor's step (where MPF ran and is shown): its live
  /// particles and the moves killed by a wall at that step, from the filter replayed to the step.
  /// Turning it on (or a first analysis with it on) frames the walk: at a whole floor's scale the
  /// cloud would be a dot.
  void set_particle_cloud(bool on);
  /// Zooms to the walkers' trajectories (metres square, a margin).
  void frame_walk();
  /// A live walk: MPF's cloud as its filter is now, after `step`, drawn as it is (no replay) until
  /// clear_live_cloud().
  void set_live_cloud(int step, const std::vector<Particle>& cloud, const std::vector<std::array<double, 4>>& killed,
                      const MapMatchingStepInfo& info);
  void clear_live_cloud();
  /// The map following a live walker: the view keeps its scale and moves when (x, y) leaves its
  /// middle half, to put it in the middle; with `zoom_to_m` (the walk's first step) it is first
  /// made that many metres high, metres square, around (x, y).
  void follow(double x_m, double y_m, std::optional<double> zoom_to_m = std::nullopt);
  bool particle_cloud() const { return cloud_on_; }
  /// What the cloud shows, for tests: its step (−1: none), live points and killed moves, and caption.
  struct CloudShown {
    int step = -1, live_points = 0, killed_moves = 0;
    QString caption;
  };
  CloudShown cloud_shown() const;
  const ParticleReplay& particle_replay() const { return replay_; }

  /// The walls layer: `walls` drawn over the floor image, placed as `placement`; null hides it.
  /// With `image_walls` (the image's own walls) the cells painted or erased stand out.
  void set_walls(std::shared_ptr<const PaintedWalls> walls, const FloorImage& placement,
                 std::shared_ptr<const PaintedWalls> image_walls = nullptr);
  bool walls_shown() const;
  /// Whether the walls layer draws a cell blocked (what the user sees), for tests.
  bool walls_drawn_blocked(int cx, int cy) const;
  /// The brush: off, or each press-drag-release paints or erases one stroke (wallStroke).
  void set_wall_brush(WallBrush brush);
  WallBrush wall_brush() const { return brush_; }
  void set_brush_radius_m(double radius_m);
  double brush_radius_m() const { return brush_radius_m_; }

  // Gestures by plan coordinates, used by the mouse handlers and by tests alike.
  void begin_end_drag(int corridor, int end);
  void drag_end_to(double x_m, double y_m);
  void finish_end_drag();
  void begin_stroke(double x_m, double y_m);
  void extend_stroke(double x_m, double y_m);
  void finish_stroke();

 Q_SIGNALS:
  void corridorDrawn(double x0_m, double y0_m, double x1_m, double y1_m);
  /// `drag_id` is the same for every move of one drag: one drag is one undo step.
  void corridorEndMoved(int corridor, int end, double x_m, double y_m, int drag_id);
  void corridorDeleteRequested(int corridor);
  void corridorSelected(int corridor);  ///< −1 when none
  void pointsPicked(const QVector<QPointF>& points_m);
  /// One brush stroke, painted or erased, finished (one undo step for the owner).
  void wallStroke(const headway::WallStroke& stroke);

 protected:
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  QCPCurve* new_path_curve() override;  // drawn decimated to the screen

 private:
  std::optional<std::pair<int, int>> end_near(const QPointF& px) const;  // corridor, end
  std::optional<int> corridor_near(const QPointF& px) const;
  void draw_selection();
  bool brush_mouse(QMouseEvent* e);  // the brush's press, move and release; false: not the brush's
  void update_cursor();

  bool draw_mode_ = false, view_set_ = false;
  int pick_remaining_ = 0;
  QVector<QPointF> picked_;
  std::optional<int> selected_;
  std::optional<std::pair<int, int>> dragging_;
  int drag_id_ = 0;
  std::optional<QPointF> draw_start_;
  QCPItemLine* rubber_ = nullptr;
  void apply_trail_style();
  struct Walker {  // one method's positions, its marker and trail
    QString name;
    QColor color;
    std::vector<double> x_m, y_m;  // after each step
    double x0_m = 0.0, y0_m = 0.0;
    QCPCurve* full = nullptr;      // the whole trajectory, drawn by TrajectoryPlot (a DecimatedCurve)
    QPen full_pen;
    DecimatedCurve* trail = nullptr;  // grown step by step as the cursor moves on
    QCPCurve* head = nullptr;
  };
  std::vector<Walker> walkers_;
  bool trails_ = false;
  QCPCurve* selection_ = nullptr;
  std::optional<Plan> plan_;
  void update_cloud(int step);
  ParticleReplay replay_;
  std::shared_ptr<const WallIndex> replayed_walls_;  // the analysis the replay is of (a new one has new walls)
  ParticleCloudLayer* cloud_ = nullptr;
  bool cloud_on_ = false;
  bool live_cloud_ = false;  ///< set_live_cloud's: no replay
  int cloud_step_ = -1;
  WallsLayer* walls_ = nullptr;
  WallBrush brush_ = WallBrush::off;
  double brush_radius_m_ = 0.5;
  std::optional<WallStroke> stroke_;  // the stroke being painted
};

}  // namespace headway::widgets
