// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Moving results into a plan's frame: headings measured from the plan's up instead of north, and
// geodetic truth (east/north) rotated to the plan's axes. Planar truth is already in the plan frame.
#include "headway/pdr/pdr.hpp"
#include "headway/io/recording.hpp"

namespace headway {

/// ξ_plan = wrap360(ξ − up_azimuth) for every step; geodetic truth rotated by the same angle.
void move_to_plan_frame(double up_azimuth_deg, Recording& rec, PdrResult& pdr);

}  // namespace headway
