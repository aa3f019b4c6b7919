// SPDX-License-Identifier: GPL-3.0-or-later
// The parameter table's rows of RKHD, Headway's robust heading (section rkhd).
#include "parameter_rows.hpp"

namespace headway::parameter_rows {
namespace {
using P = Parameters;
using R = RobustHeadingOptions;

// A real-valued RKHD option.
template <auto Field>
ParameterRow rk(ParameterRow row) {
  row.group = kGroupRkhd;
  return number<&P::robust, Field>(row);
}
template <auto Field>
ParameterRow rk_integer(ParameterRow row) {
  row.group = kGroupRkhd;
  return integer<&P::robust, Field>(row);
}
template <auto Field>
ParameterRow rk_toggle(ParameterRow row) {
  row.group = kGroupRkhd;
  return toggle<&P::robust, Field>(row);
}

// The advanced rows: the filter's constants, shown in the Parameters panel's advanced section.
void add_rkhd_advanced_rows(std::vector<ParameterRow>& rows) {
  rows.push_back(rk<&R::gyro_bias_drift_sd_dps>({.key = "rkhd.gyro_bias_drift_sd_dps", .label = "RKHD gyro bias drift",
                                                 .unit = "deg/s/s^(1/2)", .help = "the gyro bias's random walk",
                                                 .advanced = true, .min = 0.0, .max = 1.0, .decimals = 4}));
  rows.push_back(rk_integer<&R::association_passes>({.key = "rkhd.association_passes", .label = "RKHD association passes",
                                                     .help = "most re-assignments of the corridors to the legs",
                                                     .advanced = true, .min = 1.0, .max = 50.0}));
  rows.push_back(rk<&R::leg_bend_deg>({.key = "rkhd.leg_bend_deg", .label = "RKHD leg bend", .unit = "deg",
                                       .help = "a leg ends where its heading has bent this far from its start",
                                       .advanced = true, .min = 0.0, .max = 180.0, .min_open = true, .decimals = 1}));
  rows.push_back(rk_integer<&R::turn_window_steps>({.key = "rkhd.turn_window_steps", .label = "RKHD turn window",
                                                    .help = "the z-gyro is summed over the steps i-w to i+w to find turns",
                                                    .advanced = true, .min = 0.0, .max = 50.0}));
  rows.push_back(rk<&R::turn_on_deg>({.key = "rkhd.turn_on_deg", .label = "RKHD turn on", .unit = "deg",
                                      .help = "a turn begins where that sum exceeds this",
                                      .advanced = true, .min = 0.0, .max = 360.0, .min_open = true, .decimals = 1}));
  rows.push_back(rk<&R::turn_off_deg>({.key = "rkhd.turn_off_deg", .label = "RKHD turn off", .unit = "deg",
                                       .help = "and ends where it falls below this",
                                       .advanced = true, .min = 0.0, .max = 360.0, .decimals = 1}));
  rows.push_back(rk<&R::jitter_sd_deg>({.key = "rkhd.jitter_sd_deg", .label = "RKHD jitter sd", .unit = "deg",
                                        .help = "gait jitter of the compass per step (R = jitter^2); the start value where it is estimated",
                                        .advanced = true, .min = 0.0, .max = 45.0, .min_open = true, .decimals = 1}));
  rows.push_back(rk_toggle<&R::estimate_jitter>({.key = "rkhd.estimate_jitter", .label = "RKHD estimates jitter",
                                                 .help = "the jitter from the walk itself: the compass's step-to-step change against the gyro's",
                                                 .advanced = true}));
  rows.push_back(rk_integer<&R::jitter_window_steps>({.key = "rkhd.jitter_window_steps", .label = "RKHD jitter window",
                                                      .help = "the straight steps that estimate looks back on",
                                                      .advanced = true, .min = 1.0, .max = 100000.0}));
  rows.push_back(rk<&R::jitter_floor_deg>({.key = "rkhd.jitter_floor_deg", .label = "RKHD jitter floor", .unit = "deg",
                                           .help = "the estimated jitter is kept at or above this (and at most 10)",
                                           .advanced = true, .min = 0.0, .max = 10.0}));
  rows.push_back(rk<&R::compass_place_sd_deg>({.key = "rkhd.compass_place_sd_deg", .label = "RKHD compass place sd", .unit = "deg",
                                               .help = "the compass's error that stays for a few steps (a local field, the phone's attitude), added to the jitter (R = jitter^2 + sd^2)",
                                               .min = 0.0, .max = 45.0, .decimals = 1}));
  rows.push_back(rk<&R::process_sd_deg>({.key = "rkhd.process_sd_deg", .label = "RKHD process sd", .unit = "deg",
                                         .help = "drift of the error model's coefficients per step (q = sd^2)",
                                         .advanced = true, .min = 0.0, .max = 10.0, .decimals = 3}));
  rows.push_back(rk<&R::prior_sd_offset_deg>({.key = "rkhd.prior_sd_offset_deg", .label = "RKHD prior sd of A", .unit = "deg",
                                              .help = "prior sd of the constant offset A of the error model",
                                              .advanced = true, .min = 0.0, .max = 180.0, .min_open = true, .decimals = 1}));
  rows.push_back(rk<&R::prior_sd_trig_deg>({.key = "rkhd.prior_sd_trig_deg", .label = "RKHD prior sd of B-E", .unit = "deg",
                                            .help = "prior sd of the coefficients B to E of the error model",
                                            .advanced = true, .min = 0.0, .max = 90.0, .min_open = true, .decimals = 1}));
  rows.push_back(rk_integer<&R::consistency_window_steps>({.key = "rkhd.consistency_window_steps", .label = "RKHD consistency window",
                                                           .help = "compass and gyro are compared over this many steps",
                                                           .advanced = true, .min = 1.0, .max = 1000.0}));
  rows.push_back(rk<&R::consistency_deg>({.key = "rkhd.consistency_deg", .label = "RKHD consistency", .unit = "deg",
                                          .help = "a larger disagreement between them marks a magnetic disturbance",
                                          .advanced = true, .min = 0.0, .max = 180.0, .min_open = true, .decimals = 1}));
  rows.push_back(rk<&R::gyro_sd_per_step_deg>({.key = "rkhd.gyro_sd_per_step_deg", .label = "RKHD gyro sd per step", .unit = "deg",
                                               .help = "the gyro's heading noise per step (bias, integration, sway)",
                                               .advanced = true, .min = 0.0, .max = 10.0}));
  rows.push_back(rk<&R::gyro_scale_sd>({.key = "rkhd.gyro_scale_sd", .label = "RKHD gyro scale sd",
                                        .help = "the gyro's scale error, a fraction of the rotation measured",
                                        .advanced = true, .min = 0.0, .max = 1.0, .decimals = 3}));
}
}  // namespace

void add_rkhd_rows(std::vector<ParameterRow>& rows) {
  rows.push_back(rk_toggle<&R::smoother>(
      {.key = "rkhd.smoother", .label = "RKHD smoother",
       .help = "forward-backward (Rauch-Tung-Striebel) with the corridors assigned leg by leg; off: real time"}));
  rows.push_back(rk_toggle<&R::gyro_propagation>(
      {.key = "rkhd.gyro_propagation", .label = "RKHD gyro propagation",
       .help = "the gyro carries the heading from step to step; off: the corrected compass alone"}));
  rows.push_back(rk<&R::gate_deg>({.key = "rkhd.gate_deg", .label = "RKHD gate", .unit = "deg",
                                   .help = "largest |corridor - corrected heading| for a step to be matched to a corridor",
                                   .min = 0.0, .max = 90.0, .min_open = true, .decimals = 1}));
  rows.push_back(rk<&R::corridor_sd_deg>({.key = "rkhd.corridor_sd_deg", .label = "RKHD corridor sd", .unit = "deg",
                                          .help = "how far walkers stray from a matched corridor's axis: the corridor's weight",
                                          .min = 0.0, .max = 45.0, .min_open = true, .decimals = 1}));
  rows.push_back(rk<&R::corridor_share>({.key = "rkhd.corridor_share", .label = "RKHD corridor share",
                                         .help = "prior probability that a straight leg follows a corridor (the rest cross halls at "
                                                 "any angle); 1: every leg within the gate takes its corridor",
                                         .min = 0.0, .max = 1.0, .decimals = 2}));
  rows.push_back(rk<&R::leg_sd_deg>({.key = "rkhd.leg_sd_deg", .label = "RKHD leg sd", .unit = "deg",
                                     .help = "spread of a leg's mean heading about its corridor (the walker's line, the "
                                             "compass's local error)",
                                     .min = 0.0, .max = 45.0, .min_open = true, .decimals = 1}));
  rows.push_back(rk<&R::nis_gate>({.key = "rkhd.nis_gate", .label = "RKHD NIS gate",
                                   .help = "largest normalised innovation squared of a measurement (9: 3 sigma)",
                                   .min = 0.0, .max = 1e4, .min_open = true, .decimals = 1}));
  rows.push_back(rk<&R::gyro_bias_prior_sd_dps>({.key = "rkhd.gyro_bias_prior_sd_dps", .label = "RKHD gyro bias sd",
                                                 .unit = "deg/s",
                                                 .help = "prior sd of the z-gyro's bias, a state it estimates; 0: no bias state",
                                                 .min = 0.0, .max = 10.0}));
  rows.push_back(rk<&R::pause_after_s>({.key = "rkhd.pause_after_s", .label = "RKHD pause after", .unit = "s",
                                        .help = "a step interval longer than this is a pause (the phone may turn in the hand)",
                                        .min = 0.0, .max = 600.0, .decimals = 1}));
  rows.push_back(rk<&R::pause_sd_deg>({.key = "rkhd.pause_sd_deg", .label = "RKHD pause sd", .unit = "deg/s^(1/2)",
                                       .help = "heading sd added per square-root second of a pause; 0: a pause changes nothing",
                                       .min = 0.0, .max = 90.0, .decimals = 1}));
  add_rkhd_advanced_rows(rows);
}

}  // namespace headway::parameter_rows
