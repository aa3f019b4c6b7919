// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// MPF's particle cloud at a step, for the teaching mode: the analysis's own filter run again, with
// its own inputs, walls, start and options, up to the step asked for. Going forward advances the
// filter kept from the last call (one step per playback frame); going back resumes from the nearest
// checkpoint (a copy of the filter every kCheckpointEvery steps) instead of from the start.
// No Qt: it only drives core's MapMatchingFilter.
#include <cstddef>
#include <memory>
#include <vector>

#include "headway/pipeline/analysis.hpp"

namespace headway::widgets {

class ParticleReplay {
 public:
  static constexpr std::size_t kCheckpointEvery = 128;

  ParticleReplay();
  ~ParticleReplay();
  /// The analysis's MPF, copied (its inputs) and shared (its walls); empty when MPF did not run.
  void reset(const Analysis& a);
  void clear();
  bool empty() const { return !walls_; }
  std::size_t step_count() const { return length_m_.size(); }
  /// The options the replay runs with: the analysis's, its heading jitter from RKHD's estimate when
  /// MPF took it from the data (as the pipeline does), the smoother off (it draws no random numbers).
  const MapMatchingOptions& options() const { return options_; }
  /// The filter just after step `step` (0-based); nullptr when empty or the step is not one.
  const MapMatchingFilter* seek(std::size_t step);
  /// What the last step done by seek() did (deaths, ESS, resampling, recovery).
  const MapMatchingStepInfo& step_info() const { return info_; }
  /// Steps advanced since reset(), for measuring what a seek costs.
  std::size_t steps_advanced() const { return advanced_; }

 private:
  std::shared_ptr<const WallIndex> walls_;
  std::vector<double> length_m_, heading_deg_, alternative_deg_;  // the filter holds spans of these
  std::vector<bool> integrated_;
  double start_x_m_ = 0.0, start_y_m_ = 0.0;
  MapMatchingOptions options_;
  std::unique_ptr<MapMatchingFilter> filter_;
  std::vector<std::unique_ptr<MapMatchingFilter>> checkpoints_;  // [i]: i × kCheckpointEvery steps done
  MapMatchingStepInfo info_;
  std::size_t advanced_ = 0;
};

}  // namespace headway::widgets
