// SPDX-License-Identifier: GPL-3.0-or-later
// headway-cli simulate --scenario NAME --out DIR [--seed N]: a simulated walk with known truth.
#include <cmath>
#include <filesystem>
#include <iostream>

#include "arguments.hpp"
#include "commands.hpp"
#include "headway/io/file_output.hpp"
#include "headway/simulation/simulator.hpp"

namespace headway::cli {

int command_simulate(const std::vector<std::string>& args) {
  const Arguments a(args, {"scenario", "out", "seed", "rate-hz"}, {"help", "list"});
  std::string names;
  for (const auto& n : paper_scenario_names()) names += (names.empty() ? "" : ", ") + n;
  const std::string usage = "usage: headway-cli simulate --scenario NAME --out DIR [--seed N] [--rate-hz HZ] | --list\n  scenarios: " + names + "\n";
  if (a.has("help")) {
    std::cout << usage;
    return 0;
  }
  if (a.has("list")) {
    for (const auto& n : paper_scenario_names()) std::cout << n << '\n';
    return 0;
  }
  const auto name = a.get("scenario");
  const auto out = a.get("out");
  if (!name || !out) throw UsageError("simulate needs --scenario and --out\n" + usage);
  SimScenario s;
  try {
    s = scenario_by_name(*name);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string(e.what()) + "\n" + usage);
  }
  if (auto seed = a.number("seed")) {
    if (*seed < 0 || *seed != std::floor(*seed)) throw UsageError("--seed must be a whole number >= 0");
    s.seed = static_cast<std::uint64_t>(*seed);
  }
  if (auto rate = a.number("rate-hz")) {
    if (*rate < 10 || *rate > 1000) throw UsageError("--rate-hz must be in [10, 1000]");
    s.rate_hz = *rate;
  }
  const SimResult r = simulate_walk(s);
  std::filesystem::create_directories(*out);
  write_file_atomically(*out + "/walk.txt", r.ipin_log);
  write_plan(*out + "/plan.json", r.plan);
  write_file_atomically(*out + "/truth.csv", r.truth_csv);
  std::cerr << "scenario " << *name << ": " << r.steps << " steps, " << r.reference_points.size()
            << " reference points -> " << *out << '\n';
  return 0;
}

}  // namespace headway::cli
