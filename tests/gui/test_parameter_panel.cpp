// SPDX-License-Identifier: GPL-3.0-or-later
// The parameter panel made from the parameter table: a row for every parameter, each value shown
// and read back exactly, the advanced rows folded, and an edit that reaches the saved project.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QtTest>

#include "headway/pipeline/project.hpp"
#include "headway/widgets/parameter_panel.hpp"
#include "main_window.hpp"
#include "other_parameter_values.hpp"

using headway::ParameterRow;
using headway::Parameters;
using headway::parameter_table;
using headway::widgets::ParameterPanel;

class ParameterPanelTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void every_parameter_has_a_row_that_shows_and_reads_back_its_value() {
    ParameterPanel panel;
    const Parameters changed = headway::test::every_parameter_changed();
    panel.set_parameters(changed, std::nullopt);
    for (const ParameterRow& row : parameter_table()) {
      QVERIFY2(panel.editor(row.key), row.key.data());
      QVERIFY2(panel.editor(row.key)->toolTip().contains(QString::fromStdString("--" + headway::flag_name(row))), row.key.data());
    }
    const Parameters read = panel.parameters();
    for (const ParameterRow& row : parameter_table()) {
      QVERIFY2(row.get(read) == row.get(changed), row.key.data());
    }
    // A value finer than the box shows (K to four decimals in a three-decimal box) is kept exactly.
    Parameters fine;
    fine.pdr.step_k = 0.3812;
    panel.set_parameters(fine, std::nullopt);
    QCOMPARE(panel.parameters().pdr.step_k, 0.3812);
    panel.set_parameters({}, std::nullopt);
    QVERIFY(panel.parameters() == Parameters{});
  }

  void the_advanced_rows_are_folded_until_asked_for() {
    ParameterPanel panel;
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QWidget* advanced = panel.editor("mpf.recovery_patience");
    QWidget* common = panel.editor("mpf.particles");
    QVERIFY(!advanced->isVisible());
    QVERIFY(common->isVisible());
    panel.show_advanced()->setChecked(true);
    QVERIFY(advanced->isVisible());
  }

  void an_edit_of_an_advanced_parameter_is_one_undo_step_and_is_saved() {
    QTemporaryDir dir;
    headway::Project p;
    p.recording_path = HEADWAY_SOURCE_DIR "/sample_data/rectangle-3rd-floor/walk.txt";
    p.directions_deg = std::vector<double>{0, 90, 180, 270};
    const QString path = dir.filePath(QStringLiteral("p.headway"));
    headway::write_project(path.toStdString(), p);
    headway::gui::MainWindow w(false);
    w.open_path(path);
    QTRY_VERIFY_WITH_TIMEOUT(w.session().analysis() != nullptr, 30000);
    w.parameters()->show_advanced()->setChecked(true);
    auto* jitter = w.parameters()->editor<QSpinBox>("rkhd.jitter_window_steps");
    QVERIFY(jitter);
    jitter->setValue(20);
    QCOMPARE(w.session().project().robust.jitter_window_steps, 20);
    QTRY_VERIFY_WITH_TIMEOUT(w.session().analysis() != nullptr && w.session().analysis()->robust_options.jitter_window_steps == 20, 30000);
    QVERIFY(w.session().save(path));
    QCOMPARE(headway::read_project(path.toStdString()).robust.jitter_window_steps, 20);
    w.session().undo_stack()->undo();
    QCOMPARE(w.session().project().robust.jitter_window_steps, 50);
    QCOMPARE(jitter->value(), 50);
  }
};

QTEST_MAIN(ParameterPanelTest)
#include "test_parameter_panel.moc"
