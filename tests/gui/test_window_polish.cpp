// SPDX-License-Identifier: GPL-3.0-or-later
// The main window at the size a new user meets it (1440×900, offscreen): axis titles that fit,
// the metrics table without scrolling, the map's legend off the trajectories.
#include <QComboBox>
#include <QScrollArea>
#include <QScrollBar>
#include <QTemporaryDir>
#include <QtTest>

#include "headway/pipeline/project.hpp"
#include "headway/widgets/analysis_plots.hpp"
#include "headway/widgets/figure_export.hpp"
#include "headway/widgets/map_view.hpp"
#include "headway/widgets/metrics_table.hpp"
#include "headway/widgets/parameter_panel.hpp"
#include "main_window.hpp"

using headway::gui::MainWindow;

namespace {
const QString kProject = QStringLiteral(HEADWAY_SOURCE_DIR "/sample_data/sessi-4th-floor/project.headway");

void open_at_1440x900(MainWindow& w, const QString& path) {
  w.resize(1440, 900);
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  w.open_path(path);
  QTRY_VERIFY_WITH_TIMEOUT(w.session().analysis() != nullptr, 30000);
  QTest::qWait(50);
}

headway::widgets::AnalysisPlot* plot_named(MainWindow& w, const QString& figure) {
  for (auto* p : w.plots()) {
    if (p->figure_name() == figure) return p;
  }
  return nullptr;
}

// The extent of a left axis's title along the widget's height: it is drawn centred on its axis rect.
std::pair<double, double> title_span(QCPAxisRect* r) {
  QCPAxis* axis = r->axis(QCPAxis::atLeft);
  const double half = 0.5 * QFontMetricsF(axis->labelFont()).horizontalAdvance(axis->label());
  return {r->rect().center().y() - half, r->rect().center().y() + half};
}
}  // namespace

class WindowPolishTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void the_heading_axis_title_fits_inside_the_plot() {
    MainWindow w(false);
    open_at_1440x900(w, kProject);
    w.show_plot_tab(QStringLiteral("Headings"));
    auto* headings = plot_named(w, QStringLiteral("headings"));
    QVERIFY(headings);
    headings->replot(QCustomPlot::rpImmediateRefresh);
    QVERIFY2(headings->height() < 400, "the plots' dock is low at this size: the case the title must survive");
    const auto [top, bottom] = title_span(headings->axisRect());
    QVERIFY2(top >= 0.0 && bottom <= headings->height(),
             qPrintable(QStringLiteral("'%1' spans %2…%3 in a plot %4 px high")
                            .arg(headings->yAxis->label()).arg(top).arg(bottom).arg(headings->height())));
    QVERIFY2(headings->yAxis->label().startsWith(QStringLiteral("heading (°")), qPrintable(headings->yAxis->label()));
    for (const QString& tab : {QStringLiteral("Kalman P"), QStringLiteral("Kalman A…E"), QStringLiteral("Corrections δ"),
                               QStringLiteral("Position error"), QStringLiteral("Signals")}) {  // the others too
      w.show_plot_tab(tab);
      QTest::qWait(20);
      for (auto* p : w.plots()) {
        if (!p->isVisible()) continue;  // the tab shown
        p->replot(QCustomPlot::rpImmediateRefresh);
        for (QCPAxisRect* r : p->axisRects()) {
          const auto [t, b] = title_span(r);
          QVERIFY2(t >= 0.0 && b <= p->height(),
                   qPrintable(tab + QStringLiteral(": ") + r->axis(QCPAxis::atLeft)->label()));
        }
      }
    }
    // Exported at 1200×800 there is room: the whole title comes back.
    QTemporaryDir dir;
    headway::widgets::save_plot(*headings, dir.filePath(QStringLiteral("h.png")), 1200, 800);
    QCOMPARE(headings->yAxis->label(), QStringLiteral("heading (°, clockwise from north or plan up)"));
  }

  void the_metrics_table_shows_every_row_without_scrolling() {
    MainWindow w(false);
    open_at_1440x900(w, kProject);
    auto* t = w.metrics_table();
    QVERIFY(t->isVisible());
    for (int r = 0; r < t->rowCount(); ++r) {
      const QRect row = t->visualRect(t->model()->index(r, 0));
      QVERIFY2(t->viewport()->rect().contains(row), qPrintable(QStringLiteral("row %1 at %2..%3 of a viewport %4 px high")
                                                                   .arg(r).arg(row.top()).arg(row.bottom()).arg(t->viewport()->height())));
    }
    QCOMPARE(t->verticalScrollBar()->maximum(), 0);
  }

  void the_parameter_form_has_room_for_several_rows() {
    // Stacked under the corridors and over the metrics, the form's viewport was two rows high at
    // this size; as a tab beside the corridors it has the height the metrics leave.
    MainWindow w(false);
    open_at_1440x900(w, kProject);
    auto* panel = w.findChild<headway::widgets::ParameterPanel*>();
    QVERIFY(panel);
    QVERIFY2(panel->isVisible(), "the Parameters tab is the one raised");
    auto* scroll = qobject_cast<QScrollArea*>(panel->parentWidget()->parentWidget());
    QVERIFY(scroll);
    const int row = panel->findChild<QComboBox*>()->sizeHint().height();
    QVERIFY2(scroll->viewport()->height() >= 5 * row,
             qPrintable(QStringLiteral("%1 px for rows of %2 px").arg(scroll->viewport()->height()).arg(row)));
    QVERIFY(w.metrics_table()->isVisible());
  }

  void the_map_legend_leaves_the_ipin_trajectories_free() {
    const QString log = QStringLiteral(HEADWAY_SHARED_DATA_DIR "/ipin2023-t3/IPIN2023_T3_TrainingTrial22_repetition01.txt");
    if (!QFileInfo::exists(log)) {
      if (qEnvironmentVariable("CI") == QLatin1String("true")) QFAIL("CI=true but the shared IPIN recording is missing");
      QSKIP("the shared IPIN recording is not there");
    }
    QTemporaryDir dir;
    headway::Project p;
    p.recording_path = log.toStdString();
    p.directions_deg = std::vector<double>{339.264, 69.264, 159.264, 249.264};
    p.pdr.declination_deg = 4.0;
    const QString project = dir.filePath(QStringLiteral("ipin.headway"));
    headway::write_project(project.toStdString(), p);
    MainWindow w(false);
    open_at_1440x900(w, project);
    auto* map = w.map();
    map->replot(QCustomPlot::rpImmediateRefresh);
    // The trajectories' bounding box in pixels: every method's track, the truth, the start.
    const auto a = w.session().analysis();
    QVERIFY(a->methods.has_value());
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    auto add = [&](double x, double y) {
      const double px = map->xAxis->coordToPixel(x), py = map->yAxis->coordToPixel(y);
      x0 = std::min(x0, px);
      x1 = std::max(x1, px);
      y0 = std::min(y0, py);
      y1 = std::max(y1, py);
    };
    add(a->pdr().start_x_m, a->pdr().start_y_m);
    for (headway::Method m : headway::kMethods) {
      const auto& t = a->result(m).track;
      for (std::size_t i = 0; i < t.x_m.size(); ++i) {
        if (a->pdr().steps[i].integrated) add(t.x_m[i], t.y_m[i]);
      }
    }
    for (const auto& tp : a->recording().truth) add(tp.x_m, tp.y_m);
    const QRectF data(QPointF(x0, y0), QPointF(x1, y1));
    const QRectF legend = map->legend->outerRect();
    const QRect area = map->axisRect()->rect();
    // A corner is free when the legend placed there misses the box; the walk leaves at least one.
    int free_corners = 0;
    for (bool right : {false, true}) {
      for (bool bottom : {false, true}) {
        QRectF q(QPointF(0, 0), legend.size());
        q.moveLeft(right ? area.right() - q.width() + 1 : area.left());
        q.moveTop(bottom ? area.bottom() - q.height() + 1 : area.top());
        if (!q.intersects(data)) ++free_corners;
      }
    }
    QVERIFY2(free_corners > 0, "no corner of the map is free of the IPIN walk at this size");
    QVERIFY2(!legend.intersects(data), qPrintable(QStringLiteral("legend %1,%2 %3×%4 over the trajectories %5,%6 %7×%8")
                                                     .arg(legend.x()).arg(legend.y()).arg(legend.width()).arg(legend.height())
                                                     .arg(data.x()).arg(data.y()).arg(data.width()).arg(data.height())));
  }

  void the_kalman_tabs_show_rkhds_filter_when_chosen() {
    MainWindow w(false);
    open_at_1440x900(w, kProject);
    w.show_plot_tab(QStringLiteral("Kalman P"));
    QTest::qWait(20);
    QVERIFY(w.kalman_source()->isVisible());  // the chooser sits beside the Kalman tabs …
    auto* covariance = plot_named(w, QStringLiteral("kalman_covariance"));
    QVERIFY(covariance);
    QCOMPARE(covariance->graphCount(), 5);  // KHD: A…E over its updates
    const auto analysis = w.session().analysis();
    QVERIFY(analysis && analysis->robust);
    const auto steps = static_cast<int>(analysis->robust->state_deg.size());
    QCOMPARE(steps, static_cast<int>(analysis->pdr().steps.size()));
    w.kalman_source()->setCurrentIndex(1);
    auto* rkhd = plot_named(w, QStringLiteral("rkhd_covariance"));
    QVERIFY2(rkhd == covariance, "the same tab now draws RKHD's filter");
    QCOMPARE(rkhd->graphCount(), 6);  // the heading and A…E over every step
    QCOMPARE(rkhd->graph(1)->dataCount(), steps);
    QCOMPARE(rkhd->graph(1)->data()->at(steps - 1)->value, analysis->robust->variance_deg2.back()[1]);
    auto* coefficients = plot_named(w, QStringLiteral("rkhd_coefficients"));
    QVERIFY(coefficients);
    QCOMPARE(coefficients->graphCount(), 5);
    QCOMPARE(coefficients->graph(4)->data()->at(0)->value, analysis->robust->state_deg.front()[5]);  // E
    w.kalman_source()->setCurrentIndex(0);
    QVERIFY(plot_named(w, QStringLiteral("kalman_covariance")));
    w.show_plot_tab(QStringLiteral("Headings"));
    QTest::qWait(20);
    QVERIFY(!w.kalman_source()->isVisible());  // … and only there
  }
};

QTEST_MAIN(WindowPolishTest)
#include "test_window_polish.moc"
