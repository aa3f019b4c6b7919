// SPDX-License-Identifier: GPL-3.0-or-later
// Writes a long IPIN log for the whole-command measurements (scripts/bench-long-run): the shared
// IPIN 2023 trial 22 repeated to the given length (bench/synthetic_logs.hpp, repeated_ipin_log).
// Usage: headway_make_long_log HOURS OUT
#include <cstdio>
#include <cstdlib>
#include <string>

#include "synthetic_logs.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: headway_make_long_log HOURS OUT\n");
    return 2;
  }
  const double hours = std::atof(argv[1]);
  const std::string trial = headway::bench::read_trial22(HEADWAY_SOURCE_DIR);
  if (trial.empty()) {
    std::fprintf(stderr, "%s/../shared/data/ipin2023-t3: trial 22 not found\n", HEADWAY_SOURCE_DIR);
    return 1;
  }
  const std::string log = headway::bench::repeated_ipin_log(trial, hours * 3600.0);
  std::FILE* f = std::fopen(argv[2], "wb");
  if (!f || std::fwrite(log.data(), 1, log.size(), f) != log.size() || std::fclose(f) != 0) {
    std::fprintf(stderr, "%s: cannot write\n", argv[2]);
    return 1;
  }
  std::printf("%s: %.1f h, %.1f MB\n", argv[2], hours, static_cast<double>(log.size()) / 1e6);
  return 0;
}
