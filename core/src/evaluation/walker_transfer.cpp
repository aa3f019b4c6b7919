// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/evaluation/walker_transfer.hpp"

#include <cmath>

#include "headway/base/angles.hpp"
#include "headway/evaluation/set_statistics.hpp"
#include "headway/evaluation/set_tables.hpp"

namespace headway {

std::optional<StraightLegFit> fit_step_k_on_straight_legs(const Recording& rec, const PdrResult& pdr, double k_used,
                                                          const StraightLegOptions& o) {
  StraightLegFit fit;
  std::size_t s = 0;
  for (std::size_t i = 0; i + 1 < rec.truth.size(); ++i) {
    const TruthPoint &a = rec.truth[i], &b = rec.truth[i + 1];
    const double truth_m = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
    while (s < pdr.steps.size() && pdr.steps[s].t_s <= a.t_s) ++s;
    double path_m = 0.0, east_m = 0.0, north_m = 0.0;
    for (std::size_t k = s; k < pdr.steps.size() && pdr.steps[k].t_s <= b.t_s; ++k) {
      const Step& st = pdr.steps[k];
      path_m += st.length_m;
      east_m += st.length_m * std::sin(deg_to_rad(st.gyro_yaw_deg));
      north_m += st.length_m * std::cos(deg_to_rad(st.gyro_yaw_deg));
    }
    if (truth_m < o.min_leg_m || !(path_m > 0.0)) continue;
    if (std::hypot(east_m, north_m) < o.min_straightness * path_m) continue;
    fit.truth_m += truth_m;
    fit.pdr_m += path_m;
    ++fit.legs;
  }
  if (fit.truth_m < o.min_total_m || !(fit.pdr_m > 0.0)) return std::nullopt;
  fit.step_k = k_used * fit.truth_m / fit.pdr_m;
  return fit;
}

std::vector<TransferredStepK> step_k_from_other_walks(const std::vector<WalkEntry>& walks,
                                                      const std::vector<std::optional<StraightLegFit>>& fits,
                                                      const std::string& walker_column, const std::string& group_column) {
  std::vector<TransferredStepK> out(walks.size());
  for (std::size_t w = 0; w < walks.size(); ++w) {
    const std::string walker = fold_of(walks[w], walker_column), group = fold_of(walks[w], group_column);
    std::vector<double> k;
    for (std::size_t v = 0; v < walks.size() && v < fits.size(); ++v) {
      if (!fits[v] || fold_of(walks[v], walker_column) != walker || fold_of(walks[v], group_column) == group) continue;
      k.push_back(fits[v]->step_k);
    }
    out[w].from_walks = k.size();
    if (!k.empty()) out[w].step_k = median(std::move(k));
  }
  return out;
}

}  // namespace headway
