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

/// Centred moving average over `window` samples (odd), edges use the available samples.
std::vector<double> moving_average(std::span<const double> x, std::size_t window);

/// Median of the positive sample intervals of a stream, in seconds (0 when there are none):
/// repeated timestamps do not count as a spacing.
double median_interval_s(std::span<const Vec3Sample> s);

/// Linear interpolation of a stream at the given times; times outside take the end values.
/// `t` must be sorted. Output has three series x, y, z.
struct Vec3Series {
  std::vector<double> x, y, z;
};
Vec3Series interpolate_vec3(std::span<const Vec3Sample> s, std::span<const double> t);

/// Interpolation of the device orientation's azimuth along the shorter arc.
std::vector<double> interpolate_yaw_deg(std::span<const OrientationSample> s, std::span<const double> t);

}  // namespace headway
