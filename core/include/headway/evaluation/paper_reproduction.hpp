// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Reproducing the paper's experiments (section 4) on simulated walks: Table 1 (heading error
// per corridor), Table 2 (position error on the SESSI walk), Tables 3–5 (STDE and RMSE per walker
// and area), the circle at a corner (Figure 14), and the growth of OHD's error with distance.
#include <string>

namespace headway {

struct ReproductionReport {
  std::string markdown;  ///< the tables with the paper's own figures beside ours
  bool khd_below_lhd = false, khd_below_ohd = false, ohd_error_grows = false;  ///< on the SESSI walk
};

/// Deterministic: the same build gives the same report, byte for byte.
ReproductionReport reproduce_paper();

}  // namespace headway
