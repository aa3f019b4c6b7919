// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/pdr/imu_grid.hpp"

#include <algorithm>
#include <cmath>

#include "headway/base/angles.hpp"
#include "headway/io/file_output.hpp"
#include "headway/pdr/pdr.hpp"

namespace headway {
namespace {

// The gaps the grid bridges: over 0.5 s, up to the longest (a longer one splits the recording and
// is reported with the split, stretch_to_analyse).
void warn_gaps(std::span<const Vec3Sample> s, const char* name, const std::string& file, double longest_gap_s,
               DiagnosticSink& sink) {
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double gap = s[i].t_s - s[i - 1].t_s;
    if (gap > 0.5 && gap <= longest_gap_s) {
      sink.warn(file, 0,
                std::string(name) + " has a gap of " + std::to_string(gap) + " s at t = " + std::to_string(s[i - 1].t_s) +
                    " s; values are interpolated across it",
                std::string(name) + " gaps");
    }
  }
}

struct TimeSpan {
  double t0_s = 0.0, t1_s = 0.0;
  double duration_s() const { return t1_s - t0_s; }
};

// The longest stretch of [t0, t1] that no stream leaves without a sample for more than
// `longest_gap_s`; `stretches` counts the stretches the gaps cut [t0, t1] into.
TimeSpan longest_stretch(std::span<const std::span<const Vec3Sample>> streams, TimeSpan whole,
                         double longest_gap_s, std::size_t& stretches) {
  std::vector<TimeSpan> gaps;
  for (const auto& s : streams) {
    for (std::size_t i = 1; i < s.size(); ++i) {
      if (s[i].t_s - s[i - 1].t_s > longest_gap_s) gaps.push_back({s[i - 1].t_s, s[i].t_s});
    }
  }
  std::sort(gaps.begin(), gaps.end(), [](const TimeSpan& a, const TimeSpan& b) { return a.t0_s < b.t0_s; });
  TimeSpan best{whole.t0_s, whole.t0_s}, current{whole.t0_s, whole.t1_s};
  stretches = 0;
  for (const TimeSpan& g : gaps) {
    if (g.t1_s <= current.t0_s) continue;  // inside a gap already passed
    if (g.t0_s >= whole.t1_s) break;
    const TimeSpan before{current.t0_s, std::max(current.t0_s, g.t0_s)};
    if (before.duration_s() > 0.0) ++stretches;
    if (before.duration_s() > best.duration_s()) best = before;
    current.t0_s = g.t1_s;
  }
  if (current.t0_s < whole.t1_s) {
    ++stretches;
    if (current.duration_s() > best.duration_s()) best = current;
  }
  return best;
}

std::size_t samples_within(std::span<const Vec3Sample> s, TimeSpan span) {
  const auto first = std::lower_bound(s.begin(), s.end(), span.t0_s, [](const Vec3Sample& a, double t) { return a.t_s < t; });
  const auto last = std::upper_bound(first, s.end(), span.t1_s, [](double t, const Vec3Sample& a) { return t < a.t_s; });
  return static_cast<std::size_t>(last - first);
}

// Where a stream's clock stops for longer than the longest gap the grid bridges (a logger paused,
// a clock that jumped by hours or a year), the analysis keeps the longest stretch between such gaps:
// a grid across them would be a pause of that length, as large in memory as the gap is long.
TimeSpan stretch_to_analyse(const Recording& rec, TimeSpan whole, double rate_hz, double longest_gap_s,
                            DiagnosticSink& sink) {
  std::vector<std::span<const Vec3Sample>> streams{rec.accel, rec.gyro};
  if (!rec.mag.empty()) streams.emplace_back(rec.mag);
  std::size_t stretches = 0;
  const TimeSpan kept = longest_stretch(streams, whole, longest_gap_s, stretches);
  if (!(kept.duration_s() > 0.0)) {
    throw InputError(rec.source_path, 0, "the sensor streams have no stretch of time without a gap longer than " +
                                             format_fixed(longest_gap_s, 1) + " s (pdr.longest_gap_s)");
  }
  if (stretches > 1) {
    sink.warn(rec.source_path, 0,
              "the sensors' clock has gaps longer than " + format_fixed(longest_gap_s, 1) + " s (pdr.longest_gap_s) that cut "
                  "the recording into " + std::to_string(stretches) + " stretches: the analysis keeps the longest, t = " +
                  format_fixed(kept.t0_s, 3) + " to " + format_fixed(kept.t1_s, 3) + " s, and leaves out the rest",
              "recording split at clock gaps");
  }
  // Gaps up to longest_gap_s each are bridged; many of them could still make a grid far larger
  // than the file: refuse one over four times the accelerometer's samples plus one whole gap.
  const double grid_samples = kept.duration_s() * rate_hz;
  const std::size_t accel_samples = samples_within(rec.accel, kept);
  if (grid_samples > 4.0 * static_cast<double>(accel_samples) + rate_hz * longest_gap_s) {
    throw InputError(rec.source_path, 0, "the accelerometer has " + std::to_string(accel_samples) +
                                             " samples over " + format_fixed(kept.duration_s(), 1) + " s: its clock's gaps "
                                             "leave most of that time without samples (a grid at " + format_fixed(rate_hz, 0) +
                                             " Hz would need " + format_fixed(grid_samples, 0) + ")");
  }
  return kept;
}

}  // namespace

ImuGrid make_imu_grid(const Recording& rec, const PdrOptions& options, DiagnosticSink& sink) {
  ImuGrid g;
  // In real time the rate is known from the first samples, before the walk is (PdrOptions::real_time).
  const std::span<const Vec3Sample> rate_samples =
      options.real_time ? std::span<const Vec3Sample>(rec.accel).first(std::min(rec.accel.size(), kRealTimeRateSamples))
                        : std::span<const Vec3Sample>(rec.accel);
  const double dt = median_interval_s(rate_samples);
  if (!(dt > 0.0)) throw InputError(rec.source_path, 0, "accelerometer has fewer than two distinct timestamps");
  g.rate_hz = std::round(1.0 / dt);
  if (g.rate_hz < 10.0) {
    throw InputError(rec.source_path, 0, "accelerometer rate " + std::to_string(1.0 / dt) +
                                             " Hz is too low for step detection (at least 10 Hz needed)");
  }
  warn_gaps(rec.accel, "accelerometer", rec.source_path, options.longest_gap_s, sink);
  warn_gaps(rec.gyro, "gyroscope", rec.source_path, options.longest_gap_s, sink);
  double t0 = std::max(rec.accel.front().t_s, rec.gyro.front().t_s);
  double t1 = std::min(rec.accel.back().t_s, rec.gyro.back().t_s);
  g.has_mag = !rec.mag.empty();
  if (g.has_mag) {
    warn_gaps(rec.mag, "magnetometer", rec.source_path, options.longest_gap_s, sink);
    t0 = std::max(t0, rec.mag.front().t_s);
    t1 = std::min(t1, rec.mag.back().t_s);
  }
  if (!(t1 > t0)) throw InputError(rec.source_path, 0, "the sensor streams do not overlap in time");
  const TimeSpan kept = stretch_to_analyse(rec, {t0, t1}, g.rate_hz, options.longest_gap_s, sink);
  const auto n = static_cast<std::size_t>(std::floor(kept.duration_s() * g.rate_hz)) + 1;
  g.t_s.resize(n);
  for (std::size_t i = 0; i < n; ++i) g.t_s[i] = kept.t0_s + static_cast<double>(i) / g.rate_hz;
  g.acc = interpolate_vec3(rec.accel, g.t_s);
  g.gyro = interpolate_vec3(rec.gyro, g.t_s);
  if (g.has_mag) g.mag = interpolate_vec3(rec.mag, g.t_s);
  return g;
}

AttitudeSample attitude_sample(double ax, double ay, double az, double gx, double gy, double gz, double wx, double wy,
                               double wz) {
  AttitudeSample a;
  const double gn = std::sqrt(gx * gx + gy * gy + gz * gz);
  a.up_x = gn > 0 ? gx / gn : 0.0;
  a.up_y = gn > 0 ? gy / gn : 0.0;
  a.up_z = gn > 0 ? gz / gn : 1.0;
  a.acc_dynamic_mps2 = std::sqrt(ax * ax + ay * ay + az * az) - gn;
  const double w_up = wx * a.up_x + wy * a.up_y + wz * a.up_z;
  a.yaw_rate_cw_dps = -rad_to_deg(w_up);
  return a;
}

std::size_t gravity_window_samples(double gravity_window_s, double rate_hz) {
  return static_cast<std::size_t>(std::max(1.0, std::round(gravity_window_s * rate_hz))) | 1u;
}

Attitude estimate_attitude(const ImuGrid& grid, double gravity_window_s) {
  const std::size_t n = grid.t_s.size();
  const std::size_t window = gravity_window_samples(gravity_window_s, grid.rate_hz);
  const auto gx = moving_average(grid.acc.x, window);
  const auto gy = moving_average(grid.acc.y, window);
  const auto gz = moving_average(grid.acc.z, window);
  Attitude a;
  a.up.x.resize(n);
  a.up.y.resize(n);
  a.up.z.resize(n);
  a.acc_dynamic_mps2.resize(n);
  a.yaw_rate_cw_dps.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const AttitudeSample s = attitude_sample(grid.acc.x[i], grid.acc.y[i], grid.acc.z[i], gx[i], gy[i], gz[i],
                                             grid.gyro.x[i], grid.gyro.y[i], grid.gyro.z[i]);
    a.up.x[i] = s.up_x;
    a.up.y[i] = s.up_y;
    a.up.z[i] = s.up_z;
    a.acc_dynamic_mps2[i] = s.acc_dynamic_mps2;
    a.yaw_rate_cw_dps[i] = s.yaw_rate_cw_dps;
  }
  return a;
}

}  // namespace headway
