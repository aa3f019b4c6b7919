// SPDX-License-Identifier: GPL-3.0-or-later
// headway-cli reproduce --out FILE.md: the paper's Tables 1–5 on the simulated scenarios.
#include <filesystem>
#include <iostream>

#include "arguments.hpp"
#include "commands.hpp"
#include "headway/io/file_output.hpp"
#include "headway/evaluation/paper_reproduction.hpp"

namespace headway::cli {

int command_reproduce(const std::vector<std::string>& args) {
  const Arguments a(args, {"out"}, {"help"});
  constexpr const char* usage = "usage: headway-cli reproduce --out FILE.md\n";
  if (a.has("help")) {
    std::cout << usage;
    return 0;
  }
  const auto out = a.get("out");
  if (!out) throw UsageError(std::string("reproduce needs --out FILE.md\n") + usage);
  const ReproductionReport r = reproduce_paper();
  const auto parent = std::filesystem::path(*out).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  write_file_atomically(*out, r.markdown);
  std::cerr << "KHD below LHD: " << (r.khd_below_lhd ? "yes" : "no") << ", below OHD: " << (r.khd_below_ohd ? "yes" : "no")
            << ", OHD error grows with distance: " << (r.ohd_error_grows ? "yes" : "no") << " -> " << *out << '\n';
  return 0;
}

}  // namespace headway::cli
