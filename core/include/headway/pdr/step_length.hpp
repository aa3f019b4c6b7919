// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Step length models: how long a stride is, from the step's vertical acceleration and its period.
#include <optional>
#include <string>

namespace headway {

enum class StepLengthModel {
  weinberg,   ///< the paper's (Weinberg 2002): L = K · (amax − amin)^¼
  excursion,  ///< Headway's: L = K · ((amax − amin) · (T / T₀)²)^¼, T the step's period (see below)
};

/// The reference step period T₀ of the excursion model, s: at T = T₀ both models give the same
/// length for the same K, so one K means the same walker in either (a stride of 1 m/s² amplitude
/// and half a second, K metres long).
inline constexpr double kReferenceStepPeriodS = 0.5;

/// The step periods the excursion model takes, s: a valley-to-valley step outside this range is a
/// detector artefact (the first step of a bout after a stand), and is held at the nearer bound.
inline constexpr double kShortestStepPeriodS = 0.25;
inline constexpr double kLongestStepPeriodS = 1.2;

/// The period the excursion model takes for a step's measured one: held in [kShortestStepPeriodS,
/// kLongestStepPeriodS]; a period that is not a number takes the reference.
double held_step_period_s(double period_s);

const char* to_string(StepLengthModel m);
std::optional<StepLengthModel> parse_step_length_model(const std::string& name);

/// Weinberg step length, metres. Amplitude below zero counts as zero.
double weinberg_length_m(double a_max_mps2, double a_min_mps2, double k);

/// The excursion model's step length, metres. Weinberg's fourth root taken of the scale of the
/// step's vertical excursion, amplitude × period² (a sinusoid of peak-to-peak acceleration a and
/// period T moves the phone by a·T²/4π² peak to peak), instead of the acceleration alone: two
/// walkers with the same bounce in acceleration but different cadences cover different distances.
/// The period is held_step_period_s(period_s).
double excursion_length_m(double a_max_mps2, double a_min_mps2, double period_s, double k);

/// The model's step length, metres.
double step_length_m(StepLengthModel model, double a_max_mps2, double a_min_mps2, double period_s, double k);

}  // namespace headway
