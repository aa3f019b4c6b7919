// SPDX-License-Identifier: GPL-3.0-or-later
// The application's settings written off the GUI thread (settings_writer.hpp).
#include "settings_writer.hpp"

#include <QMutexLocker>
#include <QSettings>

namespace headway::gui {

SettingsWriter::SettingsWriter() {
  writer_.setMaxThreadCount(1);
  writer_.setExpiryTimeout(-1);
}

SettingsWriter::~SettingsWriter() { writer_.waitForDone(); }

void SettingsWriter::set(const QString& key, const QVariant& value) {
  bool schedule = false;
  {
    QMutexLocker lock(&mutex_);
    set_[key] = value;
    schedule = pending_.empty();  // else the write already scheduled takes this one too
    pending_[key] = value;
  }
  if (!schedule) return;
  writer_.start([this] {
    std::map<QString, QVariant> batch;
    {
      QMutexLocker lock(&mutex_);
      batch.swap(pending_);
    }
    QSettings s;  // QSettings objects of their own are safe on any thread
    for (const auto& [k, v] : batch) s.setValue(k, v);
    s.sync();
  });
}

QVariant SettingsWriter::value(const QString& key, const QVariant& fallback) const {
  {
    QMutexLocker lock(&mutex_);
    if (const auto it = set_.find(key); it != set_.end()) return it->second;
  }
  return QSettings().value(key, fallback);
}

bool SettingsWriter::contains(const QString& key) const {
  {
    QMutexLocker lock(&mutex_);
    if (set_.count(key) > 0) return true;
  }
  return QSettings().contains(key);
}

}  // namespace headway::gui
