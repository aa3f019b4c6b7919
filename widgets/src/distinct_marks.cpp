// SPDX-License-Identifier: GPL-3.0-or-later
// Markers at the same place drawn once (distinct_marks.hpp).
#include "headway/widgets/distinct_marks.hpp"

#include <cmath>

namespace headway::widgets {

std::size_t DistinctMarks::CellHash::operator()(const Cell& c) const {
  const auto x = static_cast<std::uint64_t>(c.x), y = static_cast<std::uint64_t>(c.y);
  return static_cast<std::size_t>(x * 0x9E3779B97F4A7C15ull ^ (y + 0x632BE59BD9B4E019ull + (x << 6) + (x >> 2)));
}

DistinctMarks::DistinctMarks(double tolerance) { clear(tolerance); }

void DistinctMarks::clear(double tolerance) {
  cell_ = tolerance > 0.0 ? tolerance / std::sqrt(2.0) : 0.0;
  size_ = 0;
  kept_.clear();
  kept_cells_.clear();
  occupied_.clear();
}

bool DistinctMarks::add(double x, double y) {
  const std::size_t index = size_++;
  if (!std::isfinite(x) || !std::isfinite(y)) return false;
  std::optional<Cell> cell;
  if (cell_ > 0.0) {
    const double cx = std::floor(x / cell_), cy = std::floor(y / cell_);
    if (std::abs(cx) < 9e18 && std::abs(cy) < 9e18) {  // else beyond any screen: kept, in no cell
      cell = Cell{static_cast<std::int64_t>(cx), static_cast<std::int64_t>(cy)};
      if (!occupied_.insert(*cell).second) return false;
    }
  }
  kept_.push_back(index);
  kept_cells_.push_back(cell);
  return true;
}

void DistinctMarks::rewind(std::size_t count) {
  if (count >= size_) return;
  while (!kept_.empty() && kept_.back() >= count) {
    if (kept_cells_.back()) occupied_.erase(*kept_cells_.back());
    kept_.pop_back();
    kept_cells_.pop_back();
  }
  size_ = count;
}

}  // namespace headway::widgets
