// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A series over a sorted key (a heading over the steps) reduced to what a line through all of its
// points draws in each column of pixels: in a column, such a line covers every value between the
// lowest and the highest of the points that fall in it, enters at the first and leaves from the
// last. So the first, the lowest, the highest and the last (in their order) draw the same column,
// and a ten-hour series draws as a few points a column however many steps share one. A column
// with four points or fewer keeps them all: zoomed in, every point is drawn. Gaps (non-finite
// values: where a heading folds back into its band) cut the line, so each run between gaps is
// reduced on its own and one gap point is kept between runs. Qt-free; keys in the caller's column
// units (device pixels), values in any unit.
#include <cstddef>
#include <vector>

namespace headway::widgets {

class ColumnEnvelope {
 public:
  /// The series' next point (its index is size() before the call); keys must not decrease.
  void add(double key_px, double value);
  /// The indices kept, in order, once finish() is called (or after each add: those settled).
  const std::vector<std::size_t>& kept() const { return kept_; }
  /// Settles the last column.
  void finish();
  std::size_t size() const { return size_; }

 private:
  void flush();

  std::size_t size_ = 0;
  std::vector<std::size_t> kept_;
  // The column being read, within one run: its index and extreme points.
  bool open_ = false;
  double column_ = 0.0;
  std::size_t first_ = 0, last_ = 0, lowest_ = 0, highest_ = 0, count_ = 0;
  double low_ = 0.0, high_ = 0.0;
  std::vector<std::size_t> few_;  // the column's points while there are no more than four
  bool gap_kept_ = true;  // the last thing kept is a gap (or nothing yet): a second is not needed
};

/// The indices a whole series keeps (keys in pixels, sorted).
std::vector<std::size_t> column_envelope(const std::vector<double>& key_px, const std::vector<double>& value);

}  // namespace headway::widgets
