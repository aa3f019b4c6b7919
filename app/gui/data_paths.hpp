// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Where Headway's data (the sample projects and the lessons) is found.
// An installed Headway looks beside itself: <program's folder>/../share/headway, so any install
// prefix works. A program in the build tree falls back to the source tree's sample_data/.
#include <QString>
#include <QStringList>

namespace headway::gui {

/// The data folders that exist, in order of preference, for a program in `program_dir`.
QStringList data_dirs(const QString& program_dir);

/// Each lesson (<data>/lessons/<name>/lesson.headway) of the first data folder that has any,
/// sorted by folder name; absolute paths.
QStringList lesson_paths_in(const QStringList& data_dirs);

}  // namespace headway::gui
