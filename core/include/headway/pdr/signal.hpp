// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Signal processing on uniformly sampled series: resampling, FIR low-pass, moving average.
#include <span>
#include <vector>

#include "headway/io/recording.hpp"

namespace headway {

/// Linear-phase low-pass FIR taps (windowed sinc, Hamming window, unit DC gain).
/// `taps` is made odd so that the filter has an integer delay.
std::vector<double> design_lowpass_fir(double cutoff_hz, double rate_hz, std::size_t taps);

/// Applies a linear-phase FIR centred on each sample (zero phase: the delay is removed);
/// the signal is extended by its edge values at both ends.
std::vector<double> filter_centred(std::span<const double> x, std::span<const double> taps);

/// Applies it at sample i alone, `x` holding the signal up to its last sample (the whole signal at
/// its end): what filter_centred gives at i once x holds taps/2 samples after it.
double filter_centred_at(std::span<const double> x, std::span<const double> taps, std::size_t i);

/// Centred moving average over `window` samples (odd), edges use the available samples.
std::vector<double> moving_average(std::span<const double> x, std::size_t window);
/// It at sample i of a signal of n samples from its prefix sums (prefix[k]: the sum of the first k
/// samples, added in order), which must reach min(n, i + window/2 + 1).
double moving_average_at(std::span<const double> prefix, std::size_t n, std::size_t window, std::size_t i);

/// Median of the positive sample intervals of a stream, in seconds (0 when there are none):
/// repeated timestamps do not count as a spacing.
double median_interval_s(std::span<const Vec3Sample> s);

/// Linear interpolation of a stream at the given times; times outside take the end values.
/// `t` must be sorted. Output has three series x, y, z.
struct Vec3Series {
  std::vector<double> x, y, z;
};
Vec3Series interpolate_vec3(std::span<const Vec3Sample> s, std::span<const double> t);

/// Where t falls in a stream, as interpolate_vec3 finds it: advances `j` (monotonically, t sorted)
/// to the sample with s[j].t <= t < s[j+1].t, and returns the fraction of the way to s[j+1] (0 past
/// either end).
double interpolation_fraction(std::span<const Vec3Sample> s, double t, std::size_t& j);
double interpolation_fraction(std::span<const OrientationSample> s, double t, std::size_t& j);

/// Interpolation of the device orientation's azimuth along the shorter arc.
std::vector<double> interpolate_yaw_deg(std::span<const OrientationSample> s, std::span<const double> t);

}  // namespace headway
