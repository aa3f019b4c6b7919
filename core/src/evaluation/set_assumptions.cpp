// SPDX-License-Identifier: GPL-3.0-or-later
// What a walk-set evaluation assumed when it scored (set_tables.hpp): summary.json's
// "assumptions" and the line under summary.md's title.
#include "headway/evaluation/set_tables.hpp"

namespace headway {

nlohmann::json assumptions_json(const PdrOptions& pdr) {
  const bool start_set = pdr.start_x_m || pdr.start_y_m;
  return {{"start_position", start_set ? "given: pdr.start_x_m, pdr.start_y_m" : "given: the first truth point"},
          {"start_time", pdr.start_time_s ? "given: pdr.start_time_s" : "given: the first truth point's"},
          {"start_heading", "not given: the sensors' own (the heading source's at the first step)"},
          {"alignment", "none: no rotation, translation or scale fitted to the truth before scoring"},
          {"matching", "each truth point against the trajectory at its time, linear between steps"},
          {"floor", "not scored (one floor per walk)"}};
}

std::string assumptions_md(const PdrOptions& pdr) {
  const bool start_set = pdr.start_x_m || pdr.start_y_m;
  return std::string("Assumed: the start position given (") + (start_set ? "pdr.start_x_m, pdr.start_y_m" : "the first truth point") +
         ") and its time (" + (pdr.start_time_s ? "pdr.start_time_s" : "the first truth point's") +
         "); the start heading not given (the sensors' own); no alignment to the truth before scoring; each truth point "
         "matched to the trajectory at its time; floors not scored.\n\n";
}

}  // namespace headway
