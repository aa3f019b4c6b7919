// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The application's settings (recent files, the last folder, the window's layout) written on a
// thread of their own. QSettings saves its file safely, with an fdatasync, at every sync; on the GUI
// thread that is a stall of a tenth of a second or more while the disk is busy (right after a large
// log was written, or on a network home), and opening a file wrote twice. Values set here are read
// back at once (value()), and reach the file in the order set; the destructor waits for the last
// write, so nothing set is lost on quitting.
#include <QMutex>
#include <QThreadPool>
#include <QVariant>
#include <map>

namespace headway::gui {

class SettingsWriter {
 public:
  SettingsWriter();
  ~SettingsWriter();
  SettingsWriter(const SettingsWriter&) = delete;
  SettingsWriter& operator=(const SettingsWriter&) = delete;

  /// Sets `key` now (value() returns it) and writes it to the settings file in the background.
  void set(const QString& key, const QVariant& value);
  /// The value set in this run, else the settings file's, else `fallback`.
  QVariant value(const QString& key, const QVariant& fallback = {}) const;
  bool contains(const QString& key) const;

 private:
  mutable QMutex mutex_;
  std::map<QString, QVariant> set_;      // every value set in this run
  std::map<QString, QVariant> pending_;  // set and not yet handed to the writer
  QThreadPool writer_;                   // one thread: the writes in order
};

}  // namespace headway::gui
