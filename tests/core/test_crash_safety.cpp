// SPDX-License-Identifier: GPL-3.0-or-later
// No lost work: a save killed at any moment leaves the old file or the new one,
// complete; a save that cannot be written (read-only folder, full disk) fails with a message and
// leaves the file as it was.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <random>
#include <thread>

#include "headway/pipeline/project.hpp"
#include "read_only_folder.hpp"
#include "sanitized_build.hpp"
#include "save_loop_projects.hpp"
#include "test_support.hpp"

extern char** environ;

using namespace headway;
using headway::test::read_file;
using headway::test::TempDir;

namespace {

pid_t spawn_save_loop(const std::string& path) {
  pid_t pid = 0;
  std::string exe = HEADWAY_SAVE_LOOP_PATH;
  char* argv[] = {exe.data(), const_cast<char*>(path.c_str()), nullptr};
  if (posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv, environ) != 0) return -1;
  return pid;
}

ino_t inode(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 ? st.st_ino : 0;
}

std::size_t leftover_temporaries(const std::string& dir) {
  std::size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) n += e.path().filename().string().find(".tmp-") != std::string::npos;
  return n;
}

}  // namespace

TEST(CrashSafety, AKilledSaveLeavesTheOldOrTheNewFileComplete) {
  // What this checks is the file system's atomic rename, which the release suite runs; under ASan
  // one save of this project takes seconds and the 100 rounds about six minutes.
  if (headway::test::kSanitizedBuild)
    GTEST_SKIP() << "the crash test runs in the release suite (scripts/test), not under the sanitizers";
  TempDir dir;
  const std::string path = dir.file("p.headway");
  const std::string old_text = project_to_json(headway::test::crash_test_project(0));
  const std::string new_text = project_to_json(headway::test::crash_test_project(1));
  ASSERT_GT(old_text.size(), 500000u);  // a save takes long enough to be interrupted in the middle
  write_project(path, headway::test::crash_test_project(0));
  // The kill lands at a random moment of the next two saves or so: their duration measured here,
  // so that a slow machine still sees kills before and after a save completes.
  const auto t0 = std::chrono::steady_clock::now();
  write_project(path, headway::test::crash_test_project(1));
  const auto save_us = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0).count();
  std::mt19937 rng(14);
  std::uniform_int_distribution<long> delay_us(0, std::max<long>(20000, 2 * static_cast<long>(save_us)));
  std::size_t saw_old = 0, saw_new = 0, with_temporary = 0;
  for (int round = 0; round < 100; ++round) {
    // Each round starts from the old version; the loop's first completed save replaces the file
    // (a new inode, as a rename does), and from then on it saves without pause.
    write_project(path, headway::test::crash_test_project(0));
    const ino_t before = inode(path);
    const pid_t pid = spawn_save_loop(path);
    ASSERT_GT(pid, 0);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (inode(path) == before && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
    ASSERT_NE(inode(path), before) << "the save loop saved nothing in 60 s";
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us(rng)));
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the save loop ended by itself: " << status;
    const std::string text = read_file(path);
    ASSERT_TRUE(text == old_text || text == new_text)
        << "round " << round << ": the file is neither version (" << text.size() << " bytes)";
    EXPECT_NO_THROW(read_project(path));
    (text == old_text ? saw_old : saw_new) += 1;
    // A killed save may leave its temporary beside the file; it is never the file itself.
    if (leftover_temporaries(dir.str()) > 0) ++with_temporary;
    for (const auto& e : std::filesystem::directory_iterator(dir.str())) {
      if (e.path() != std::filesystem::path(path)) std::filesystem::remove(e.path());
    }
  }
  // Both versions were seen: kills landed at every moment of the saves.
  EXPECT_GT(saw_old, 0u);
  EXPECT_GT(saw_new, 0u);
  std::printf("100 kills: old %zu, new %zu, a temporary left beside it %zu times\n", saw_old, saw_new, with_temporary);
}

TEST(CrashSafety, AFullDiskFailsTheSaveWithAMessageAndKeepsTheOldFile) {
  // A full disk, faked with a file size limit: writes past 64 KiB fail (EFBIG, as ENOSPC would).
  TempDir dir;
  const std::string path = dir.file("p.headway");
  Project small;
  small.recording_path = "walk.txt";
  write_project(path, small);
  const std::string before = read_file(path);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {  // the child saves under the limit and reports by its exit status
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{64 * 1024, 64 * 1024};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    try {
      write_project(path, headway::test::crash_test_project(1));
    } catch (const std::exception& e) {
      const std::string what = e.what();
      ::_exit(what.find(path) != std::string::npos && what.find("write failed") != std::string::npos ? 0 : 3);
    }
    ::_exit(4);  // the save claimed success
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "3: an unclear message, 4: no error at all";
  EXPECT_EQ(read_file(path), before);
  EXPECT_EQ(leftover_temporaries(dir.str()), 0u);
}

TEST(CrashSafety, AReadOnlyFolderFailsTheSaveWithAMessage) {
  TempDir dir;
  headway::test::ReadOnlyFolder folder(dir.file("locked"));
  const std::string path = folder.path() + "/p.headway";
  Project small;
  small.recording_path = "walk.txt";
  write_project(path, small);
  const std::string before = read_file(path);
  if (!folder.lock()) GTEST_SKIP() << "cannot make a read-only folder here";
  try {
    write_project(path, headway::test::crash_test_project(1));
    ADD_FAILURE() << "saved into a read-only folder";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cannot write"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_file(path), before);
}
