// SPDX-License-Identifier: GPL-3.0-or-later
// Test helper for tests/gui/test_reliability_gui.cpp: opens a project in the GUI (offscreen),
// deletes its first corridor, lets the autosave run as its timer would, and dies by SIGKILL, as
// a crash or a killed session would end it. Usage: headway_gui_crash_helper PROJECT.headway
#include <QApplication>
#include <QSignalSpy>
#include <csignal>
#include <cstdio>

#include "main_window.hpp"

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  if (argc != 2) {
    std::fprintf(stderr, "usage: headway_gui_crash_helper PROJECT.headway\n");
    return 2;
  }
  headway::gui::MainWindow w(false);
  w.show();
  QSignalSpy ready(&w.session(), &headway::gui::Session::analysisReady);
  w.open_path(QString::fromLocal8Bit(argv[1]));
  if (!ready.wait(60000)) return 3;
  w.session().delete_corridor(0);
  w.session().autosave();  // what the 30 s autosave timer does
  w.session().wait_for_autosave();  // written on its own thread: the crash comes after it is on disk
  std::raise(SIGKILL);
  return 4;
}
