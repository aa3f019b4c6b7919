// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/pipeline/method_registry.hpp"

namespace headway {
namespace {
constexpr MethodInfo kRegistry[] = {
    {Method::ohd, "ohd", "OHD (raw heading)", 0xd62728, true, false, true, &Analysis::ohd},
    {Method::ghd, "ghd", "GHD (map-snapped)", 0x1f77b4, true, false, true, &Analysis::ghd},
    {Method::lhd, "lhd", "LHD (least squares)", 0x2ca02c, true, false, true, &Analysis::lhd},
    {Method::khd, "khd", "KHD (Kalman filter)", 0xe359ad, true, false, true, &Analysis::khd},
    {Method::rkhd, "rkhd", "RKHD (robust, Headway's)", 0xff7f0e, false, false, true, &Analysis::rkhd},
    {Method::mpf, "mpf", "MPF (map-matched, Headway's)", 0x9467bd, false, true, false, &Analysis::mpf},
};
static_assert(std::size(kRegistry) == kMethodCount, "a row for every method");
}  // namespace

std::span<const MethodInfo> method_registry() { return kRegistry; }

const MethodInfo& method_info(Method m) {
  for (const MethodInfo& i : kRegistry) {
    if (i.id == m) return i;
  }
  return kRegistry[0];  // unreachable: every enumerator has a row (the static_assert and the registry test)
}

std::vector<Method> paper_methods() {
  std::vector<Method> out;
  for (const MethodInfo& i : kRegistry) {
    if (i.paper) out.push_back(i.id);
  }
  return out;
}

std::string method_names(bool heading_sources_only) {
  std::string out;
  for (const MethodInfo& i : kRegistry) {
    if (heading_sources_only && !i.heading_source) continue;
    out += (out.empty() ? "" : ", ") + std::string(i.name);
  }
  return out;
}

}  // namespace headway
