// SPDX-License-Identifier: GPL-3.0-or-later
// Test helper for the crash test (tests/core/test_crash_safety.cpp): saves a project to PATH over
// and over, alternating two versions (the new one first), until it is killed.
// Usage: headway_save_loop PATH
#include <cstdio>
#include <string>

#include "headway/pipeline/project.hpp"
#include "save_loop_projects.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: headway_save_loop PATH\n");
    return 2;
  }
  const headway::Project versions[2] = {headway::test::crash_test_project(0), headway::test::crash_test_project(1)};
  for (unsigned long k = 1;; ++k) headway::write_project(argv[1], versions[k % 2]);
}
