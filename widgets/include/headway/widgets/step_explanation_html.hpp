#pragma once
// The teaching panel's text: what the chain did at one step, section by section, each with the
// paper's equation and the step's own numbers in it.
#include <QString>

#include "headway/teaching/step_explanation.hpp"

namespace headway::widgets {

QString step_explanation_html(const StepExplanation& e);

}  // namespace headway::widgets
