// SPDX-License-Identifier: GPL-3.0-or-later
// Measures the window's live mode on a replayed walk. Not a Google Benchmark: a measuring program,
// run by scripts/measure-live. The recording is served as phyphox serves it (PhoneServer) by a
// second process, this program started again with --serve, so that the figures are the window's
// alone, as with a phone; the window connects (MainWindow::start_live) and when the walk ends this
// prints the frames drawn, the time from the arrival of the reply that completed a step to the step
// drawn (MainWindow::live_latency_ms: p50, p95, max), the longest stall of the event loop, the CPU
// time over the wall time and the memory (the resident set every 10 s of wall time, and its peak).
// With --shots DIR it saves the window at the steps of --shot-steps, the Connect dialog with the
// experiment's QR code, and the saved recording reopened in teaching mode at a quarter of the walk.
//   headway_measure_live_gui RECORDING [--project P.headway] [--speed X] [--repeat N] [--poll-ms N]
//                            [--shots DIR] [--shot-steps N,N...]
// RECORDING is opened (its floor found beside it, as an MS ILC trace's) unless --project is given;
// --repeat serves it N times end to end (a long walk from a short one).
#include <sys/resource.h>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QThread>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "connect_dialog.hpp"
#include "event_loop_stall_meter.hpp"
#include "experiment_server.hpp"
#include "headway/io/read_recording.hpp"
#include "headway/live/phyphox_replay.hpp"
#include "live_walk.hpp"
#include "main_window.hpp"
#include "phone_server.hpp"

using namespace headway;

namespace {

struct Options {
  QString recording, project, shots;
  double speed = 1.0;
  int repeat = 1, poll_ms = 100;
  std::vector<int> shot_steps;
};

Options parse(const QStringList& args) {
  Options o;
  o.recording = args.value(1);
  for (int i = 2; i + 1 < args.size(); i += 2) {
    const QString& k = args[i];
    const QString& v = args[i + 1];
    if (k == "--project") o.project = v;
    else if (k == "--speed") o.speed = v.toDouble();
    else if (k == "--repeat") o.repeat = v.toInt();
    else if (k == "--poll-ms") o.poll_ms = v.toInt();
    else if (k == "--shots") o.shots = v;
    else if (k == "--shot-steps") {
      for (const QString& s : v.split(',')) o.shot_steps.push_back(s.toInt());
    } else {
      std::cerr << "unknown option " << k.toStdString() << '\n';
      std::exit(2);
    }
  }
  return o;
}

// The recording's sensors `n` times end to end, each copy starting a sample period after the last.
Recording repeated(Recording r, int n) {
  const Recording one = r;
  const double span_s = one.accel.back().t_s - one.accel.front().t_s + 0.01;
  for (int k = 1; k < n; ++k) {
    const double dt = k * span_s;
    for (auto s : one.accel) r.accel.push_back({s.t_s + dt, s.x, s.y, s.z});
    for (auto s : one.gyro) r.gyro.push_back({s.t_s + dt, s.x, s.y, s.z});
    for (auto s : one.mag) r.mag.push_back({s.t_s + dt, s.x, s.y, s.z});
    for (auto s : one.orientation) r.orientation.push_back({s.t_s + dt, s.yaw_deg, s.pitch_deg, s.roll_deg});
  }
  return r;
}

// --serve: the phone's side, in a process of its own; prints its address, serves until killed.
int serve(const Options& o, int argc, char** argv) {
  QCoreApplication app(argc, argv);
  PhyphoxReplay replay(repeated(read_recording(o.recording.toStdString()), o.repeat), {}, "measure");
  phone::PhoneServer server(replay, {.speed = o.speed});
  if (!server.listen(0)) return 1;
  std::cout << "127.0.0.1:" << server.port() << std::endl;
  return QCoreApplication::exec();
}

double cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double status_mb(const std::string& key) {  // VmRSS, VmHWM: /proc/self/status, kB
  std::ifstream f("/proc/self/status");
  for (std::string line; std::getline(f, line);) {
    if (line.rfind(key + ":", 0) == 0) return std::stod(line.substr(key.size() + 1)) / 1024.0;
  }
  return 0.0;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5)];
}

void save(QWidget* w, const QString& path) {
  QApplication::processEvents();
  std::cerr << (w->grab().save(path) ? "saved " : "could not save ") << path.toStdString() << '\n';
}

// The Connect dialog as File › Connect shows it, the experiment served on this computer's address.
void shoot_connect_dialog(gui::MainWindow& w, const QString& dir) {
  phone::ExperimentServer server(phone::headway_phyphox_experiment());
  const QHostAddress here = phone::local_network_address();
  if (!server.listen(here.isNull() ? QHostAddress(QHostAddress::LocalHost) : here)) return;
  gui::ConnectDialog d(QStringLiteral("192.168.1.20:8080"), &server, &w);
  d.show();
  save(&d, dir + "/live-connect.png");
}

struct Measure {
  QElapsedTimer wall;
  double cpu0_s = 0.0, cpu_s = 0.0, wall_s = 0.0;
  std::vector<std::pair<double, double>> rss;  // (wall s, MB)
  qint64 stall_ms = 0;
  QString saved, why;
  bool ok = false;
};

void print(const Options& o, const gui::MainWindow& w, const Measure& m) {
  const auto& lat = w.live_latency_ms();
  std::printf("replay: %s x%d at %.1fx, polled every %d ms\n", o.recording.toUtf8().constData(), o.repeat, o.speed, o.poll_ms);
  std::printf("walk ended: %s (%s)\n", m.why.toUtf8().constData(), m.ok ? "recorded" : "failed");
  std::printf("frames drawn: %zu in %.1f s wall (%.1f a second)\n", lat.size(), m.wall_s, static_cast<double>(lat.size()) / m.wall_s);
  const auto longest = std::max_element(lat.begin(), lat.end());
  std::printf("reply to drawn step, ms: p50 %.1f  p95 %.1f  max %.1f (frame %td)  first frame %.1f\n", percentile(lat, 0.5),
              percentile(lat, 0.95), lat.empty() ? 0.0 : *longest, longest - lat.begin(), lat.empty() ? 0.0 : lat.front());
  std::printf("the last frames, ms:");
  for (std::size_t k = lat.size() > 5 ? lat.size() - 5 : 0; k < lat.size(); ++k) std::printf(" %.1f", lat[k]);
  std::printf("\n");
  std::printf("longest event-loop stall: %lld ms\n", static_cast<long long>(m.stall_ms));
  std::printf("CPU: %.1f s over %.1f s wall = %.1f %% of one core (the window's process: GUI and link threads)\n",
              m.cpu_s, m.wall_s, 100.0 * m.cpu_s / m.wall_s);
  std::printf("resident memory, MB (wall s: MB):");
  for (const auto& [t, mb] : m.rss) std::printf(" %.0f:%.0f", t, mb);
  const double rec_mb = static_cast<double>(QFileInfo(m.saved).size()) / 1e6;
  std::printf("\npeak resident %.0f MB; the saved recording %.1f MB\n", status_mb("VmHWM"), rec_mb);
}

// The walk: connected, drawn, measured; the shots taken as the steps come; the reopened recording.
int measure(const Options& o, gui::MainWindow& w, QProcess& server) {
  Measure m;
  const QString address = QString::fromUtf8(server.readLine()).trimmed();
  if (!o.shots.isEmpty()) shoot_connect_dialog(w, o.shots);
  std::vector<int> shots = o.shot_steps;
  bench::EventLoopStallMeter stalls;
  m.cpu0_s = cpu_s();
  m.wall.start();
  if (!w.start_live(address, o.poll_ms)) return 1;
  QObject::connect(&w.session(), &gui::Session::analysisReady, &w, [&] {
    const auto a = w.session().analysis();
    if (!w.live_walk() || !w.live_walk()->running() || !a || shots.empty()) return;
    if (static_cast<int>(a->pdr().steps.size()) < shots.front()) return;
    shots.erase(shots.begin());
    QTimer::singleShot(0, &w, [&w, &o, n = a->pdr().steps.size()] {
      save(&w, QStringLiteral("%1/live-walk-%2.png").arg(o.shots).arg(n));
    });
  });
  QTimer rss;
  QObject::connect(&rss, &QTimer::timeout, [&] { m.rss.emplace_back(static_cast<double>(m.wall.elapsed()) / 1000.0, status_mb("VmRSS")); });
  rss.start(10000);
  QObject::connect(w.live_walk(), &gui::LiveWalk::ended, &w, [&](const QString& path, const QString& why, bool ok) {
    m.cpu_s = cpu_s() - m.cpu0_s;
    m.wall_s = static_cast<double>(m.wall.elapsed()) / 1000.0;
    m.stall_ms = stalls.longest_ms();
    m.rss.emplace_back(m.wall_s, status_mb("VmRSS"));
    m.saved = path, m.why = why, m.ok = ok;
    rss.stop();
    if (!ok) QApplication::quit();
    QTimer::singleShot(120000, &w, [] { QApplication::quit(); });  // the reopening, at most two minutes
  });
  // The saved recording reopened (its recorded analysis): the replay's view.
  QObject::connect(&w.session(), &gui::Session::analysisReady, &w, [&] {
    if (m.saved.isEmpty() || w.session().recording_path() != QFileInfo(m.saved).absoluteFilePath()) return;
    if (!o.shots.isEmpty()) {
      w.set_teaching(true);  // the replay as a class goes through it: the step explained, the cloud
      w.playback_to_step(static_cast<int>(w.session().analysis()->pdr().steps.size()) / 4);
      save(&w, o.shots + "/live-replay.png");
    }
    QApplication::quit();
  });
  QApplication::exec();
  print(o, w, m);
  return m.ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  QStringList args;
  for (int i = 0; i < argc; ++i) args << QString::fromLocal8Bit(argv[i]);
  const bool serving = args.size() > 1 && args[1] == "--serve";
  if (serving) args.removeAt(1);
  if (args.size() < 2) {
    std::cerr << "usage: headway_measure_live_gui RECORDING [--project P] [--speed X] [--repeat N] [--poll-ms N] "
                 "[--shots DIR] [--shot-steps N,N...]\n";
    return 2;
  }
  const Options o = parse(args);
  if (serving) return serve(o, argc, argv);
  QTemporaryDir home;  // the live walk's recording and the settings go here, not to the user's
  qputenv("XDG_DATA_HOME", home.filePath("data").toUtf8());
  qputenv("XDG_CONFIG_HOME", home.filePath("config").toUtf8());
  QApplication app(argc, argv);
  gui::MainWindow w(false);
  w.resize(1440, 900);
  w.show();
  w.open_path(o.project.isEmpty() ? o.recording : o.project);
  QElapsedTimer opening;
  opening.start();
  while ((!w.session().analysis() || w.session().busy()) && opening.elapsed() < 120000) {
    QApplication::processEvents();
    QThread::msleep(10);
  }
  if (!w.session().analysis()) return 1;
  QProcess server;
  QStringList server_args{"--serve", o.recording, "--speed", QString::number(o.speed), "--repeat", QString::number(o.repeat)};
  server.start(QCoreApplication::applicationFilePath(), server_args);
  if (!server.waitForReadyRead(30000)) return 1;
  const int status = measure(o, w, server);
  server.kill();
  server.waitForFinished();
  return status;
}
