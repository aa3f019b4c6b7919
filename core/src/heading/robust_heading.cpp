// SPDX-License-Identifier: GPL-3.0-or-later
// RKHD's turn test; the filter itself is in heading_smoother.cpp.
#include "headway/heading/robust_heading.hpp"

#include <algorithm>
#include <cmath>

#include "rkhd_forward.hpp"

namespace headway {

namespace rkhd {
bool turn_test(std::span<const double> s, std::size_t step, const RobustHeadingOptions& o, bool& in_turn) {
  const auto n = static_cast<long>(s.size());
  const auto i = static_cast<long>(step);
  double sum = 0.0;
  // Centred on the step offline; in real time (no smoother) the same number of steps up to it.
  const long w = o.turn_window_steps;
  const long lo = o.smoother ? i - w : i - 2 * w, hi = o.smoother ? i + w : i;
  for (long k = std::max(0L, lo); k <= std::min(n - 1, hi); ++k) sum += s[static_cast<std::size_t>(k)];
  // A step inside the window of a turn turns only if it turns itself a little: the steps before
  // and after a sharp turn stay straight.
  const bool self = std::abs(s[step]) > 0.25 * o.turn_off_deg;
  if (!in_turn && std::abs(sum) > o.turn_on_deg && self) in_turn = true;
  else if (in_turn && (std::abs(sum) < o.turn_off_deg || !self)) in_turn = false;
  return in_turn;
}
}  // namespace rkhd

std::vector<bool> robust_turning_steps(std::span<const double> s, const RobustHeadingOptions& o) {
  std::vector<bool> turning(s.size(), false);
  bool in_turn = false;
  for (std::size_t i = 0; i < s.size(); ++i) turning[i] = rkhd::turn_test(s, i, o, in_turn);
  return turning;
}

}  // namespace headway
