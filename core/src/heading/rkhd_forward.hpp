// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// RKHD's forward filter one step at a time: each step's inputs (the gyro's rotation, the process
// and compass variances, whether the compass is usable) and its prediction and updates. The whole
// walk's passes (heading_smoother.cpp) and the real-time filter (RobustHeadingFilter) both run these.
#include <optional>
#include <span>
#include <vector>

#include "rkhd_legs.hpp"

namespace headway::rkhd {

// The compass's jitter estimated from the walk so far: the last straight steps' change of the
// compass against the gyro's.
struct JitterEstimate {
  std::vector<double> samples, scratch;
  std::size_t next = 0;
  double var = 0.0;  ///< the estimate, deg² (the option's until there are 10 samples)
};
JitterEstimate jitter_start(const RobustHeadingOptions& o);

// Entry i of `in` (whose vectors hold at least i + 1 entries) from the steps up to i; `yaw` and `t`
// empty or as long as `xi`; `turning` holds at least i + 1.
void step_input(std::size_t i, std::span<const double> xi, std::span<const double> sgyr, std::span<const double> yaw,
                std::span<const double> t, const std::vector<bool>& turning, const RobustHeadingOptions& o,
                JitterEstimate& jitter, StepInputs& in);
// Entry i of `in` made the compass alone's (rkhd.gyro_propagation off): no rotation, a free heading.
void without_gyro(std::size_t i, StepInputs& in);
// Makes `in` hold n entries (their values set by step_input).
void size_inputs(std::size_t n, const RobustHeadingOptions& o, StepInputs& in);

// The turn test at `step` (robust_turning_steps), `in_turn` its hysteresis carried from the step
// before; in real time `s` needs to hold the steps up to `step` only.
bool turn_test(std::span<const double> s, std::size_t step, const RobustHeadingOptions& o, bool& in_turn);

struct ForwardState {
  StateVec x;
  StateMat p;
  bool compass_seen = false;
};
// The state before the first step: the heading at the first compass reading, nothing known of it.
ForwardState forward_start(double first_xi_deg, const RobustHeadingOptions& o, bool heading_terms);
// Makes `f` hold n steps and zeroes its counts.
void size_pass(std::size_t n, Pass& f);
// Step i: the gyro's prediction, the compass's update and the corridor's (the step's `assigned`
// corridor offline; nullptr in real time: the nearest within the gate on the predicted heading),
// into f's entries i.
void forward_step(std::size_t i, double xi_deg, std::span<const double> directions, bool turning, const StepInputs& in,
                  const std::optional<double>* assigned, const RobustHeadingOptions& o, bool heading_terms,
                  ForwardState& s, Pass& f);

}  // namespace headway::rkhd
