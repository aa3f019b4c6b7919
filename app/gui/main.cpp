// SPDX-License-Identifier: GPL-3.0-or-later
// headway: the desktop application. Thin: it parses the command line and opens the main window.
//   headway [LOG | PROJECT.headway] [--project FILE] [--teaching] [--step N] [--tab NAME] [--explain SECTION] [--walk-set SET [--trajectory NAME=PATTERN]...] [--screenshot OUT.png]
#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>
#include <iostream>
#include <memory>

#include "headway/version.hpp"
#include "headway/widgets/pipeline_panel.hpp"
#include "headway/widgets/walk_set_panel.hpp"
#include "main_window.hpp"

namespace {

// The command line's options, in the order --help lists them.
struct CommandLine {
  QCommandLineOption walk_set, trajectory, project, teaching, explain, step, tab, screenshot;
};

CommandLine command_line_options() {
  const QCommandLineOption project({QStringLiteral("p"), QStringLiteral("project")}, QStringLiteral("Open a project."),
                                   QStringLiteral("FILE"));
  const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                      QStringLiteral("Open, run, save a picture of the window to OUT.png, and exit."),
                                      QStringLiteral("OUT.png"));
  const QCommandLineOption teaching(QStringLiteral("teaching"), QStringLiteral("Start in teaching mode."));
  const QCommandLineOption step(QStringLiteral("step"), QStringLiteral("Move the playback to step N (1-based)."),
                                QStringLiteral("N"));
  const QCommandLineOption tab(QStringLiteral("tab"), QStringLiteral("Show the plot tab NAME (e.g. \"Kalman P\")."),
                               QStringLiteral("NAME"));
  const QCommandLineOption explain(QStringLiteral("explain"),
                                   QStringLiteral("Keep a section of the step explanation in view (detection, turn, segment, "
                                                  "kalman, correction, position, rkhd, mpf)."),
                                   QStringLiteral("SECTION"));
  const QCommandLineOption walk_set(QStringLiteral("walk-set"),
                                    QStringLiteral("Open a walk set (a manifest or a folder) in the Walks panel."),
                                    QStringLiteral("SET"));
  const QCommandLineOption trajectory(QStringLiteral("trajectory"),
                                      QStringLiteral("With --walk-set: score and draw trajectories of your own method as "
                                                     "method NAME ({stem} in PATTERN: the recording's name; TUM or CSV "
                                                     "t_s,x_m,y_m). Repeat for several."),
                                      QStringLiteral("NAME=PATTERN"));
  return {walk_set, trajectory, project, teaching, explain, step, tab, screenshot};
}

// Opens what the command line names and puts the window where it asks; returns the file opened.
QString apply_command_line(headway::gui::MainWindow& window, const QCommandLineParser& parser, const CommandLine& c) {
  QString file = parser.value(c.project);
  if (file.isEmpty() && !parser.positionalArguments().isEmpty()) file = parser.positionalArguments().front();
  if (!file.isEmpty()) window.open_path(file);
  for (const QString& spec : parser.values(c.trajectory)) {
    try {
      window.bring_trajectory(spec.toStdString());
    } catch (const std::invalid_argument& e) {
      std::cerr << "headway: --trajectory: " << e.what() << '\n';
    }
  }
  if (parser.isSet(c.walk_set)) window.open_walk_set(parser.value(c.walk_set));
  if (parser.isSet(c.teaching)) window.set_teaching(true);
  if (parser.isSet(c.tab)) window.show_plot_tab(parser.value(c.tab));
  if (parser.isSet(c.explain)) window.pipeline()->follow_section(parser.value(c.explain));
  if (parser.isSet(c.step)) {  // once, when the walk is first there (later analyses keep the playback's time)
    const int n = parser.value(c.step).toInt();
    auto once = std::make_shared<QMetaObject::Connection>();
    *once = QObject::connect(&window.session(), &headway::gui::Session::analysisReady, &window, [&window, n, once] {
      window.playback_to_step(n - 1);
      QObject::disconnect(*once);
    });
  }
  return file;
}

// Screenshot: wait for the analysis (or an error), let the plots paint, grab, leave.
int take_screenshot(headway::gui::MainWindow& window, const QCommandLineParser& parser, const CommandLine& c,
                    const QString& file) {
  int status = 1;
  auto shoot = [&window, &status, out = parser.value(c.screenshot)] {
    QApplication::processEvents();
    const bool ok = window.grab().save(out);
    std::cerr << (ok ? "screenshot: " : "screenshot failed: ") << out.toStdString() << '\n';
    status = ok ? 0 : 1;
    QApplication::quit();
  };
  QObject::connect(&window.session(), &headway::gui::Session::analysisReady, &window,
                   [&] { QTimer::singleShot(300, &window, shoot); });
  if (parser.isSet(c.walk_set)) {  // the set's evaluation is what there is to see
    QObject::connect(window.walk_set(), &headway::widgets::WalkSetPanel::evaluated, &window,
                     [&] { QTimer::singleShot(300, &window, shoot); });
  } else if (file.isEmpty()) {
    QTimer::singleShot(300, &window, shoot);
  }
  QTimer::singleShot(30000, &window, shoot);  // a safety net: never hang
  QApplication::exec();
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("Headway"));
  QApplication::setOrganizationName(QStringLiteral("Headway"));
  QApplication::setApplicationVersion(QString::fromLatin1(headway::kVersionLine));
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral("Headway: pedestrian dead reckoning studio"));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(QStringLiteral("file"), QStringLiteral("a recording or a .headway project"));
  const CommandLine options = command_line_options();
  for (const QCommandLineOption* o : {&options.walk_set, &options.trajectory, &options.project, &options.teaching, &options.explain,
                                      &options.step, &options.tab, &options.screenshot}) {
    parser.addOption(*o);
  }
  parser.process(app);

  const bool shooting = parser.isSet(options.screenshot);
  headway::gui::MainWindow window(/*interactive=*/!shooting);
  if (shooting) {  // no one sees the log panel: its errors go to stderr
    QObject::connect(&window.session(), &headway::gui::Session::message, [](const QString& text, bool error) {
      if (error) std::cerr << "headway: error: " << text.toStdString() << '\n';
    });
  }
  const QString file = apply_command_line(window, parser, options);
  window.show();
  if (!shooting) return QApplication::exec();
  return take_screenshot(window, parser, options, file);
}
