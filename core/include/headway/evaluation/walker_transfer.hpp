// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Step length calibrated on another walk: a walker's K fitted on the walks of
// the same walker and phone that are NOT in the walk's own group (another route or floor), then
// applied to it, so the figure is never in-sample.
//
// The fit uses only the truth legs the walker walked straight: between two truth points the
// truth is a straight segment, but a walker who turned on the spot, stood, or went out and back
// (IPIN trials 51 and 52 walk 3.5 m between marks in 28 s) walked more than it. A leg counts when
// its gyro-carried track (each step along the gyro's integrated yaw) is nearly straight (its chord
// at least `min_straightness` of its path) and its truth segment is at least `min_leg_m` long.
#include <optional>
#include <string>
#include <vector>

#include "headway/evaluation/walk_manifest.hpp"
#include "headway/io/recording.hpp"
#include "headway/pdr/pdr.hpp"

namespace headway {

struct StraightLegFit {
  double step_k = 0.0;                 ///< K that makes the straight legs' PDR length the truth's
  std::size_t legs = 0;                ///< straight legs used
  double truth_m = 0.0, pdr_m = 0.0;   ///< their summed lengths
};

struct StraightLegOptions {
  double min_straightness = 0.95;  ///< chord / path of the gyro-carried track over the leg
  double min_leg_m = 2.0;          ///< shortest truth segment used, m
  double min_total_m = 10.0;       ///< no fit below this much straight truth, m
};

/// The fit of one walk, analysed with Weinberg's `k_used`; empty without enough straight legs.
std::optional<StraightLegFit> fit_step_k_on_straight_legs(const Recording& rec, const PdrResult& pdr, double k_used,
                                                          const StraightLegOptions& options = {});

struct TransferredStepK {
  std::optional<double> step_k;  ///< the median of the other walks' fits; empty where none has one
  std::size_t from_walks = 0;    ///< how many walks it came from
};

/// For every walk, the median fitted K of the walks with the same `walker_column` value and a
/// different `group_column` value (columns as fold_of reads them: dataset, group, or any manifest column).
std::vector<TransferredStepK> step_k_from_other_walks(const std::vector<WalkEntry>& walks,
                                                      const std::vector<std::optional<StraightLegFit>>& fits,
                                                      const std::string& walker_column, const std::string& group_column);

}  // namespace headway
