// SPDX-License-Identifier: GPL-3.0-or-later
// A series reduced to what a line through it draws in each column of pixels (column_envelope.hpp).
#include "headway/widgets/column_envelope.hpp"

#include <algorithm>
#include <cmath>

namespace headway::widgets {

void ColumnEnvelope::add(double key_px, double value) {
  const std::size_t index = size_++;
  if (!std::isfinite(key_px) || !std::isfinite(value)) {  // a gap: the run ends, the gap is kept once
    flush();
    if (!gap_kept_) kept_.push_back(index);
    gap_kept_ = true;
    return;
  }
  const double column = std::floor(key_px);
  if (open_ && column != column_) flush();
  if (!open_) {
    open_ = true;
    column_ = column;
    first_ = lowest_ = highest_ = index;
    low_ = high_ = value;
    count_ = 0;
    few_.clear();
  }
  ++count_;
  last_ = index;
  if (few_.size() < 4) few_.push_back(index);
  if (value < low_) low_ = value, lowest_ = index;
  if (value > high_) high_ = value, highest_ = index;
}

void ColumnEnvelope::flush() {
  if (!open_) return;
  open_ = false;
  gap_kept_ = false;
  if (count_ <= 4) {
    kept_.insert(kept_.end(), few_.begin(), few_.end());
    return;
  }
  std::size_t four[] = {first_, lowest_, highest_, last_};
  std::sort(std::begin(four), std::end(four));
  for (std::size_t i = 0; i < 4; ++i) {
    if (i == 0 || four[i] != four[i - 1]) kept_.push_back(four[i]);
  }
}

void ColumnEnvelope::finish() { flush(); }

std::vector<std::size_t> column_envelope(const std::vector<double>& key_px, const std::vector<double>& value) {
  ColumnEnvelope e;
  for (std::size_t i = 0; i < key_px.size() && i < value.size(); ++i) e.add(key_px[i], value[i]);
  e.finish();
  return e.kept();
}

}  // namespace headway::widgets
