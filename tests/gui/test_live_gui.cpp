// SPDX-License-Identifier: GPL-3.0-or-later
// Live from a phone in the desktop application, without a phone: the MS ILC trace replayed as
// phyphox serves it on 127.0.0.1 (in this process, twenty times faster than it was walked). The
// window connects, draws the steps, the headings, RKHD's covariance and MPF's cloud as they come,
// and when the walk ends opens the saved recording, whose recorded analysis is the one opening it
// gives.
#include <QAction>
#include <QPlainTextEdit>
#include <QSignalSpy>
#include <QtTest>

#include "headway/io/read_recording.hpp"
#include "headway/live/live_analysis.hpp"
#include "headway/live/phyphox_replay.hpp"
#include "headway/widgets/map_view.hpp"
#include "live_walk.hpp"
#include "main_window.hpp"
#include "experiment_server.hpp"
#include "phone_http.hpp"
#include "phone_server.hpp"

using headway::Method;
using headway::gui::MainWindow;

namespace {
const QString kTrace = QStringLiteral(HEADWAY_SHARED_DATA_DIR "/msilc2020-site1-f1/5dda0214c5b77e0006b17406.txt");
}  // namespace

class LiveGuiTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void a_replayed_walk_is_drawn_live_and_its_recording_reopens_the_same();
  void the_experiment_is_served_for_the_phone_to_load();
};

void LiveGuiTest::the_experiment_is_served_for_the_phone_to_load() {
  headway::phone::ExperimentServer server(headway::phone::headway_phyphox_experiment());
  QVERIFY2(server.listen(QHostAddress::LocalHost), qPrintable(server.error()));
  const headway::phone::HttpResult got = headway::phone::http_get(server.url(), 5000);
  QVERIFY2(got.ok, qPrintable(got.error));
  QFile file(QStringLiteral(HEADWAY_SOURCE_DIR "/resources/phyphox/headway.phyphox"));
  QVERIFY(file.open(QIODevice::ReadOnly));
  QCOMPARE(got.body, file.readAll());
  QCOMPARE(server.served(), std::size_t{1});
  QVERIFY(!headway::phone::http_get(server.url() + QStringLiteral("x"), 5000).ok);  // nothing else is served
}

void LiveGuiTest::a_replayed_walk_is_drawn_live_and_its_recording_reopens_the_same() {
  if (!QFileInfo::exists(kTrace)) {
    if (qEnvironmentVariable("CI") == QLatin1String("true")) QFAIL("CI=true but the shared data is missing");
    QSKIP("shared recordings not found beside the checkout");
  }
  MainWindow w(false);
  w.resize(1440, 900);
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  w.open_path(kTrace);  // its floor, found beside it, is the plan the live walk is analysed on
  QTRY_VERIFY_WITH_TIMEOUT(w.session().analysis() != nullptr && !w.session().busy(), 60000);
  QVERIFY(w.session().project().plan);
  const auto before_live = w.session().analysis();  // drawn until the first live frame

  headway::PhyphoxReplay replay(headway::read_recording(kTrace.toStdString()), {.drop_every = 30}, "s1");
  headway::phone::PhoneServer server(replay, {.speed = 20.0, .max_requests = 20000});
  QVERIFY2(server.listen(0), qPrintable(server.error()));
  QVERIFY(w.start_live(QStringLiteral("127.0.0.1:%1").arg(server.port()), 50));
  QVERIFY(!w.connect_action()->isEnabled());
  QSignalSpy ended(w.live_walk(), &headway::gui::LiveWalk::ended);

  // During the walk: steps come, each method's heading, RKHD's covariance and MPF's cloud with them.
  std::size_t last_steps = 0, growths = 0, clouds = 0;
  double variance_first = -1.0, variance_now = -1.0;
  while (ended.isEmpty()) {
    QVERIFY2(ended.wait(100) || true, "");
    const auto a = w.session().analysis();
    if (!ended.isEmpty() || !a || a == before_live || a->pdr().steps.size() <= last_steps) continue;
    last_steps = a->pdr().steps.size();
    ++growths;
    QVERIFY(a->has(Method::rkhd) && a->has(Method::mpf));
    QCOMPARE(a->rkhd.heading_deg.size(), last_steps);
    QCOMPARE(a->mpf.track.x_m.size(), last_steps);
    QCOMPARE(a->robust->variance_deg2.size(), last_steps);
    variance_now = a->robust->variance_deg2.back()[0];
    if (variance_first < 0.0) variance_first = variance_now;
    if (w.map()->cloud_shown().live_points > 0) ++clouds;
    // The map, zoomed to 40 m at the first step, keeps the walker in view.
    const QCPRange xr = w.map()->xAxis->range(), yr = w.map()->yAxis->range();
    QVERIFY2(std::abs(yr.size() - 40.0) < 1e-6, qPrintable(QString::number(yr.size())));
    QVERIFY(xr.contains(a->mpf.track.x_m.back()) && yr.contains(a->mpf.track.y_m.back()));
    QVERIFY(growths < 100000);
  }
  QVERIFY2(ended.first().at(2).toBool(), qPrintable(ended.first().at(1).toString()));
  QVERIFY2(growths >= 10, qPrintable(QString::number(growths)));  // drawn as it came, not at the end
  QVERIFY(clouds >= 10);
  QVERIFY(variance_now != variance_first);
  QVERIFY(server.requests() > 20);
  // A dropped reply is a lost link: it is retried, and the log says what the walk missed.
  const QString log = w.log_panel()->toPlainText();
  QVERIFY2(log.contains(QStringLiteral("link lost")) && log.contains(QStringLiteral("link back")), qPrintable(log));
  // The last frame, made when the walk ended (the window has already gone on to the saved recording).
  const auto last_frame = w.live_walk()->take_frame();
  QVERIFY(last_frame && last_frame->analysis);
  const auto live_last = last_frame->analysis;
  const QString saved = ended.first().at(0).toString();

  // After the walk: the saved recording, opened with the walk's plan and parameters.
  QTRY_VERIFY_WITH_TIMEOUT(w.session().recording_path() == QFileInfo(saved).absoluteFilePath() &&
                               w.session().analysis() && !w.session().busy() && w.session().analysis() != live_last,
                           60000);
  QVERIFY(w.connect_action()->isEnabled());
  const auto recorded = w.session().analysis();
  QCOMPARE(recorded->pdr().steps.size(), live_last->pdr().steps.size());
  headway::AnalysisOptions o = w.session().live_options();
  const headway::Analysis opened = headway::analyse(headway::read_recording(saved.toStdString()), o);
  for (Method m : opened.methods_run()) QVERIFY(recorded->result(m).heading_deg == opened.result(m).heading_deg);
  QVERIFY(recorded->has(Method::mpf));
  // And the walk drawn live was the recorded analysis with the real-time options, step by step.
  static_cast<headway::Parameters&>(o) = headway::real_time_parameters(o);
  const headway::Analysis real_time = headway::analyse(headway::read_recording(saved.toStdString()), o);
  for (Method m : real_time.methods_run()) QVERIFY(live_last->result(m).heading_deg == real_time.result(m).heading_deg);
  QVERIFY(!w.live_latency_ms().empty());
}

QTEST_MAIN(LiveGuiTest)
#include "test_live_gui.moc"
