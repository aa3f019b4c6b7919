// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A live walk's analysis, step by step as the samples come: the PDR chain in real time (CausalPdr),
// then at every new step every heading method in its real-time form (OHD, GHD, LHD, KHD's filter,
// RKHD without the smoother, MPF's filtered track) advanced by that step alone. What it gives after
// a step is what the recorded analysis (analyse) gives at that step with real_time_parameters() on
// the same samples; when the walk stops, the recorded analysis of the saved recording gives the
// smoothed results.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "headway/heading/heading_methods.hpp"
#include "headway/heading/robust_heading.hpp"
#include "headway/live/causal_pdr.hpp"
#include "headway/live/live_samples.hpp"
#include "headway/mapmatching/particle_filter.hpp"
#include "headway/pipeline/analysis.hpp"

namespace headway {

struct MpfWalls;

/// `p` with the options a live walk is analysed with: pdr.real_time on, rkhd.smoother off, MPF's
/// track the filtered one and its heading noise its own (mpf.jitter_from_data off: RKHD's estimate
/// is the whole walk's).
Parameters real_time_parameters(Parameters p);
bool is_real_time(const Parameters& p);

/// A live sample as the recorded readers read it back from the live recording's CSV: the
/// orientation's quaternion as its yaw (orientation_from_quaternion).
OrientationSample orientation_sample(const LiveSample& s);

class LiveAnalysis {
 public:
  /// `options` are made real-time (real_time_parameters). Directions from the walk itself are not
  /// available live (a warning says so); a plan's walls are read here. Throws std::invalid_argument
  /// for unusable options.
  LiveAnalysis(AnalysisOptions options, std::string source);
  ~LiveAnalysis();
  LiveAnalysis(const LiveAnalysis&) = delete;
  LiveAnalysis& operator=(const LiveAnalysis&) = delete;

  /// Samples a live recording accepted (LiveRecording::add's `accepted`), in each sensor's order.
  void add(const SampleChunk& chunk);
  /// Runs the chain and the methods as far as the samples allow (to the end with `final`); returns
  /// the number of new steps. Throws InputError where the recorded analysis would refuse the walk.
  std::size_t advance(bool final = false);

  const AnalysisOptions& options() const { return o_; }
  const PdrResult& pdr() const { return pdr_.result(); }
  const CausalPdr& chain() const { return pdr_; }
  std::size_t steps() const { return pdr().steps.size(); }
  const std::vector<double>& directions_deg() const { return directions_; }
  /// Whether the method runs (every method needs corridors, MPF walls as well).
  bool has(Method m) const;
  const std::vector<double>& heading_deg(Method m) const;
  const Track& track(Method m) const;
  const Track& raw_track() const { return raw_; }
  /// The paper's methods so far: segments, KHD's filter trace (its covariance at each update).
  const HeadingMethodsResult* paper_methods() const { return paper_ ? &paper_->result() : nullptr; }
  /// RKHD at every step so far: its state and covariance.
  const std::vector<RobustHeadingStep>& rkhd_steps() const { return rkhd_steps_; }
  /// MPF's filter (its particles now), null where MPF does not run; its steps so far.
  const MapMatchingFilter* mpf_filter() const { return mpf_.get(); }
  const std::vector<MapMatchingStepInfo>& mpf_steps() const { return mpf_info_; }
  const std::shared_ptr<const MpfWalls>& mpf_walls() const { return walls_; }
  const std::string& mpf_why_not() const { return mpf_why_not_; }
  std::vector<Diagnostic> warnings() const;

  /// The walk so far as an Analysis (what the windows draw): the recording's samples are not kept,
  /// the methods' results and details are; no truth, so no errors.
  Analysis snapshot() const;

 private:
  void start_methods();
  void start_mpf();
  void method_step(std::size_t i);

  AnalysisOptions o_;
  std::string source_;
  CausalPdr pdr_;
  std::vector<double> directions_;
  bool methods_started_ = false;
  std::unique_ptr<HeadingMethodsRun> paper_;
  std::unique_ptr<RobustHeadingFilter> rkhd_;
  std::vector<RobustHeadingStep> rkhd_steps_;
  std::shared_ptr<const MpfWalls> walls_;
  std::unique_ptr<MapMatchingFilter> mpf_;
  std::vector<MapMatchingStepInfo> mpf_info_;
  std::vector<double> mpf_raw_heading_deg_;  ///< the particles' mean step heading (MapMatchingResult::heading_deg)
  double mpf_x0_ = 0.0, mpf_y0_ = 0.0, mpf_last_x_ = 0.0, mpf_last_y_ = 0.0;
  std::string mpf_why_not_;
  std::vector<double> rkhd_heading_, mpf_heading_;
  Track raw_, tracks_[kMethodCount];
  std::vector<Diagnostic> warnings_;
};

}  // namespace headway
