// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/pdr/step_length.hpp"

#include <algorithm>
#include <cmath>

namespace headway {

const char* to_string(StepLengthModel m) {
  switch (m) {
    case StepLengthModel::weinberg: return "weinberg";
    case StepLengthModel::excursion: return "excursion";
  }
  return "excursion";
}

std::optional<StepLengthModel> parse_step_length_model(const std::string& name) {
  if (name == "weinberg") return StepLengthModel::weinberg;
  if (name == "excursion") return StepLengthModel::excursion;
  return std::nullopt;
}

double weinberg_length_m(double a_max_mps2, double a_min_mps2, double k) {
  return k * std::pow(std::max(0.0, a_max_mps2 - a_min_mps2), 0.25);
}

double held_step_period_s(double period_s) {
  // NaN compares false both ways, so std::clamp would pass it through.
  return std::isnan(period_s) ? kReferenceStepPeriodS : std::clamp(period_s, kShortestStepPeriodS, kLongestStepPeriodS);
}

double excursion_length_m(double a_max_mps2, double a_min_mps2, double period_s, double k) {
  return weinberg_length_m(a_max_mps2, a_min_mps2, k) * std::sqrt(held_step_period_s(period_s) / kReferenceStepPeriodS);
}

double step_length_m(StepLengthModel model, double a_max_mps2, double a_min_mps2, double period_s, double k) {
  return model == StepLengthModel::weinberg ? weinberg_length_m(a_max_mps2, a_min_mps2, k)
                                            : excursion_length_m(a_max_mps2, a_min_mps2, period_s, k);
}

}  // namespace headway
