// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Fitting a walker to a recording with truth: the step length model's K that makes the walked distance
// match the truth, and the constant heading offset that best turns the raw track onto the truth.
// Saved as a walker profile (JSON) that `run --profile` and projects use.
#include <string>

#include "headway/pdr/pdr.hpp"
#include "headway/io/recording.hpp"

namespace headway {

struct WalkerProfile {
  std::string name;
  StepLengthModel step_length_model = StepLengthModel::excursion;  ///< the model K was fitted for
  double step_k = kDefaultStepK;      ///< the step length model's K, m/(m/s²)^¼
  double heading_offset_deg = 0.0;    ///< added to every heading (like a declination)
  std::string fitted_on;              ///< the recording it was fitted on
  double truth_distance_m = 0.0, pdr_distance_m = 0.0;
  double residual_m = 0.0;            ///< RMS distance of the rotated raw track to the truth points
};

/// K: truth path length (polyline through the truth points) over the PDR distance between the
/// first and last truth time, times the K used. Offset: the rotation about the start that best
/// aligns the raw-heading positions with the truth points at their times (2-D Procrustes,
/// closed form θ = atan2(Σ p×t, Σ p·t)), after the distances are scaled by the fitted K.
/// Throws InputError when the recording has fewer than two truth points.
WalkerProfile calibrate_walker(const Recording& rec, const PdrOptions& options = {});

std::string profile_to_json(const WalkerProfile& p);
WalkerProfile profile_from_json(const std::string& text, const std::string& path);
WalkerProfile read_profile(const std::string& path);
void write_profile(const std::string& path, const WalkerProfile& p);

/// The options with the profile applied: its step length model and K, and its offset added to the declination.
PdrOptions apply_profile(PdrOptions o, const WalkerProfile& p);

}  // namespace headway
