// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The teaching panel's text: what the chain did at one step, section by section, each with the
// paper's equation and the step's own numbers in it.
#include <QString>

#include "headway/teaching/step_explanation.hpp"

namespace headway::widgets {

/// `mpf`: the options MPF ran with (its heading source and resampling threshold in the MPF section).
QString step_explanation_html(const StepExplanation& e, const MpfOptions* mpf = nullptr);

}  // namespace headway::widgets
