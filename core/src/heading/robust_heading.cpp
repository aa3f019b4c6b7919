// SPDX-License-Identifier: GPL-3.0-or-later
// RKHD's turn test; the filter itself is in heading_smoother.cpp.
#include "headway/heading/robust_heading.hpp"

#include <algorithm>
#include <cmath>

namespace headway {

std::vector<bool> robust_turning_steps(std::span<const double> s, const RobustHeadingOptions& o) {
  const auto n = static_cast<long>(s.size());
  std::vector<bool> turning(s.size(), false);
  bool in_turn = false;
  for (long i = 0; i < n; ++i) {
    double sum = 0.0;
    for (long k = std::max(0L, i - o.turn_window_steps); k <= std::min(n - 1, i + o.turn_window_steps); ++k) {
      sum += s[static_cast<std::size_t>(k)];
    }
    // A step inside the window of a turn turns only if it turns itself a little: the steps before
    // and after a sharp turn stay straight.
    const bool self = std::abs(s[static_cast<std::size_t>(i)]) > 0.25 * o.turn_off_deg;
    if (!in_turn && std::abs(sum) > o.turn_on_deg && self) in_turn = true;
    else if (in_turn && (std::abs(sum) < o.turn_off_deg || !self)) in_turn = false;
    turning[static_cast<std::size_t>(i)] = in_turn;
  }
  return turning;
}

}  // namespace headway
