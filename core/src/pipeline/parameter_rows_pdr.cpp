// SPDX-License-Identifier: GPL-3.0-or-later
// The parameter table's rows of the PDR chain (section pdr) and of the paper's heading methods
// (section methods).
#include "parameter_rows.hpp"

namespace headway::parameter_rows {
namespace {
using P = Parameters;
using D = StepDetectionOptions;

ParameterValue get_step_length_model(const P& p) { return std::string(to_string(p.pdr.step_length_model)); }
void set_step_length_model(P& p, const ParameterValue& v) {
  p.pdr.step_length_model = *parse_step_length_model(std::get<std::string>(v));
}
ParameterValue get_heading_source(const P& p) {
  return p.pdr.heading_source ? ParameterValue(std::string(to_string(*p.pdr.heading_source))) : ParameterValue();
}
void set_heading_source(P& p, const ParameterValue& v) {
  p.pdr.heading_source = std::holds_alternative<std::string>(v) ? parse_heading_source(std::get<std::string>(v)) : std::nullopt;
}
// The step detector's rows (advanced).
void add_detection_rows(std::vector<ParameterRow>& rows) {
  rows.push_back(number<&P::pdr, &PdrOptions::detection, &D::lowpass_cutoff_hz>(
      {.key = "pdr.lowpass_cutoff_hz", .label = "Low-pass cut-off", .unit = "Hz",
       .help = "cut-off of the FIR low-pass applied to the acceleration magnitude before step detection",
       .group = kGroupPdr, .advanced = true, .min = 0.0, .max = 50.0, .min_open = true, .decimals = 1}));
  rows.push_back(number<&P::pdr, &PdrOptions::detection, &D::lowpass_length_s>(
      {.key = "pdr.lowpass_length_s", .label = "Low-pass length", .unit = "s",
       .help = "length of that FIR filter (its taps: length times the sample rate, odd)",
       .group = kGroupPdr, .advanced = true, .min = 0.0, .max = 10.0, .min_open = true}));
  rows.push_back(number<&P::pdr, &PdrOptions::detection, &D::min_amplitude_mps2>(
      {.key = "pdr.min_step_amplitude_mps2", .label = "Least step amplitude", .unit = "m/s^2",
       .help = "least peak-to-valley swing of the filtered acceleration for a step to be detected",
       .group = kGroupPdr, .advanced = true, .min = 0.0, .max = 50.0}));
  rows.push_back(number<&P::pdr, &PdrOptions::detection, &D::min_period_s>(
      {.key = "pdr.min_step_period_s", .label = "Shortest step", .unit = "s",
       .help = "least time from a step's first valley to its closing valley",
       .group = kGroupPdr, .advanced = true, .min = 0.0, .max = 5.0, .min_open = true}));
  rows.push_back(number<&P::pdr, &PdrOptions::detection, &D::max_period_s>(
      {.key = "pdr.max_step_period_s", .label = "Longest step", .unit = "s",
       .help = "most time from a step's first valley to its closing valley",
       .group = kGroupPdr, .advanced = true, .min = 0.0, .max = 10.0, .min_open = true}));
}
}  // namespace

void add_pdr_rows(std::vector<ParameterRow>& rows) {
  rows.push_back(choice({.key = "pdr.step_length_model", .label = "Step length model",
                         .help = "excursion: K ((amax - amin) (T/T0)^2)^(1/4), T the step's period, T0 0.5 s; "
                                 "weinberg (the paper's): K (amax - amin)^(1/4)",
                         .group = kGroupPdr, .choices = {"excursion", "weinberg"}},
                        get_step_length_model, set_step_length_model));
  rows.push_back(number<&P::pdr, &PdrOptions::step_k>(
      {.key = "pdr.step_k", .label = "Step length K", .unit = "m/(m/s^2)^(1/4)",
       .help = "K of the step length model: the length of a stride of 1 m/s^2 amplitude and half a second",
       .group = kGroupPdr, .min = 0.0, .max = 2.0, .min_open = true, .decimals = 3}));
  rows.push_back(number<&P::pdr, &PdrOptions::min_stride_amplitude_ratio>(
      {.key = "pdr.min_stride_amplitude_ratio", .label = "Least stride amplitude",
       .help = "a step below this fraction of the walk's median amplitude is no stride and walks no distance "
               "(a shuffle on the spot, a sway while standing); 0: every step is a stride",
       .group = kGroupPdr, .min = 0.0, .max = 1.0, .max_open = true}));
  rows.push_back(number<&P::pdr, &PdrOptions::stride_ramp>(
      {.key = "pdr.stride_ramp", .label = "Stride ramp",
       .help = "a step within this much of the least stride amplitude (fractions of the median) walks part of its "
               "length, none at the threshold less it to all at the threshold plus it; 0: a hard threshold",
       .group = kGroupPdr, .min = 0.0, .max = 1.0, .max_open = true}));
  rows.push_back(number<&P::pdr, &PdrOptions::min_stride_period_ratio>(
      {.key = "pdr.min_stride_period_ratio", .label = "Least stride period",
       .help = "a step whose period, or the next step's, is below this fraction of the median period of the 61 "
               "strides around it is no stride (feet hurried while turning on the spot); 0: off",
       .group = kGroupPdr, .min = 0.0, .max = 1.0, .max_open = true}));
  rows.push_back(toggle<&P::pdr, &PdrOptions::real_time>(
      {.key = "pdr.real_time", .label = "Real-time strides",
       .help = "as a live walk is analysed: each step judged a stride by the steps up to it (the medians so far, "
               "a hurried step's neighbour the step before), the grid's rate from the first 65 accelerometer samples",
       .group = kGroupPdr, .advanced = true}));
  add_detection_rows(rows);
  rows.push_back(choice({.key = "pdr.heading_source", .label = "Heading source",
                         .help = "where the raw heading comes from: the phone's own orientation, the tilt-compensated "
                                 "compass, or gyro and compass fused by eq. 6; auto: device where the log has it, else fused",
                         .group = kGroupHeading, .optional = true, .choices = {"device", "compass", "fused"}},
                        get_heading_source, set_heading_source));
  rows.push_back(number<&P::pdr, &PdrOptions::declination_deg>(
      {.key = "pdr.declination_deg", .label = "Declination", .unit = "deg",
       .help = "magnetic declination added to the magnetic headings, east positive",
       .group = kGroupHeading, .min = -180.0, .max = 180.0}));
  rows.push_back(number<&P::pdr, &PdrOptions::fusion_weight>(
      {.key = "pdr.fusion_weight", .label = "Fusion weight W",
       .help = "W of eq. 6: the compass's weight per sample of the IMU grid in the fused heading",
       .group = kGroupHeading, .min = 0.0, .max = 1.0, .decimals = 3}));
  rows.push_back(number<&P::pdr, &PdrOptions::gravity_window_s>(
      {.key = "pdr.gravity_window_s", .label = "Gravity window", .unit = "s",
       .help = "averaging window of the gravity estimate that levels the phone",
       .group = kGroupHeading, .advanced = true, .min = 0.0, .max = 10.0, .min_open = true}));
  rows.push_back(number<&P::pdr, &PdrOptions::longest_gap_s>(
      {.key = "pdr.longest_gap_s", .label = "Longest clock gap", .unit = "s",
       .help = "a sensor whose clock has no sample for longer than this splits the recording there and the longest "
               "part is analysed (a logger paused, a clock that jumped); shorter gaps are interpolated across",
       .group = kGroupPdr, .advanced = true, .min = 1.0, .max = 86400.0, .decimals = 1}));
  rows.push_back(optional_number<&P::pdr, &PdrOptions::start_x_m>(
      {.key = "pdr.start_x_m", .label = "Start x", .unit = "m",
       .help = "start position's x in the plan's frame; auto: the first truth point's (else 0)",
       .group = kGroupStart, .advanced = true, .min = -1e7, .max = 1e7, .decimals = 3}));
  rows.push_back(optional_number<&P::pdr, &PdrOptions::start_y_m>(
      {.key = "pdr.start_y_m", .label = "Start y", .unit = "m",
       .help = "start position's y in the plan's frame; auto: the first truth point's (else 0)",
       .group = kGroupStart, .advanced = true, .min = -1e7, .max = 1e7, .decimals = 3}));
  rows.push_back(optional_number<&P::pdr, &PdrOptions::start_time_s>(
      {.key = "pdr.start_time_s", .label = "Start time", .unit = "s",
       .help = "start time on the recording's clock: steps before it are not walked; auto: the first truth point's",
       .group = kGroupStart, .advanced = true, .min = -1e12, .max = 1e12, .decimals = 3}));
}

void add_paper_rows(std::vector<ParameterRow>& rows) {
  using M = HeadingMethodOptions;
  rows.push_back(number<&P::methods, &M::turn_threshold_deg>(
      {.key = "methods.turn_threshold_deg", .label = "Turn threshold T", .unit = "deg",
       .help = "T of eq. 7: a step turns when its accumulated z-gyro |SGyr| exceeds T (the paper: 10)",
       .group = kGroupPaper, .min = 0.0, .max = 180.0, .decimals = 1}));
  rows.push_back(integer<&P::methods, &M::train_steps>(
      {.key = "methods.train_steps", .label = "Training steps N",
       .help = "N: the straight steps of each segment that LHD and KHD train on (the paper: 10)",
       .group = kGroupPaper, .min = 1.0, .max = 1000.0}));
  rows.push_back(number<&P::methods, &M::gate_deg>(
      {.key = "methods.gate_deg", .label = "Gate G", .unit = "deg",
       .help = "G: a segment is fitted when its mean heading is within G of a corridor direction",
       .group = kGroupPaper, .min = 0.0, .max = 180.0, .min_open = true, .decimals = 1}));
  rows.push_back(number<&P::methods, &M::kf_p0>(
      {.key = "methods.kf_p0", .label = "Kalman p0", .unit = "deg^2",
       .help = "KHD's initial covariance diagonal (the paper: 1000)",
       .group = kGroupPaper, .min = 0.0, .max = 1e9, .min_open = true, .decimals = 4}));
  rows.push_back(number<&P::methods, &M::kf_q>(
      {.key = "methods.kf_q", .label = "Kalman q", .unit = "deg^2",
       .help = "KHD's process noise per update (the paper: 1e-4)",
       .group = kGroupPaper, .min = 0.0, .max = 1e6, .decimals = 6}));
  rows.push_back(number<&P::methods, &M::kf_r>(
      {.key = "methods.kf_r", .label = "Kalman r", .unit = "deg^2",
       .help = "KHD's measurement noise (the paper: 1e-4)",
       .group = kGroupPaper, .min = 0.0, .max = 1e6, .min_open = true, .decimals = 6}));
}

}  // namespace headway::parameter_rows
