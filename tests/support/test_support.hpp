// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Helpers shared by Headway's tests: the shared real recordings, temporary files, running the CLI.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>

namespace headway::test {

/// ../shared/data beside the checkout, or nullopt when it is missing.
inline std::optional<std::string> shared_data_dir() {
  const std::filesystem::path p(HEADWAY_SHARED_DATA_DIR);
  if (std::filesystem::exists(p / "README.md")) return std::filesystem::canonical(p).string();
  return std::nullopt;
}

inline bool running_in_ci() {
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

/// A unique, empty temporary folder removed at the end of the test.
class TempDir {
 public:
  // mkdtemp: unique across processes, so two checkouts' suites (or ctest -j) never share a folder
  // (std::rand() unseeded gave every process the same name, and one suite deleted the other's).
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string("headway-") + (info ? info->test_suite_name() : "t") + "-" +
                       (info ? info->name() : "x") + "-XXXXXX";
    for (char& c : name) {
      if (c == '/') c = '_';
    }
    std::string pattern = (std::filesystem::temp_directory_path() / name).string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed for " + pattern);
    path_ = pattern;
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string str() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

inline std::string write_file(const std::string& path, const std::string& content) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Runs a shell command; its exit status and its output (stdout and stderr).
struct CommandResult {
  int status = -1;
  std::string output;
};
inline CommandResult run_command(const std::string& command) {
  CommandResult r;
  std::FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

#ifdef HEADWAY_CLI_PATH
/// Runs headway-cli with the given arguments.
inline CommandResult run_cli(const std::string& args) { return run_command(std::string(HEADWAY_CLI_PATH) + " " + args); }
/// Runs headway-cli with no display at all: no DISPLAY, WAYLAND_DISPLAY or QT_QPA_PLATFORM.
inline CommandResult run_cli_without_display(const std::string& args) {
  return run_command("env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM " + std::string(HEADWAY_CLI_PATH) + " " + args);
}
#endif

}  // namespace headway::test

/// Skips the test in a user's clone without ../shared/data; fails under CI=true.
#define HEADWAY_REQUIRE_SHARED_DATA(var)                                                            \
  const auto var##_opt = ::headway::test::shared_data_dir();                                        \
  if (!var##_opt) {                                                                                 \
    if (::headway::test::running_in_ci()) FAIL() << "CI=true but shared data is missing at " HEADWAY_SHARED_DATA_DIR; \
    GTEST_SKIP() << "shared recordings not found at " HEADWAY_SHARED_DATA_DIR " (see docs/tests.md)"; \
  }                                                                                                 \
  const std::string var = *var##_opt
