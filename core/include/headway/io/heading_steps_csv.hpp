// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The per-step table `headway-cli headings` reads: a raw heading and the accumulated z-gyro of
// each step, and optionally its length (columns found by name, as in every Headway CSV).
#include <string>
#include <string_view>
#include <vector>

#include "headway/base/diagnostics.hpp"

namespace headway {

struct HeadingStepsTable {
  std::vector<double> heading_deg;     ///< column heading_deg (or heading_raw_deg)
  std::vector<double> gyro_z_sum_deg;  ///< column gyro_z_sum_deg
  std::vector<double> length_m;        ///< column length_m; empty when the file has none
  bool has_length = false;
  std::vector<Diagnostic> warnings;
};

/// Reads the table from `text` (named `path` in messages). Throws InputError when a required
/// column is missing, a number is bad, or there is no step at all.
HeadingStepsTable read_heading_steps_csv(std::string_view text, const std::string& path);

}  // namespace headway
