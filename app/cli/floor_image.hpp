// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The plan's floor image for the figures, found relative to the plan (or project) file.
#include <QImage>
#include <optional>
#include <string>

#include "headway/plan/plan.hpp"

namespace headway::cli {

/// The image, or a null image (with a warning on standard error) when it cannot be read.
QImage load_floor_image(const std::optional<Plan>& plan, const std::string& relative_to_file);

}  // namespace headway::cli
