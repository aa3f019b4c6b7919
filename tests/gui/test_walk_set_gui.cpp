// SPDX-License-Identifier: GPL-3.0-or-later
// The Walks panel as a user meets it (QTest, offscreen): raised when a set is opened, even one
// asked for before the window shows (as `headway --walk-set SET` does); its table filtered by
// group, each column's numbers at the same decimals; the Set tab with the report's figures and
// tables; and another set opened, or the window closed, in the middle of an evaluation.
#include <QComboBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTableView>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QTextDocument>
#include <QtTest>
#include <memory>

#include "sanitized_build.hpp"
#include "headway/io/read_recording.hpp"
#include "headway/pipeline/trajectory_io.hpp"
#include "headway/plan/plan.hpp"
#include "headway/widgets/map_view.hpp"
#include "headway/widgets/walk_set_panel.hpp"
#include "headway/widgets/walk_set_report.hpp"
#include "main_window.hpp"

using headway::gui::MainWindow;
using headway::widgets::WalkSetPanel;

namespace {

const QString kSamples = QStringLiteral(HEADWAY_SOURCE_DIR "/sample_data");
constexpr int kFirstMethodColumn = 4;  // dataset, group, walk, steps, then the methods
constexpr int kStepsColumn = 3;

// A manifest of the three sample walks (one group each) repeated `times`: its path.
QString write_manifest(const QTemporaryDir& dir, const QString& name, int times) {
  QFile f(dir.filePath(name));
  if (!f.open(QIODevice::WriteOnly)) return {};
  f.write("recording,dataset,group,plan,directions_deg\n");
  for (int k = 0; k < times; ++k) {
    f.write(QStringLiteral("%1/sessi-4th-floor/walk.txt,sim,4th,%1/sessi-4th-floor/plan.json,\n"
                           "%1/rectangle-3rd-floor/walk.txt,sim,3rd,,\"0 90 180 270\"\n"
                           "%1/b-to-c-5th-floor/walk.txt,sim,5th,%1/b-to-c-5th-floor/plan.json,\n")
                .arg(kSamples)
                .toUtf8());
  }
  return f.fileName();
}

// A window shown at the size the tests look at.
void show_window(MainWindow& w) {
  w.resize(1400, 900);
  w.show();
}

// Opens the set and waits for its evaluation: false when it did not end within `timeout_ms`.
bool open_and_evaluate(MainWindow& w, const QString& manifest, int timeout_ms) {
  QSignalSpy evaluated(w.walk_set(), &WalkSetPanel::evaluated);
  w.open_walk_set(manifest);
  return evaluated.wait(timeout_ms);
}

// True when a plot has a plottable of that name (its legend's entry).
bool named_plottable(QCustomPlot& plot, const QString& name) {
  for (int i = 0; i < plot.plottableCount(); ++i) {
    if (plot.plottable(i)->name() == name) return true;
  }
  return false;
}

// True when the dock is the one of its tab group the window shows.
bool shown_on_top(QDockWidget* dock) { return dock->isVisible() && !dock->visibleRegion().isEmpty(); }

}  // namespace

class WalkSetGuiTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

 private Q_SLOTS:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  // The command line opens the set before the window shows: the panel is on top once it shows.
  void the_panel_is_raised_for_a_set_asked_for_before_the_window_shows() {
    MainWindow w(false);
    w.resize(1400, 900);
    QSignalSpy evaluated(w.walk_set(), &WalkSetPanel::evaluated);
    w.open_walk_set(write_manifest(dir_, QStringLiteral("three.csv"), 1));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(evaluated.wait(30000));
    auto* walks = w.findChild<QDockWidget*>(QStringLiteral("walks"));
    auto* plots = w.findChild<QDockWidget*>(QStringLiteral("plots"));
    QVERIFY(walks && plots);
    QTRY_VERIFY(shown_on_top(walks));
    QVERIFY(!shown_on_top(plots));  // tabbed with the plots, under the panel
    // A set opened later raises the panel again over the plots.
    plots->raise();
    QTRY_VERIFY(shown_on_top(plots));
    w.open_walk_set(write_manifest(dir_, QStringLiteral("three-again.csv"), 1));
    QVERIFY(evaluated.wait(30000));
    QTRY_VERIFY(shown_on_top(walks));
  }

  void the_table_is_filtered_by_group_with_one_decimals_per_column() {
    MainWindow w(false);
    show_window(w);
    QVERIFY(open_and_evaluate(w, write_manifest(dir_, QStringLiteral("six.csv"), 2), 60000));
    QAbstractItemModel* rows = w.walk_set()->table()->model();
    QCOMPARE(rows->rowCount(), 6);
    QComboBox* groups = w.walk_set()->group_filter();
    QVERIFY(groups->isEnabled());
    QCOMPARE(groups->count(), 4);  // every group, then 4th, 3rd and 5th in the set's order
    QVERIFY2(groups->itemText(2).startsWith(QStringLiteral("3rd (2")), qPrintable(groups->itemText(2)));
    groups->setCurrentIndex(2);
    QCOMPARE(rows->rowCount(), 2);
    for (int r = 0; r < rows->rowCount(); ++r) QCOMPARE(rows->index(r, 1).data().toString(), QStringLiteral("3rd"));
    groups->setCurrentIndex(0);
    QCOMPARE(rows->rowCount(), 6);
    // Each method's column at two decimals (1.40, not 1.4), the steps whole; every cell has a number
    // or says it has none.
    const QRegularExpression two_decimals(QStringLiteral("^\\d+\\.\\d\\d$"));
    int numbers = 0;
    for (int r = 0; r < rows->rowCount(); ++r) {
      QVERIFY(QRegularExpression(QStringLiteral("^\\d+$")).match(rows->index(r, kStepsColumn).data().toString()).hasMatch());
      for (int c = kFirstMethodColumn; c < rows->columnCount(); ++c) {
        const QString text = rows->index(r, c).data().toString();
        QVERIFY2(text == QStringLiteral("–") || two_decimals.match(text).hasMatch(), qPrintable(text));
        numbers += text == QStringLiteral("–") ? 0 : 1;
      }
    }
    QVERIFY(numbers >= 6 * 5);  // the paper's four and RKHD on every walk
    // Sorting a method's column sorts by the value, within the group shown.
    groups->setCurrentIndex(1);
    w.walk_set()->table()->sortByColumn(kFirstMethodColumn + 3, Qt::DescendingOrder);
    QCOMPARE(rows->rowCount(), 2);
    QVERIFY(rows->index(0, kFirstMethodColumn + 3).data().toDouble() >= rows->index(1, kFirstMethodColumn + 3).data().toDouble());
  }

  // The Set tab shows the figures the report has (walk_set_figures) and the summary's tables.
  void the_set_tab_shows_the_reports_figures_and_tables() {
    MainWindow w(false);
    show_window(w);
    QVERIFY(open_and_evaluate(w, write_manifest(dir_, QStringLiteral("set-tab.csv"), 1), 30000));
    headway::widgets::WalkSetReport report;
    report.walks = w.walk_set()->walks();
    report.scores = w.walk_set()->result()->scores.front();
    report.methods.assign(std::begin(headway::kMethods), std::end(headway::kMethods));
    report.figures = headway::summarise_walk_set(report.walks, report.scores, report.methods, headway::Method::ghd, 100);
    const auto figures = headway::widgets::walk_set_figures(report);
    QVERIFY(!figures.empty());
    QTextBrowser* set_page = w.walk_set()->set_page();
    const QString page = set_page->toHtml();
    for (const auto& f : figures) {  // the same figures, pixel for pixel
      const QString name = QFileInfo(f.file).completeBaseName();
      QVERIFY2(page.contains(QStringLiteral("figure:") + name), qPrintable(name));
      const QImage shown = set_page->loadResource(QTextDocument::ImageResource, QUrl(QStringLiteral("figure:") + name)).value<QImage>();
      const QImage in_report = QImage::fromData(f.png, "PNG");
      QCOMPARE(shown.size(), in_report.size());
      QVERIFY2(shown.convertToFormat(QImage::Format_RGB32) == in_report.convertToFormat(QImage::Format_RGB32), qPrintable(name));
    }
    QVERIFY(w.walk_set()->set_page()->toPlainText().contains(QStringLiteral("Walk set: 3 walks")));
    w.walk_set()->tabs()->setCurrentIndex(1);
    QTest::qWait(50);
    QVERIFY(!w.walk_set()->set_page()->grab().isNull());
  }

  // A manifest's trajectory_NAME column brings the user's own method: a column of the table, scored
  // as Headway's methods are, and drawn on the map of the walk opened from the set; a file drawn over
  // a recording opened alone is drawn too, and one that cannot be read is an error in the log.
  void a_brought_trajectory_is_a_column_and_drawn_on_the_walks_map() {
    const QString walk = kSamples + QStringLiteral("/sessi-4th-floor/walk.txt");
    const QString plan = kSamples + QStringLiteral("/sessi-4th-floor/plan.json");
    headway::AnalysisOptions o;
    o.plan = headway::read_plan(plan.toStdString());
    const headway::Analysis a = headway::analyse(headway::read_recording(walk.toStdString()), o);
    const QString tum = dir_.filePath(QStringLiteral("ours_rkhd.tum"));
    QFile out(tum);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(QByteArray::fromStdString(headway::tum_trajectory(a, a.rkhd)));
    out.close();
    QFile m(dir_.filePath(QStringLiteral("brought.csv")));
    QVERIFY(m.open(QIODevice::WriteOnly));
    m.write(QStringLiteral("recording,dataset,group,plan,trajectory_ours\n%1,sim,4th,%2,ours_rkhd.tum\n"
                           "%3/rectangle-3rd-floor/walk.txt,sim,3rd,%3/rectangle-3rd-floor/plan.json,\n")
                .arg(walk, plan, kSamples)
                .toUtf8());
    m.close();
    MainWindow w(false);
    show_window(w);
    QVERIFY(open_and_evaluate(w, m.fileName(), 30000));
    QAbstractItemModel* rows = w.walk_set()->table()->model();
    const int last = rows->columnCount() - 1;
    QCOMPARE(last, kFirstMethodColumn + static_cast<int>(headway::kMethodCount));
    QCOMPARE(rows->headerData(last, Qt::Horizontal).toString(), QStringLiteral("ours (m)"));
    QCOMPARE(rows->index(0, last).data().toString(), rows->index(0, kFirstMethodColumn + 4).data().toString());  // RKHD's
    QCOMPARE(rows->index(1, last).data().toString(), QStringLiteral("–"));  // no file in its row
    QVERIFY(w.walk_set()->set_page()->toPlainText().contains(QStringLiteral("ours")));
    // Opened from the set, the walk's map draws the trajectory under its name.
    QSignalSpy ready(&w.session(), &headway::gui::Session::analysisReady);
    w.open_walk(w.walk_set()->walks().front());
    QVERIFY(ready.wait(30000));
    QCOMPARE(w.overlaid().size(), std::size_t(1));
    auto* map = w.findChild<headway::widgets::MapView*>();
    QVERIFY(map);
    QTRY_VERIFY(named_plottable(*map, QStringLiteral("ours")));
    // Drawn over a recording of its own; a file that is no trajectory is refused in the log.
    QVERIFY(w.overlay_trajectory(tum));
    QVERIFY(named_plottable(*map, QStringLiteral("ours_rkhd")));
    QVERIFY(!w.overlay_trajectory(m.fileName()));
  }

  // Another set opened mid-run replaces the first (whose result never shows); the window closed
  // mid-run stops the evaluation at the walk it is on instead of waiting for the whole set.
  void another_set_or_closing_the_window_mid_run_stops_the_evaluation() {
    const QString big = write_manifest(dir_, QStringLiteral("big.csv"), 1000);
    const QString small = write_manifest(dir_, QStringLiteral("small.csv"), 1);
    auto w = std::make_unique<MainWindow>(false);
    show_window(*w);
    QSignalSpy opened(w->walk_set(), &WalkSetPanel::opened);
    QSignalSpy evaluated(w->walk_set(), &WalkSetPanel::evaluated);
    w->open_walk_set(big);
    QVERIFY(opened.wait(60000));
    QCOMPARE(w->walk_set()->walks().size(), std::size_t(3000));
    QVERIFY(w->walk_set()->busy());
    w->open_walk_set(small);
    QVERIFY(evaluated.wait(60000));
    QCOMPARE(evaluated.size(), 1);
    QCOMPARE(w->walk_set()->walks().size(), std::size_t(3));
    QCOMPARE(w->walk_set()->result()->walks.size(), std::size_t(3));
    QCOMPARE(w->walk_set()->table()->model()->rowCount(), 3);
    w->open_walk_set(big);
    QVERIFY(opened.wait(60000));
    QTest::qWait(300);
    QVERIFY(w->walk_set()->busy());
    QElapsedTimer closing;
    closing.start();
    w.reset();
    qInfo("closed in %lld ms", static_cast<long long>(closing.elapsed()));
    // The whole set takes far longer than its walk in progress.
    // (Under the sanitizers the walk in progress takes several times longer.)
    const qint64 budget_ms = headway::test::kSanitizedBuild ? 60000 : 10000;
    QVERIFY2(closing.elapsed() < budget_ms, qPrintable(QString::number(closing.elapsed())));
  }
};

QTEST_MAIN(WalkSetGuiTest)
#include "test_walk_set_gui.moc"
