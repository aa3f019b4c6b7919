// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Collects the samples of one sensor stream while a reader parses a file, and checks their clock:
// a small step back in time is a warning (the stream is sorted at the end), a larger one is an
// error naming the line; a jump forward of more than a minute is a warning naming the line (what
// the analysis does with the gap is the IMU grid's choice, imu_grid.hpp).
#include <algorithm>
#include <string>
#include <vector>

#include "headway/base/diagnostics.hpp"

namespace headway {

/// Backward time steps up to this are treated as harmless reordering.
inline constexpr double kBackwardToleranceS = 0.2;
/// Forward time steps over this are reported with their line.
inline constexpr double kForwardJumpReportedS = 60.0;

template <class Sample>
class SampleStream {
 public:
  SampleStream(std::string name, const std::string& file, DiagnosticSink& sink)
      : name_(std::move(name)), file_(file), sink_(sink) {}

  void add(const Sample& s, std::size_t line) {
    if (!samples_.empty() && s.t_s < last_t_s_) {
      const double back_s = last_t_s_ - s.t_s;
      if (back_s > kBackwardToleranceS) {
        throw InputError(file_, line,
                         name_ + " timestamp goes backwards by " + std::to_string(back_s) + " s (from " +
                             std::to_string(last_t_s_) + " to " + std::to_string(s.t_s) + ")");
      }
      sink_.warn(file_, line, name_ + " sample out of time order by " + std::to_string(back_s) + " s; reordered",
                 name_ + " samples out of time order");
      needs_sort_ = true;
    }
    if (!samples_.empty() && s.t_s - last_t_s_ > kForwardJumpReportedS) {
      sink_.warn(file_, line, name_ + " clock jumps forward by " + std::to_string(s.t_s - last_t_s_) + " s (from " +
                                  std::to_string(last_t_s_) + " to " + std::to_string(s.t_s) + ")",
                 name_ + " clock jumps");
    }
    last_t_s_ = std::max(last_t_s_, s.t_s);
    samples_.push_back(s);
  }

  std::vector<Sample> finish() {
    if (needs_sort_) {
      std::stable_sort(samples_.begin(), samples_.end(),
                       [](const Sample& a, const Sample& b) { return a.t_s < b.t_s; });
    }
    return std::move(samples_);
  }

  std::size_t size() const { return samples_.size(); }
  void reserve(std::size_t n) { samples_.reserve(n); }

 private:
  std::string name_;
  const std::string& file_;
  DiagnosticSink& sink_;
  std::vector<Sample> samples_;
  double last_t_s_ = -1e300;
  bool needs_sort_ = false;
};

}  // namespace headway
