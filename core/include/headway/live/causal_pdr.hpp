// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The PDR chain in real time: samples in, each sensor's in its time order, steps out as soon as the
// signal confirms them. It runs run_pdr's stages (the IMU grid, the gravity window, the heading, the
// FIR low-pass, the step detector, the step length and the stride rules) sample by sample, each as
// soon as the samples it needs have come (the grid sample once every stream has passed it, the
// gravity average half its window later, the low-pass half its length later), so that, the walk
// ended, its steps and signals are run_pdr's with PdrOptions::real_time on the same samples.
// Differences a live stream cannot avoid, said in warnings(): the sensors are those that have
// started when the accelerometer has given kRealTimeRateSamples samples (a sensor starting later
// is left out), and a clock gap beyond pdr.longest_gap_s is bridged rather than cut.
#include <cstddef>
#include <string>
#include <vector>

#include "headway/base/diagnostics.hpp"
#include "headway/pdr/pdr.hpp"
#include "headway/pdr/step_detection.hpp"

namespace headway {

class CausalPdr {
 public:
  /// `options.real_time` must be on (std::invalid_argument otherwise); `up_azimuth_deg` turns the
  /// headings into a plan's frame (move_to_plan_frame); `source` names the stream in messages.
  CausalPdr(const PdrOptions& options, double up_azimuth_deg, std::string source);

  /// A sample; each sensor's must come in its time order (a live recording's accepted samples).
  void add_accel(const Vec3Sample& s) { accel_.push_back(s); }
  void add_gyro(const Vec3Sample& s) { gyro_.push_back(s); }
  void add_mag(const Vec3Sample& s) { mag_.push_back(s); }
  void add_orientation(const OrientationSample& s) { orientation_.push_back(s); }

  /// Runs the chain as far as the samples so far allow; with `final` (the walk has ended) to the
  /// end, as run_pdr does at the recording's end. Returns how many steps it added to result().steps.
  /// Throws InputError where run_pdr would (a rate under 10 Hz, the heading source's sensor missing).
  std::size_t advance(bool final = false);

  /// The steps and signals so far (the heading in the plan's frame).
  const PdrResult& result() const { return r_; }
  bool started() const { return started_; }
  bool finished() const { return finished_; }
  /// The grid's time reached, s (the last sample the signals hold).
  double reached_t_s() const { return r_.series.t_s.empty() ? 0.0 : r_.series.t_s.back(); }
  std::vector<Diagnostic> warnings() const;

 private:
  bool start();
  void grid_sample(std::size_t i);
  void attitude_sample(std::size_t k, std::size_t n);
  void trim();

  PdrOptions o_;
  double up_deg_;
  std::string source_;
  std::vector<Vec3Sample> accel_, gyro_, mag_;
  std::vector<OrientationSample> orientation_;
  std::size_t j_acc_ = 0, j_gyro_ = 0, j_mag_ = 0, j_ori_ = 0;  ///< interpolation cursors
  bool started_ = false, finished_ = false, use_mag_ = false, use_orientation_ = false;
  bool late_mag_said_ = false, late_orientation_said_ = false;
  double t0_s_ = 0.0;
  std::size_t grid_n_ = 0;  ///< grid samples made
  std::vector<double> ax_, ay_, az_, wx_, wy_, wz_, mx_, my_, mz_;  ///< the grid's raw streams
  std::vector<double> prefix_x_, prefix_y_, prefix_z_;              ///< their prefix sums, for gravity
  std::size_t gravity_window_ = 1;
  std::vector<double> t_;            ///< the grid's times
  std::size_t attitude_n_ = 0;       ///< samples with their attitude, heading and yaw
  std::vector<double> acc_dynamic_, yaw_rate_;
  std::vector<double> heading_;      ///< the raw heading before the plan's frame
  double fused_previous_deg_ = 0.0;  ///< eq. 6's last value, before the declination
  std::vector<double> yaw_cum_;
  std::vector<double> taps_;
  std::size_t filtered_n_ = 0;
  StepFinder finder_{100.0, {}};
  std::vector<DetectedStep> detected_;
  CausalStrideRules rules_;
  PdrResult r_;
  DiagnosticSink sink_;
};

}  // namespace headway
