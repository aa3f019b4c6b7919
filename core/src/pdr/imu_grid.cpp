// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/pdr/imu_grid.hpp"

#include <algorithm>
#include <cmath>

#include "headway/base/angles.hpp"
#include "headway/pdr/pdr.hpp"

namespace headway {
namespace {

void warn_gaps(std::span<const Vec3Sample> s, const char* name, const std::string& file, DiagnosticSink& sink) {
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double gap = s[i].t_s - s[i - 1].t_s;
    if (gap > 0.5) {
      sink.warn(file, 0,
                std::string(name) + " has a gap of " + std::to_string(gap) + " s at t = " + std::to_string(s[i - 1].t_s) +
                    " s; values are interpolated across it",
                std::string(name) + " gaps");
    }
  }
}

}  // namespace

ImuGrid make_imu_grid(const Recording& rec, const PdrOptions& /*options*/, DiagnosticSink& sink) {
  ImuGrid g;
  const double dt = median_interval_s(rec.accel);
  if (!(dt > 0.0)) throw InputError(rec.source_path, 0, "accelerometer has fewer than two distinct timestamps");
  g.rate_hz = std::round(1.0 / dt);
  if (g.rate_hz < 10.0) {
    throw InputError(rec.source_path, 0, "accelerometer rate " + std::to_string(1.0 / dt) +
                                             " Hz is too low for step detection (at least 10 Hz needed)");
  }
  warn_gaps(rec.accel, "accelerometer", rec.source_path, sink);
  warn_gaps(rec.gyro, "gyroscope", rec.source_path, sink);
  double t0 = std::max(rec.accel.front().t_s, rec.gyro.front().t_s);
  double t1 = std::min(rec.accel.back().t_s, rec.gyro.back().t_s);
  g.has_mag = !rec.mag.empty();
  if (g.has_mag) {
    warn_gaps(rec.mag, "magnetometer", rec.source_path, sink);
    t0 = std::max(t0, rec.mag.front().t_s);
    t1 = std::min(t1, rec.mag.back().t_s);
  }
  if (!(t1 > t0)) throw InputError(rec.source_path, 0, "the sensor streams do not overlap in time");
  const auto n = static_cast<std::size_t>(std::floor((t1 - t0) * g.rate_hz)) + 1;
  g.t_s.resize(n);
  for (std::size_t i = 0; i < n; ++i) g.t_s[i] = t0 + static_cast<double>(i) / g.rate_hz;
  g.acc = interpolate_vec3(rec.accel, g.t_s);
  g.gyro = interpolate_vec3(rec.gyro, g.t_s);
  if (g.has_mag) g.mag = interpolate_vec3(rec.mag, g.t_s);
  return g;
}

Attitude estimate_attitude(const ImuGrid& grid, double gravity_window_s) {
  const std::size_t n = grid.t_s.size();
  const auto window = static_cast<std::size_t>(std::max(1.0, std::round(gravity_window_s * grid.rate_hz))) | 1u;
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
    const double gn = std::sqrt(gx[i] * gx[i] + gy[i] * gy[i] + gz[i] * gz[i]);
    const double ux = gn > 0 ? gx[i] / gn : 0.0, uy = gn > 0 ? gy[i] / gn : 0.0, uz = gn > 0 ? gz[i] / gn : 1.0;
    a.up.x[i] = ux;
    a.up.y[i] = uy;
    a.up.z[i] = uz;
    const double ax = grid.acc.x[i], ay = grid.acc.y[i], az = grid.acc.z[i];
    a.acc_dynamic_mps2[i] = std::sqrt(ax * ax + ay * ay + az * az) - gn;
    const double w_up = grid.gyro.x[i] * ux + grid.gyro.y[i] * uy + grid.gyro.z[i] * uz;
    a.yaw_rate_cw_dps[i] = -rad_to_deg(w_up);
  }
  return a;
}

}  // namespace headway
