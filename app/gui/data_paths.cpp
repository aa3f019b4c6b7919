// SPDX-License-Identifier: GPL-3.0-or-later
#include "data_paths.hpp"

#include <QDir>
#include <QFileInfo>

namespace headway::gui {

QStringList data_dirs(const QString& program_dir) {
  QStringList out;
  const QString installed = QDir::cleanPath(program_dir + QStringLiteral("/../share/headway"));
  if (QFileInfo(installed).isDir()) out << installed;
  // The source tree's data only for a program inside the build tree: an installed program never
  // reads the folder it was built from.
  const QString build_dir = QDir::cleanPath(QStringLiteral(HEADWAY_BUILD_DIR));
  const QString program = QDir::cleanPath(program_dir);
  if (program == build_dir || program.startsWith(build_dir + QLatin1Char('/'))) {
    const QString source = QDir::cleanPath(QStringLiteral(HEADWAY_SOURCE_DATA_DIR));
    if (QFileInfo(source).isDir() && !out.contains(source)) out << source;
  }
  return out;
}

QStringList lesson_paths_in(const QStringList& data_dirs) {
  for (const QString& root : data_dirs) {
    const QDir dir(root + QStringLiteral("/lessons"));
    if (!dir.exists()) continue;
    QStringList out;
    for (const QString& sub : dir.entryList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name)) {
      const QString p = dir.filePath(sub + QStringLiteral("/lesson.headway"));
      if (QFileInfo::exists(p)) out << QFileInfo(p).absoluteFilePath();
    }
    if (!out.isEmpty()) return out;
  }
  return {};
}

}  // namespace headway::gui
