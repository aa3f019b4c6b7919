// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Drawing a floor plan from its geometry: corridors as floor with walls, on a metric grid.
#include <QImage>

#include "headway/plan/plan.hpp"

namespace headway::widgets {

struct PlanImageOptions {
  double pixels_per_metre = 10.0;
  double margin_m = 5.0;
  double corridor_width_m = 2.4;
};

struct PlanImage {
  QImage image;
  FloorImage placement;  ///< how the image sits in the plan (path left empty)
};

/// Renders the plan's corridors; no text, so the pixels do not depend on installed fonts.
PlanImage render_plan_image(const Plan& plan, const PlanImageOptions& options = {});

}  // namespace headway::widgets
