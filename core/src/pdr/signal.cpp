// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/pdr/signal.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "headway/base/angles.hpp"

namespace headway {

std::vector<double> design_lowpass_fir(double cutoff_hz, double rate_hz, std::size_t taps) {
  if (taps % 2 == 0) ++taps;
  const double fc = cutoff_hz / rate_hz;  // cycles per sample
  const auto m = static_cast<double>(taps - 1);
  std::vector<double> h(taps);
  double sum = 0.0;
  for (std::size_t i = 0; i < taps; ++i) {
    const double k = static_cast<double>(i) - m / 2.0;
    const double sinc = k == 0.0 ? 2.0 * fc : std::sin(2.0 * std::numbers::pi * fc * k) / (std::numbers::pi * k);
    const double window = 0.54 - 0.46 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) / m);
    h[i] = sinc * window;
    sum += h[i];
  }
  for (double& v : h) v /= sum;
  return h;
}

double filter_centred_at(std::span<const double> x, std::span<const double> taps, std::size_t at) {
  const auto half = static_cast<std::ptrdiff_t>(taps.size() / 2);
  const auto last = static_cast<std::ptrdiff_t>(x.size()) - 1;
  const auto i = static_cast<std::ptrdiff_t>(at);
  double acc = 0.0;
  if (i - half >= 0 && i + half <= last) {
    const double* xp = x.data() + (i - half);
    for (std::size_t k = 0; k < taps.size(); ++k) acc += taps[k] * xp[k];
  } else {
    for (std::size_t k = 0; k < taps.size(); ++k) {
      const std::ptrdiff_t j = std::clamp(i - half + static_cast<std::ptrdiff_t>(k), std::ptrdiff_t{0}, last);
      acc += taps[k] * x[static_cast<std::size_t>(j)];
    }
  }
  return acc;
}

std::vector<double> filter_centred(std::span<const double> x, std::span<const double> taps) {
  std::vector<double> y(x.size(), 0.0);
  for (std::size_t i = 0; i < x.size(); ++i) y[i] = filter_centred_at(x, taps, i);
  return y;
}

double moving_average_at(std::span<const double> prefix, std::size_t n, std::size_t window, std::size_t i) {
  const std::size_t half = window / 2;
  const std::size_t lo = i >= half ? i - half : 0;
  const std::size_t hi = std::min(n, i + half + 1);
  return (prefix[hi] - prefix[lo]) / static_cast<double>(hi - lo);
}

std::vector<double> moving_average(std::span<const double> x, std::size_t window) {
  const std::size_t n = x.size();
  std::vector<double> prefix(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + x[i];
  std::vector<double> y(n);
  for (std::size_t i = 0; i < n; ++i) y[i] = moving_average_at(prefix, n, window, i);
  return y;
}

double median_interval_s(std::span<const Vec3Sample> s) {
  if (s.size() < 2) return 0.0;
  std::vector<double> dt;
  dt.reserve(s.size() - 1);
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double d = s[i].t_s - s[i - 1].t_s;
    if (d > 0.0) dt.push_back(d);  // a repeated timestamp (a logger repeating its sample) is no spacing
  }
  if (dt.empty()) return 0.0;
  auto mid = dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2);
  std::nth_element(dt.begin(), mid, dt.end());
  return *mid;
}

namespace {
// Index j with s[j].t <= t < s[j+1].t, advancing monotonically.
template <class Sample>
double fraction_at(std::span<const Sample> s, double t, std::size_t& j) {
  while (j + 1 < s.size() && s[j + 1].t_s <= t) ++j;
  if (j + 1 >= s.size() || t <= s[j].t_s) return 0.0;
  const double span = s[j + 1].t_s - s[j].t_s;
  return span > 0.0 ? (t - s[j].t_s) / span : 0.0;
}
}  // namespace

double interpolation_fraction(std::span<const Vec3Sample> s, double t, std::size_t& j) { return fraction_at(s, t, j); }
double interpolation_fraction(std::span<const OrientationSample> s, double t, std::size_t& j) {
  return fraction_at(s, t, j);
}

Vec3Series interpolate_vec3(std::span<const Vec3Sample> s, std::span<const double> t) {
  Vec3Series out;
  out.x.resize(t.size());
  out.y.resize(t.size());
  out.z.resize(t.size());
  if (s.empty()) return out;
  std::size_t j = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double f = fraction_at(s, t[i], j);
    const Vec3Sample& a = s[j];
    const Vec3Sample& b = s[std::min(j + 1, s.size() - 1)];
    out.x[i] = a.x + f * (b.x - a.x);
    out.y[i] = a.y + f * (b.y - a.y);
    out.z[i] = a.z + f * (b.z - a.z);
  }
  return out;
}

std::vector<double> interpolate_yaw_deg(std::span<const OrientationSample> s, std::span<const double> t) {
  std::vector<double> out(t.size(), 0.0);
  if (s.empty()) return out;
  std::size_t j = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double f = fraction_at(s, t[i], j);
    out[i] = interpolate_azimuth(s[j].yaw_deg, s[std::min(j + 1, s.size() - 1)].yaw_deg, f);
  }
  return out;
}

}  // namespace headway
