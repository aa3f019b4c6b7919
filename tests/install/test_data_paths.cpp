// SPDX-License-Identifier: GPL-3.0-or-later
// Where the programs find their data: beside themselves when installed (any prefix), the source
// tree's sample_data/ only from inside the build tree.
#include <gtest/gtest.h>

#include <QDir>

#include "data_paths.hpp"
#include "test_support.hpp"

using headway::gui::data_dirs;
using headway::gui::lesson_paths_in;
using headway::test::TempDir;
using headway::test::write_file;

TEST(DataPaths, AnInstalledProgramReadsShareHeadwayBesideItsFolder) {
  TempDir prefix;  // outside the build tree: P/bin and P/share/headway
  QDir().mkpath(QString::fromStdString(prefix.file("bin")));
  write_file(prefix.file("share/headway/lessons/2-b/lesson.headway"), "{}");
  write_file(prefix.file("share/headway/lessons/1-a/lesson.headway"), "{}");
  QDir().mkpath(QString::fromStdString(prefix.file("share/headway/lessons/3-no-project")));
  const QStringList dirs = data_dirs(QString::fromStdString(prefix.file("bin")));
  ASSERT_EQ(dirs.size(), 1) << dirs.join(',').toStdString();  // never the source tree it was built from
  EXPECT_EQ(dirs[0], QDir::cleanPath(QString::fromStdString(prefix.file("share/headway"))));
  const QStringList lessons = lesson_paths_in(dirs);
  ASSERT_EQ(lessons.size(), 2);
  EXPECT_TRUE(lessons[0].endsWith(QStringLiteral("/share/headway/lessons/1-a/lesson.headway"))) << lessons[0].toStdString();
  EXPECT_TRUE(lessons[1].endsWith(QStringLiteral("/share/headway/lessons/2-b/lesson.headway")));
}

TEST(DataPaths, AnInstalledProgramWithoutDataFindsNone) {
  TempDir prefix;
  QDir().mkpath(QString::fromStdString(prefix.file("bin")));
  EXPECT_TRUE(data_dirs(QString::fromStdString(prefix.file("bin"))).isEmpty());
  EXPECT_TRUE(lesson_paths_in({}).isEmpty());
}

TEST(DataPaths, TheBuildTreeFallsBackToTheSourceSampleData) {
  const QStringList dirs = data_dirs(QStringLiteral(HEADWAY_BUILD_DIR "/app/gui"));
  ASSERT_FALSE(dirs.isEmpty());
  EXPECT_EQ(dirs.back(), QDir::cleanPath(QStringLiteral(HEADWAY_SOURCE_DIR "/sample_data")));
  EXPECT_EQ(lesson_paths_in(dirs).size(), 4);
}
