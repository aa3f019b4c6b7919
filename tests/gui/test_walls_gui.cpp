// SPDX-License-Identifier: GPL-3.0-or-later
// The walls layer in the desktop application, on a real MS ILC floor (its floor_image.png) and a
// walk on it: MPF runs in the image's walls; a wall painted with the mouse across a corridor the
// walk goes through changes MPF's track; undo gives the image's walls and the first track back;
// saving writes the painted walls as a mask beside the project, and the project reopened runs MPF
// in them; the autosave keeps them too. With HEADWAY_FIGURES_DIR set, the window is saved there
// at each stage of the workflow (scripts/make-docs-figures: docs/figures/walls-*.png).
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>
#include <cmath>

#include "headway/pipeline/project.hpp"
#include "headway/plan/wall_mask.hpp"
#include "headway/widgets/map_view.hpp"
#include "headway/widgets/parameter_panel.hpp"
#include "main_window.hpp"

using headway::Method;
using headway::gui::MainWindow;

namespace {
const QString kTraceDir = QStringLiteral(HEADWAY_SHARED_DATA_DIR "/msilc2020-site1-f1");
const QString kTrace = kTraceDir + QStringLiteral("/5dda0214c5b77e0006b17406.txt");

#define REQUIRE_SHARED_DATA()                                                                              \
  if (!QFileInfo::exists(kTrace) || !QFileInfo::exists(kTraceDir + QStringLiteral("/floor_image.png"))) {  \
    if (qEnvironmentVariable("CI") == QLatin1String("true")) QFAIL("CI=true but the shared data is missing"); \
    QSKIP("shared recordings not found beside the checkout");                                              \
  }

bool wait_for_analysis(MainWindow& w, int timeout_ms = 60000) {
  QSignalSpy spy(&w.session(), &headway::gui::Session::analysisReady);
  return spy.wait(timeout_ms);
}

// The trace with its floor (found beside it), MPF's walls from the image, the walk in view.
void open_on_image_walls(MainWindow& w, const QString& path) {
  w.resize(1440, 900);
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  w.open_path(path);
  QTRY_VERIFY_WITH_TIMEOUT(w.session().analysis() != nullptr && !w.session().busy(), 60000);
  auto* walls = w.parameters()->editor<QComboBox>("mpf.walls");
  if (walls->currentData().toString() != QLatin1String("image")) {
    walls->setCurrentIndex(walls->findData(QStringLiteral("image")));
    QVERIFY(wait_for_analysis(w));
  }
  QVERIFY(w.session().analysis()->has(Method::mpf));
  w.zoom_walk_action()->trigger();
}

// The window as it is now, as DIR/NAME when HEADWAY_FIGURES_DIR=DIR (the docs' figures).
void figure(MainWindow& w, const QString& name) {
  const QString dir = qEnvironmentVariable("HEADWAY_FIGURES_DIR");
  if (dir.isEmpty()) return;
  w.map()->replot(QCustomPlot::rpImmediateRefresh);
  QApplication::processEvents();
  QVERIFY(w.grab().save(QDir(dir).filePath(name)));
}

// A plan point as the map's widget pixel.
QPoint pixel_of(MainWindow& w, double x_m, double y_m) {
  return QPoint(static_cast<int>(std::lround(w.map()->xAxis->coordToPixel(x_m))),
                static_cast<int>(std::lround(w.map()->yAxis->coordToPixel(y_m))));
}

// Across MPF's track at the middle of the walk: where the walker went along a corridor (the track
// straight for a few steps), a line 12 m long at right angles to it.
struct Across {
  double x0_m, y0_m, x1_m, y1_m, cx_m, cy_m;
};
Across across_the_walk(const headway::Analysis& a) {
  const auto& t = a.mpf.track;
  const std::size_t k = t.x_m.size() / 2;
  const double dx = t.x_m[k + 4] - t.x_m[k - 4], dy = t.y_m[k + 4] - t.y_m[k - 4], len = std::hypot(dx, dy);
  const double nx = -dy / len, ny = dx / len;
  return {t.x_m[k] - 6.0 * nx, t.y_m[k] - 6.0 * ny, t.x_m[k] + 6.0 * nx, t.y_m[k] + 6.0 * ny, t.x_m[k], t.y_m[k]};
}

// The map's view on the line's middle, `width_m` across, metres square.
void frame_on(MainWindow& w, const Across& line, double width_m) {
  const QRect r = w.map()->axisRect()->rect();
  w.map()->xAxis->setRange(line.cx_m, width_m, Qt::AlignCenter);
  w.map()->yAxis->setRange(line.cy_m, width_m * r.height() / r.width(), Qt::AlignCenter);
  w.map()->replot(QCustomPlot::rpImmediateRefresh);
}

// Paints (or erases, with that tool on) a stroke along the line with the mouse: press, moves, release.
void stroke_with_the_mouse(MainWindow& w, const Across& line) {
  const QRect inside = w.map()->axisRect()->rect();
  const QPoint from = pixel_of(w, line.x0_m, line.y0_m), to = pixel_of(w, line.x1_m, line.y1_m);
  QVERIFY2(inside.contains(from) && inside.contains(to), "the stroke lies in the map's view");
  QTest::mousePress(w.map(), Qt::LeftButton, {}, from);
  for (int i = 1; i <= 12; ++i) QTest::mouseMove(w.map(), from + (to - from) * i / 12);
  QTest::mouseRelease(w.map(), Qt::LeftButton, {}, to);
}

// The largest distance between two tracks' positions at the same step.
double largest_gap_m(const headway::Track& a, const headway::Track& b) {
  double gap = 0.0;
  for (std::size_t i = 0; i < std::min(a.x_m.size(), b.x_m.size()); ++i) gap = std::max(gap, std::hypot(a.x_m[i] - b.x_m[i], a.y_m[i] - b.y_m[i]));
  return gap;
}

// The cell of the walls layer under a plan point.
std::pair<int, int> cell_at(const headway::PaintedWalls& walls, const headway::FloorImage& placement, double x_m, double y_m) {
  headway::WallGrid g = walls.geometry();
  g.placement = placement;
  const auto [cx, cy] = g.plan_to_cell(x_m, y_m);
  return {static_cast<int>(std::floor(cx)), static_cast<int>(std::floor(cy))};
}
}  // namespace

class WallsGuiTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void a_wall_painted_across_the_corridor_changes_mpf_and_undo_gives_the_first_track_back() {
    REQUIRE_SHARED_DATA();
    MainWindow w(false);
    open_on_image_walls(w, kTrace);
    const auto before = w.session().analysis();
    QCOMPARE(QString::fromStdString(before->walls_source), QStringLiteral("image"));
    // The layer: the image's own walls, drawn over it.
    w.walls_action()->setChecked(true);
    const auto image_walls = w.session().walls_layer();
    QVERIFY(image_walls && w.map()->walls_shown());
    QVERIFY(image_walls->same_cells(headway::PaintedWalls(*before->wall_grid)));
    const headway::FloorImage placement = *w.session().project().plan->image;
    const Across line = across_the_walk(*before);
    const auto [cx, cy] = cell_at(*image_walls, placement, line.cx_m, line.cy_m);
    QVERIFY2(!image_walls->blocked_at(cx, cy), "the walk goes through walkable cells");
    QVERIFY(!w.map()->walls_drawn_blocked(cx, cy));
    w.zoom_all_action()->trigger();
    figure(w, QStringLiteral("walls-from-the-image.png"));
    frame_on(w, line, 50.0);

    // A wall painted with the mouse across the corridor: one undo step, MPF runs in it.
    w.paint_walls_action()->setChecked(true);
    QCOMPARE(w.map()->wall_brush(), headway::widgets::WallBrush::paint);
    w.brush_radius()->setValue(0.6);
    const int undo_steps = w.session().undo_stack()->count();
    QSignalSpy ready(&w.session(), &headway::gui::Session::analysisReady);
    stroke_with_the_mouse(w, line);
    QCOMPARE(w.session().undo_stack()->count(), undo_steps + 1);
    QCOMPARE(w.session().undo_stack()->undoText(), QStringLiteral("Paint walls"));
    QVERIFY(w.map()->walls_drawn_blocked(cx, cy));
    QVERIFY(ready.wait(60000));
    const auto after = w.session().analysis();
    QCOMPARE(QString::fromStdString(after->walls_source), QStringLiteral("painted"));
    QVERIFY(after->has(Method::mpf));
    QVERIFY(after->wall_grid->blocked_at_plan(line.cx_m, line.cy_m));
    const double moved_m = largest_gap_m(before->mpf.track, after->mpf.track);
    qInfo("MPF's track moved by up to %.1f m where the wall was painted", moved_m);
    QVERIFY2(moved_m > 2.0, qPrintable(QString::number(moved_m)));
    figure(w, QStringLiteral("walls-painted.png"));

    // Undo: the image's walls again, and MPF's first track exactly.
    w.undo_action()->trigger();
    QVERIFY(wait_for_analysis(w));
    const auto undone = w.session().analysis();
    QCOMPARE(QString::fromStdString(undone->walls_source), QStringLiteral("image"));
    QVERIFY(w.session().walls_layer()->same_cells(*image_walls));
    QVERIFY(!w.map()->walls_drawn_blocked(cx, cy));
    QCOMPARE(undone->mpf.track.x_m, before->mpf.track.x_m);
    QCOMPARE(undone->mpf.track.y_m, before->mpf.track.y_m);

    // Erasing opens it again: redo, then the eraser along the same line.
    w.redo_action()->trigger();
    QVERIFY(wait_for_analysis(w));
    w.erase_walls_action()->setChecked(true);
    QVERIFY(!w.paint_walls_action()->isChecked());
    QCOMPARE(w.map()->wall_brush(), headway::widgets::WallBrush::erase);
    stroke_with_the_mouse(w, line);
    QCOMPARE(w.session().undo_stack()->undoText(), QStringLiteral("Erase walls"));
    QVERIFY(!w.session().walls_layer()->blocked_at(cx, cy));
    QVERIFY(!w.map()->walls_drawn_blocked(cx, cy));
  }

  void the_painted_walls_are_saved_as_a_mask_and_reopened() {
    REQUIRE_SHARED_DATA();
    QTemporaryDir dir;
    const QString project = dir.filePath(QStringLiteral("walk.headway"));
    const QString mask = dir.filePath(QStringLiteral("walk.walls.png"));
    std::vector<double> painted_x;
    Across line{};
    {
      MainWindow w(false);
      open_on_image_walls(w, kTrace);
      line = across_the_walk(*w.session().analysis());
      w.paint_walls_action()->setChecked(true);
      QVERIFY(w.walls_action()->isChecked());  // the brush shows the layer it paints
      stroke_with_the_mouse(w, line);
      QVERIFY(wait_for_analysis(w));
      painted_x = w.session().analysis()->mpf.track.x_m;
      // The autosave keeps the walls painted beside it.
      w.session().autosave();
      w.session().wait_for_autosave();
      const QString autosaved = w.session().autosave_path() + QStringLiteral(".walls.png");
      QVERIFY(QFileInfo::exists(autosaved));
      QCOMPARE(QString::fromStdString(headway::read_project(w.session().autosave_path().toStdString()).plan->image->walls_mask),
               autosaved);
      QVERIFY(w.save_to(project));
      QVERIFY(!w.session().modified());
    }
    QVERIFY(QFileInfo::exists(mask));
    const headway::Project saved = headway::read_project(project.toStdString());
    QCOMPARE(QString::fromStdString(saved.plan->image->walls_mask), QStringLiteral("walk.walls.png"));
    headway::FloorImage image = *saved.plan->image;
    image.path = headway::resolve_project_path(project.toStdString(), image.path);
    QVERIFY(headway::read_wall_mask(mask.toStdString(), image).grid.blocked_at_plan(line.cx_m, line.cy_m));

    MainWindow reopened(false);
    open_on_image_walls(reopened, project);
    const auto a = reopened.session().analysis();
    QCOMPARE(QString::fromStdString(a->walls_source), QStringLiteral("mask"));
    QCOMPARE(QFileInfo(QString::fromStdString(a->walls_file)).canonicalFilePath(), QFileInfo(mask).canonicalFilePath());
    QCOMPARE(a->mpf.track.x_m, painted_x);  // the same walls, the same MPF
    reopened.walls_action()->setChecked(true);
    const auto walls = reopened.session().walls_layer();
    const auto [cx, cy] = cell_at(*walls, *reopened.session().project().plan->image, line.cx_m, line.cy_m);
    QVERIFY(reopened.map()->walls_drawn_blocked(cx, cy));
  }
};

QTEST_MAIN(WallsGuiTest)
#include "test_walls_gui.moc"
