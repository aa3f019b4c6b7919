// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// MPF, Headway's map-matched particle filter (a sixth method, after the paper's four and RKHD).
// Each particle is a walker hypothesis: a position, a heading offset (what the heading source gets
// wrong slowly: the map's north against the compass's, a residual bias) and a step-length scale
// (what the step-length model's K gets wrong for this walker); with an alternative heading given,
// a share of the particles walk it instead of the source's (where the source's correction is wrong,
// the walls keep those). Per step every live particle moves by the step's
// length × its scale × (1 + length noise), along the step's heading + its offset + the gait jitter;
// its offset drifts by a small random walk (its scale too, with length_scale_drift; 0 by default).
// A particle whose step touches or crosses a wall dies (weight 0). When the effective sample size
// (1 / Σw², weights normalised) falls below half of the particles, the live ones are resampled
// systematically. The step's estimate is the weighted
// mean of the live particles, or, when they form separate clusters (occupied cells of a grid,
// connected through their 8 neighbours), the weighted mean of the heaviest cluster.
// When every particle dies, the cloud is drawn again around the previous step's survivors (a spread
// that doubles at each of three attempts, never across a wall) and the step tried with the noise
// widened (×2, ×4, ×8); after a few such recoveries in a run, or with recovery_spread_m 0, only the
// widening; when that fails too, the survivors move ignoring the walls (the plan lacks a door, or
// the walk left it) and the result says so.
// Offline (options.smoother, the default), each step's positions and parent slots are kept, and the
// result's track is, at each step, the weighted mean of the positions there of the final heaviest
// cluster's ancestors (the posterior mean given the whole walk; options.smoother_mean), or the one
// lineage of the final particle nearest the estimate, a hypothesis whose every step passed the wall
// test. The forward estimate is kept beside it.
// How it works and its figures: docs/map_matching.md; why each default: docs/decisions.md.
#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "headway/base/diagnostics.hpp"
#include "headway/mapmatching/seeded_random.hpp"
#include "headway/mapmatching/wall_index.hpp"

namespace headway {

struct MapMatchingOptions {
  std::size_t particle_count = 1000;
  std::uint64_t seed = 1;
  double start_sd_m = 0.5;             ///< spread of the start: the first truth mark's own uncertainty
  double heading_jitter_sd_deg = 3.0;  ///< per-step heading noise (not carried over); the pipeline sets
                                       ///< RKHD's estimate of the walk's gait jitter here
  double heading_offset_sd_deg = 5.0;  ///< prior sd of a particle's heading offset: what is left of the heading
                                       ///< source's error after its own compass correction (RKHD's; 10° is an
                                       ///< uncorrected compass's, and lets wrong turns survive)
  double heading_drift_sd_deg = 0.5;   ///< random walk of the offset per step (RKHD's gyro noise per step)
  /// Prior sd of a particle's step-length scale. Small (±3 % at the 3 sd bound): the walls bound the
  /// along-track position only at a corridor's end or mouth, and there from one side (an end cap cuts
  /// the cloud's front, a mouth its back), so a scale free to vary is selected by one-sided cuts and
  /// the track comes out short or long where the walker went to the end (sd 0.05: 5dd3791a 2.46 m,
  /// with 0.01 1.0). The step-length model's K, cross-validated across walkers, knows this walker's
  /// stride better than the walls of a one-to-three-minute walk do. Leave-one-group-out over
  /// {0, 0.01, 0.025, 0.05, 0.075} × drift {0, 0.005}: every fold 0.01 and 0 (docs/decisions.md);
  /// the walkers' own spread, sd 0.056 measured on the straight legs, is the error
  /// of the step model the walls cannot estimate without that bias.
  double length_scale_sd = 0.01;
  /// Centre of the scale's prior: 1, the step-length model as it is (its K is cross-validated
  /// across walkers). A wide prior (sd 0.1) lets the walls select short strides, which a centre of 1.1
  /// would offset; with the scale held nearly fixed there is nothing to offset (docs/decisions.md).
  double length_scale_mean = 1.0;
  double length_scale_drift = 0.0;     ///< random walk of the scale per step (0: a walker's scale is one number)
  double scale_limit_sd = 3.0;         ///< the scale stays within length_scale_mean ± this × length_scale_sd (0: only [0.3, 2])
  double length_jitter = 0.05;         ///< per-step length noise, a fraction of the step (stride variability)
  double cluster_cell_m = 2.0;         ///< grid cell for the clusters: under the depth of the shops
                                       ///< that separate parallel corridors
  double resample_below = 0.5;         ///< resample when ESS < this × particle count
  /// With an alternative heading given (MpfOptions::alternative_source, the raw compass by default):
  /// the share of the particles that walk it instead of the heading source's, each for the whole
  /// walk. The source's correction can be wrong where the compass's error differs from where it was
  /// learned (RKHD fails so on 3 of the 30 benchmark walks); the walls then choose which survives.
  /// 0: every particle walks the source.
  double alternative_share = 0.1;
  /// Offline smoothing: the result's track is the ancestry of the final particles (each step's
  /// positions and parents kept, float; the settled past is pruned to one path as lineages coalesce),
  /// a path whose every step passed the wall test. Off: the forward (filtered) estimate, as in real time.
  bool smoother = true;
  /// With the smoother: the weight-averaged lineages of the final heaviest cluster, the posterior
  /// mean of each step's position (false: the one lineage of the final particle nearest the estimate,
  /// a single sample of the posterior: it never crosses a wall but carries that particle's noise).
  bool smoother_mean = true;
  /// When every particle dies: the cloud is drawn again around the previous step's survivors, a
  /// position spread of this × 2^(k−1) at attempt k (never across a wall) and the offsets spread by
  /// recovery_offset_sd_deg × 2^(k−1), before the step is tried with the noise widened ×2^k. 0: only widen.
  double recovery_spread_m = 1.0;
  double recovery_offset_sd_deg = 0.0;  ///< 0: the offsets are kept (spreading them lets a cloud slide along a wall)
  int recovery_patience = 3;           ///< recoveries in a run (< 10 steps apart) re-seeded before a wall is taken
                                       ///< for a missing door (then only widening, then ignoring the walls)
  bool operator==(const MapMatchingOptions&) const = default;
};

/// The track a run reports, by name: "mean" (smoother and smoother_mean, the default), "lineage"
/// (the smoother's one lineage) or "filtered" (no smoother: the forward estimate, as in real time).
const char* track_name(const MapMatchingOptions& o);
/// Sets smoother and smoother_mean from a track name; false, the options untouched, for any other name.
bool set_track(MapMatchingOptions& o, std::string_view name);

struct Particle {
  double x_m = 0.0, y_m = 0.0;
  double offset_deg = 0.0;  ///< added to the step's heading
  double scale = 1.0;       ///< multiplies the step's length
  double weight = 0.0;      ///< 0 for a dead particle
  std::uint8_t source = 0;  ///< 0: walks the heading source's heading; 1: the alternative's
};

/// What happened at one step, for the teaching mode and the warnings.
struct MapMatchingStepInfo {
  std::uint32_t alive_before = 0;  ///< live particles entering the step
  std::uint32_t died = 0;          ///< of those, killed by a wall at this step (the first attempt)
  std::uint32_t alive_after = 0;   ///< live after the step, before resampling
  double ess = 0.0;                ///< effective sample size after the step, before resampling
  bool resampled = false;
  int recovery = 0;                ///< 0: no; 1–3: every particle died, attempt k (re-seeding, widening ×2^k) saved it;
                                   ///< 4: every attempt died, the survivors moved ignoring the walls
  std::uint32_t clusters = 1;      ///< separate clusters of the live particles
  double spread_m = 0.0;           ///< weighted sd of the live particles' distance to the estimate
  double alternative_weight = 0.0; ///< the live particles' weight share that walks the alternative heading
};

struct MapMatchingResult {
  std::vector<double> x_m, y_m;      ///< the estimate after each step (the start for steps not integrated):
                                     ///< smoothed when options.smoother, else the forward estimate
  std::vector<double> filtered_x_m, filtered_y_m;  ///< the forward (real-time) estimate after each step
  std::vector<double> heading_deg;   ///< weighted circular mean of the live particles' step headings, [0, 360)
  std::vector<MapMatchingStepInfo> steps;
  std::size_t recovered_steps = 0;   ///< steps where every particle died and widening saved the cloud
  std::size_t walls_ignored_steps = 0;  ///< steps where nothing could be saved: moved ignoring the walls
  std::vector<Diagnostic> warnings;
};

/// The filter one step at a time (the teaching mode replays it to the cursor's step).
class MapMatchingFilter {
 public:
  /// `length_m`, `heading_deg` (plan frame) and `integrated` per step; the walls must outlive the filter.
  /// `alternative_heading_deg`, empty or one per step: the heading options.alternative_share of the
  /// particles walk instead.
  MapMatchingFilter(const WallIndex& walls, std::span<const double> length_m, std::span<const double> heading_deg,
                    std::vector<bool> integrated, double start_x_m, double start_y_m,
                    const MapMatchingOptions& options, std::span<const double> alternative_heading_deg = {});
  /// A filter whose steps come one at a time (a live walk): add_step() then advance(). With
  /// `with_alternative`, every step brings the alternative heading too.
  MapMatchingFilter(const WallIndex& walls, double start_x_m, double start_y_m, const MapMatchingOptions& options,
                    bool with_alternative);
  /// Appends a step's inputs (the alternative heading ignored without one).
  void add_step(double length_m, double heading_deg, bool integrated, double alternative_heading_deg = 0.0);
  std::size_t step_index() const { return next_; }  ///< the step advance() will do next
  bool done() const { return next_ >= length_m_.size(); }
  /// One step: move, kill, recover, estimate, resample. Returns what happened.
  MapMatchingStepInfo advance();
  const std::vector<Particle>& particles() const { return particles_; }
  /// The particles as they were before the last step's move (positions the moves started from).
  const std::vector<Particle>& previous_particles() const { return before_; }
  /// The last step's killed particles: where each was heading when it hit a wall (start and end).
  const std::vector<std::array<double, 4>>& killed_moves() const { return killed_; }
  double estimate_x_m() const { return est_x_; }
  double estimate_y_m() const { return est_y_; }
  double estimate_heading_deg() const { return est_heading_; }
  /// The ancestry of the current particles, one position per step done (the start for steps not
  /// integrated): the lineage of the live particle nearest the estimate, or with options.smoother_mean
  /// the weighted mean of the lineages of the estimate's cluster. Empty unless options.smoother.
  void smoothed_track(std::vector<double>& x_m, std::vector<double>& y_m) const;

 private:
  std::uint32_t move_all(double widen, bool ignore_walls, bool from_anchor = false);
  void reseed(double spread_m, double offset_sd_deg);
  void estimate(MapMatchingStepInfo& info);
  void resample();
  void record();
  bool prune();  ///< settles the steps before the live lineages' last common ancestor; false when none

  struct History {  ///< one step: every slot's position after it and its parent slot in the step before
    std::vector<float> x, y;
    std::vector<std::uint32_t> parent;
  };

  const WallIndex& walls_;
  void start();  ///< checks the options, draws the cloud
  std::vector<double> length_m_, heading_deg_, alternative_deg_;
  std::vector<bool> integrated_;
  double start_x_ = 0.0, start_y_ = 0.0;
  MapMatchingOptions o_;
  SeededRandom rng_;
  bool with_alternative_ = false;  ///< a share of the particles walks the alternative heading
  std::vector<Particle> particles_, before_, scratch_, survivors_;
  std::vector<double> step_heading_;
  std::vector<std::array<double, 4>> killed_, moves_, near_;
  std::vector<int> cell_label_;
  std::vector<std::uint32_t> parent_, scratch_parent_;  ///< this step's parent slot of each slot
  std::vector<std::array<double, 2>> anchor_;   ///< after a re-seed: the survivor each was drawn around
  std::vector<char> in_estimate_, scratch_flag_;             ///< live and in the estimate's cluster
  std::deque<History> hist_;                    ///< steps [settled_x_.size(), next_)
  std::vector<History> spare_;
  std::vector<double> settled_x_, settled_y_;   ///< steps whose lineages all coalesced: one path
  std::size_t next_ = 0;
  double est_x_ = 0.0, est_y_ = 0.0, est_heading_ = 0.0;
  double min_scale_ = 0.3, max_scale_ = 2.0;
  int all_died_run_ = 0;  ///< recoveries with fewer than 10 steps between them
  int quiet_steps_ = 0;   ///< steps since the last recovery
  std::size_t next_prune_ = 128;  ///< history length at which prune() is tried next
};

/// The whole walk. A plan without walls gives an empty result and a warning (never throws for that);
/// throws std::invalid_argument when the per-step inputs differ in length or the options are not usable.
MapMatchingResult run_map_matching(const WallIndex& walls, std::span<const double> length_m,
                                   std::span<const double> heading_deg, const std::vector<bool>& integrated,
                                   double start_x_m, double start_y_m, const MapMatchingOptions& options = {},
                                   std::span<const double> alternative_heading_deg = {});

}  // namespace headway
