// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/particle_replay.hpp"

namespace headway::widgets {

ParticleReplay::ParticleReplay() = default;
ParticleReplay::~ParticleReplay() = default;

void ParticleReplay::clear() {
  filter_.reset();
  checkpoints_.clear();
  walls_.reset();
  length_m_.clear();
  heading_deg_.clear();
  alternative_deg_.clear();
  integrated_.clear();
  info_ = {};
  advanced_ = 0;
}

void ParticleReplay::reset(const Analysis& a) {
  clear();
  if (!a.has(Method::mpf) || !a.walls || !a.map_matching) return;
  Analysis::MpfInputs in = a.mpf_inputs();
  if (in.length_m.empty()) return;
  length_m_ = std::move(in.length_m);
  heading_deg_ = std::move(in.heading_deg);
  alternative_deg_ = std::move(in.alternative_heading_deg);
  integrated_ = std::move(in.integrated);
  start_x_m_ = a.pdr().start_x_m;
  start_y_m_ = a.pdr().start_y_m;
  options_ = a.mpf_filter_options();  // as core's run_mpf runs it
  options_.smoother = false;  // the lineages are not drawn; the smoother only records them
  walls_ = a.walls;
}

const MapMatchingFilter* ParticleReplay::seek(std::size_t step) {
  if (empty() || step >= length_m_.size()) return nullptr;
  const std::size_t target = step + 1;  // steps done
  if (filter_ && filter_->step_index() == target) return filter_.get();
  if (!filter_ || filter_->step_index() > target) {
    // Back (or the first call): from the last checkpoint with fewer steps done.
    if (checkpoints_.empty()) {
      checkpoints_.push_back(std::make_unique<MapMatchingFilter>(*walls_, length_m_, heading_deg_, integrated_,
                                                                 start_x_m_, start_y_m_, options_, alternative_deg_));
    }
    const std::size_t k = std::min((target - 1) / kCheckpointEvery, checkpoints_.size() - 1);
    filter_ = std::make_unique<MapMatchingFilter>(*checkpoints_[k]);
  }
  while (filter_->step_index() < target) {
    info_ = filter_->advance();
    ++advanced_;
    const std::size_t done = filter_->step_index();
    if (done % kCheckpointEvery == 0 && done / kCheckpointEvery == checkpoints_.size()) {
      checkpoints_.push_back(std::make_unique<MapMatchingFilter>(*filter_));
    }
  }
  return filter_.get();
}

}  // namespace headway::widgets
