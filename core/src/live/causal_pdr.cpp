// SPDX-License-Identifier: GPL-3.0-or-later
// The PDR chain in real time (causal_pdr.hpp): run_pdr's stages, sample by sample.
#include "headway/live/causal_pdr.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "headway/base/angles.hpp"
#include "headway/io/file_output.hpp"
#include "headway/pdr/heading_sources.hpp"
#include "headway/pdr/imu_grid.hpp"
#include "headway/pdr/signal.hpp"

namespace headway {
namespace {

// The streams' common end: the grid reaches no further (run_pdr's t1).
double common_end_s(const std::vector<Vec3Sample>& a, const std::vector<Vec3Sample>& g, const std::vector<Vec3Sample>& m,
                    bool use_mag) {
  double t1 = std::min(a.back().t_s, g.back().t_s);
  if (use_mag) t1 = std::min(t1, m.back().t_s);
  return t1;
}

Vec3Sample interpolated(const std::vector<Vec3Sample>& s, double t, std::size_t& j) {
  const double f = interpolation_fraction(s, t, j);
  const Vec3Sample& a = s[j];
  const Vec3Sample& b = s[std::min(j + 1, s.size() - 1)];
  return {t, a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.z + f * (b.z - a.z)};
}

}  // namespace

CausalPdr::CausalPdr(const PdrOptions& options, double up_azimuth_deg, std::string source)
    : o_(options), up_deg_(up_azimuth_deg), source_(std::move(source)), rules_(options) {
  if (!o_.real_time) throw std::invalid_argument("the live PDR chain runs in real time only (pdr.real_time on)");
}

bool CausalPdr::start() {
  const double dt = median_interval_s(std::span<const Vec3Sample>(accel_).first(std::min(accel_.size(), kRealTimeRateSamples)));
  if (!(dt > 0.0)) throw InputError(source_, 0, "accelerometer has fewer than two distinct timestamps");
  const double rate = std::round(1.0 / dt);
  if (rate < 10.0) {
    throw InputError(source_, 0, "accelerometer rate " + std::to_string(1.0 / dt) +
                                     " Hz is too low for step detection (at least 10 Hz needed)");
  }
  use_mag_ = !mag_.empty();
  use_orientation_ = !orientation_.empty();
  r_.heading_source = o_.heading_source.value_or(use_orientation_ ? HeadingSource::device : HeadingSource::fused);
  if (r_.heading_source == HeadingSource::device && !use_orientation_) {
    throw InputError(source_, 0, "heading source 'device' needs the phone's orientation, which this stream lacks "
                                 "(use --pdr-heading-source compass or fused)");
  }
  if (r_.heading_source != HeadingSource::device && !use_mag_) {
    throw InputError(source_, 0, std::string("missing sensor: heading source '") + to_string(r_.heading_source) +
                                     "' needs the magnetometer, which this stream lacks");
  }
  if (r_.heading_source != HeadingSource::device) use_orientation_ = false;  // not needed: the grid does not wait for it
  t0_s_ = std::max(accel_.front().t_s, gyro_.front().t_s);
  if (use_mag_) t0_s_ = std::max(t0_s_, mag_.front().t_s);
  r_.series.rate_hz = rate;
  r_.start_time_s = o_.start_time_s.value_or(t0_s_);
  r_.start_x_m = o_.start_x_m.value_or(0.0);
  r_.start_y_m = o_.start_y_m.value_or(0.0);
  gravity_window_ = gravity_window_samples(o_.gravity_window_s, rate);
  taps_ = step_filter_taps(rate, o_.detection);
  finder_ = StepFinder(rate, o_.detection);
  prefix_x_.assign(1, 0.0);
  prefix_y_.assign(1, 0.0);
  prefix_z_.assign(1, 0.0);
  started_ = true;
  return true;
}

void CausalPdr::grid_sample(std::size_t i) {
  const double t = t0_s_ + static_cast<double>(i) / r_.series.rate_hz;  // as make_imu_grid's
  const Vec3Sample a = interpolated(accel_, t, j_acc_), w = interpolated(gyro_, t, j_gyro_);
  ax_.push_back(a.x);
  ay_.push_back(a.y);
  az_.push_back(a.z);
  wx_.push_back(w.x);
  wy_.push_back(w.y);
  wz_.push_back(w.z);
  prefix_x_.push_back(prefix_x_.back() + a.x);
  prefix_y_.push_back(prefix_y_.back() + a.y);
  prefix_z_.push_back(prefix_z_.back() + a.z);
  if (use_mag_) {
    const Vec3Sample m = interpolated(mag_, t, j_mag_);
    mx_.push_back(m.x);
    my_.push_back(m.y);
    mz_.push_back(m.z);
  }
  if (r_.heading_source == HeadingSource::device) {
    const double f = interpolation_fraction(orientation_, t, j_ori_);
    const double yaw = interpolate_azimuth(orientation_[j_ori_].yaw_deg,
                                           orientation_[std::min(j_ori_ + 1, orientation_.size() - 1)].yaw_deg, f);
    heading_.push_back(o_.declination_deg != 0.0 ? wrap360(yaw + o_.declination_deg) : yaw);
  }
  t_.push_back(t);
  ++grid_n_;
}

void CausalPdr::attitude_sample(std::size_t k, std::size_t n) {
  const double gx = moving_average_at(prefix_x_, n, gravity_window_, k);
  const double gy = moving_average_at(prefix_y_, n, gravity_window_, k);
  const double gz = moving_average_at(prefix_z_, n, gravity_window_, k);
  const AttitudeSample a = headway::attitude_sample(ax_[k], ay_[k], az_[k], gx, gy, gz, wx_[k], wy_[k], wz_[k]);
  acc_dynamic_.push_back(a.acc_dynamic_mps2);
  yaw_rate_.push_back(a.yaw_rate_cw_dps);
  if (r_.heading_source != HeadingSource::device) {
    double h = compass_heading_at(mx_[k], my_[k], mz_[k], a.up_x, a.up_y, a.up_z);
    if (r_.heading_source == HeadingSource::fused) {
      h = k == 0 ? h : fused_heading_step(fused_previous_deg_, h, a.yaw_rate_cw_dps, 1.0 / r_.series.rate_hz, o_.fusion_weight);
      fused_previous_deg_ = h;
    }
    heading_.push_back(o_.declination_deg != 0.0 ? wrap360(h + o_.declination_deg) : h);
  }
  yaw_cum_.push_back(k == 0 ? 0.0 : yaw_cum_[k - 1] + 0.5 * (yaw_rate_[k] + yaw_rate_[k - 1]) / r_.series.rate_hz);
  ++attitude_n_;
}

std::size_t CausalPdr::advance(bool final) {
  if (finished_) return 0;
  if (!started_) {
    if (accel_.empty() || gyro_.empty()) {
      finished_ = final;
      return 0;
    }
    const bool heading_sensor = !mag_.empty() || !orientation_.empty();
    const bool long_enough = accel_.back().t_s - accel_.front().t_s > 2.0;
    if (!final && !(accel_.size() >= kRealTimeRateSamples && (heading_sensor || long_enough))) return 0;
    start();
  }
  const std::size_t steps_before = r_.steps.size();
  const double rate = r_.series.rate_hz;
  // The grid: every sample all the streams have passed (one kept back until the end: the last
  // sample's time against the streams' ends is where rounding could put it either side).
  const double t1 = common_end_s(accel_, gyro_, mag_, use_mag_);
  if (t1 > t0_s_) {
    auto n = static_cast<std::size_t>(std::floor((t1 - t0_s_) * rate)) + 1;
    if (!final) {
      n = n > 0 ? n - 1 : 0;
      if (use_orientation_) {
        const double reach = (orientation_.back().t_s - t0_s_) * rate;
        n = std::min(n, reach > 0.0 ? static_cast<std::size_t>(std::floor(reach)) : std::size_t{0});
      }
    }
    while (grid_n_ < n) grid_sample(grid_n_);
  }
  // The attitude, heading and yaw: half the gravity window behind the grid, to its end at the end.
  const std::size_t half_gravity = gravity_window_ / 2;
  const std::size_t attitude_to = final ? grid_n_ : (grid_n_ > half_gravity ? grid_n_ - half_gravity : 0);
  while (attitude_n_ < attitude_to) attitude_sample(attitude_n_, grid_n_);
  // The low-pass: half its length behind.
  const std::size_t half_fir = taps_.size() / 2;
  const std::size_t filter_to = final ? attitude_n_ : (attitude_n_ > half_fir ? attitude_n_ - half_fir : 0);
  PdrSignals& sig = r_.series;
  while (filtered_n_ < filter_to) {
    const std::size_t m = filtered_n_++;
    sig.t_s.push_back(t_[m]);
    sig.acc_dynamic_mps2.push_back(acc_dynamic_[m]);
    sig.acc_filtered_mps2.push_back(filter_centred_at(acc_dynamic_, taps_, m));
    sig.heading_deg.push_back(up_deg_ != 0.0 ? wrap360(heading_[m] - up_deg_) : heading_[m]);
    sig.yaw_rate_cw_dps.push_back(yaw_rate_[m]);
  }
  detected_.clear();
  finder_.update(sig.acc_filtered_mps2, detected_);
  for (const DetectedStep& d : detected_) {
    r_.steps.push_back(make_step(d, t_, heading_, yaw_cum_, o_, r_.start_time_s));
    rules_.mark(r_.steps, r_.steps.size() - 1);
    Step& s = r_.steps.back();
    if (up_deg_ != 0.0) s.heading_raw_deg = wrap360(s.heading_raw_deg - up_deg_);
  }
  r_.least_stride_amplitude_mps2 = rules_.least_amplitude_mps2();
  r_.stride_ramp_mps2 = rules_.ramp_mps2();
  r_.least_stride_period_s = rules_.least_period_s();
  if (final) {
    finished_ = true;
    if (r_.steps.empty()) {
      sink_.warn(source_, 0, "no steps detected in " + format_fixed(t_.empty() ? 0.0 : t_.back() - t_.front(), 1) +
                                 " s: the accelerometer never showed a step (was the phone carried while walking?)");
    }
  }
  trim();
  return r_.steps.size() - steps_before;
}

void CausalPdr::trim() {
  // The streams' samples before each cursor are never read again.
  constexpr std::size_t kKeep = 4096;
  auto drop = [](auto& v, std::size_t& j) {
    if (j < kKeep) return;
    v.erase(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(j));
    j = 0;
  };
  if (!started_) return;
  drop(accel_, j_acc_);
  drop(gyro_, j_gyro_);
  // A sensor that started after the chain did is left out (the saved recording has it).
  auto late = [&](auto& v, bool& said, const char* name) {
    if (!v.empty() && !said) {
      sink_.warn(source_, 0, std::string("the ") + name + " started after the live analysis did: it is left out of the "
                             "live analysis (the saved recording has it)");
      said = true;
    }
    v.clear();
  };
  if (use_mag_) drop(mag_, j_mag_);
  else late(mag_, late_mag_said_, "magnetometer");
  if (r_.heading_source == HeadingSource::device) drop(orientation_, j_ori_);
  else if (!o_.heading_source) late(orientation_, late_orientation_said_, "orientation");
  else orientation_.clear();
}

std::vector<Diagnostic> CausalPdr::warnings() const { return sink_.diagnostics(); }

}  // namespace headway
