// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Markers at the same place on the screen drawn once: of points given in order, the first in each
// square cell of side tolerance/√2 is kept, so every point dropped lies within the tolerance (half
// a pixel on the map) of one kept. A ten-hour log's reference points, passed at the same few
// places again and again, draw as the hour's. One point at a time at a constant cost; it can be cut
// back. Qt-free; the caller's units (pixels).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <unordered_set>
#include <vector>

namespace headway::widgets {

class DistinctMarks {
 public:
  /// A tolerance of 0 or less keeps every point.
  explicit DistinctMarks(double tolerance = 0.5);
  /// The next point (its index is size() before the call); whether it is kept. Non-finite points
  /// (gaps) are never kept: nothing is drawn for them.
  bool add(double x, double y);
  /// Forgets the points from `count` on.
  void rewind(std::size_t count);
  /// Forgets everything; a new tolerance.
  void clear(double tolerance);

  std::size_t size() const { return size_; }
  /// The indices of the points kept, in order.
  const std::vector<std::size_t>& kept() const { return kept_; }

 private:
  struct Cell {
    std::int64_t x = 0, y = 0;
    bool operator==(const Cell&) const = default;
  };
  struct CellHash {
    std::size_t operator()(const Cell& c) const;
  };
  double cell_ = 0.0;  // 0: every point kept
  std::size_t size_ = 0;
  std::vector<std::size_t> kept_;
  std::vector<std::optional<Cell>> kept_cells_;  // beside kept_: the cells to free when cut back
  std::unordered_set<Cell, CellHash> occupied_;
};

}  // namespace headway::widgets
