// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/pipeline/method_registry.hpp"

#include <algorithm>
#include <deque>
#include <mutex>
#include <stdexcept>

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

// The brought methods' rows: their names are owned here (a deque: rows never move), the table is
// read from the evaluation's worker threads while the main thread may register one more.
constexpr std::size_t kMostBrought = 16;
constexpr std::uint32_t kBroughtColours[] = {0x8c564b, 0x17becf, 0x7f7f7f, 0xbcbd22, 0x393b79, 0x637939, 0x843c39, 0x3182bd};
struct BroughtRows {
  std::mutex lock;
  std::deque<std::string> names;
  std::deque<MethodInfo> rows;
};
BroughtRows& brought_rows() {
  static BroughtRows rows;
  return rows;
}
bool valid_brought_name(std::string_view name) {
  return !name.empty() && name.size() <= 32 && std::ranges::all_of(name, [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '-';
  });
}
}  // namespace

std::span<const MethodInfo> method_registry() { return kRegistry; }

const MethodInfo& method_info(Method m) {
  for (const MethodInfo& i : kRegistry) {
    if (i.id == m) return i;
  }
  BroughtRows& b = brought_rows();
  const std::lock_guard guard(b.lock);
  const auto k = static_cast<std::size_t>(m) - kMethodCount;
  if (is_brought(m) && k < b.rows.size()) return b.rows[k];
  throw std::invalid_argument("no method numbered " + std::to_string(static_cast<int>(m)));
}

namespace {
std::optional<Method> find_locked(const BroughtRows& b, std::string_view name) {
  for (const MethodInfo& i : b.rows) {
    if (i.name == name) return i.id;
  }
  return std::nullopt;
}
}  // namespace

std::optional<Method> find_brought_method(std::string_view name) {
  BroughtRows& b = brought_rows();
  const std::lock_guard guard(b.lock);
  return find_locked(b, name);
}

Method brought_method(std::string_view name) {
  if (!valid_brought_name(name)) {
    throw std::invalid_argument("'" + std::string(name) + "' cannot name a brought method: 1 to 32 letters, digits, '_', '.' or '-'");
  }
  for (const MethodInfo& i : kRegistry) {
    if (i.name == name) throw std::invalid_argument("'" + std::string(name) + "' is one of Headway's methods: bring a trajectory under another name");
  }
  BroughtRows& b = brought_rows();
  const std::lock_guard guard(b.lock);
  if (const std::optional<Method> m = find_locked(b, name)) return *m;
  if (b.rows.size() >= kMostBrought) throw std::invalid_argument("at most 16 brought methods");
  const std::string& owned = b.names.emplace_back(name);
  MethodInfo row;
  row.id = static_cast<Method>(kMethodCount + b.rows.size());
  row.name = owned;
  row.label = owned;
  row.rgb = kBroughtColours[b.rows.size() % std::size(kBroughtColours)];
  row.heading_source = false;
  b.rows.push_back(row);
  return row.id;
}

bool is_brought(Method m) { return static_cast<int>(m) >= static_cast<int>(kMethodCount); }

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
