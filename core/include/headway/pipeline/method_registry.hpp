// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The methods as data: one row per heading method, in the order every table, CSV, summary, plot
// and legend lists them: its name, label, colour, whether it is one of the paper's four, what it
// needs to run, and where an analysis keeps its result. Adding a method is one row here, its
// enumerator in Method, and its implementation.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "headway/pipeline/analysis.hpp"

namespace headway {

struct MethodInfo {
  Method id = Method::ohd;
  std::string_view name;   ///< "rkhd": the CLI's, the project's and the CSV columns' name
  std::string_view label;  ///< "RKHD (robust, Headway's)": legends and table headers
  std::uint32_t rgb = 0;   ///< its colour in every plot, 0xRRGGBB (the paper's Figure 9 for its four)
  bool paper = false;      ///< one of the paper's four (OHD, GHD, LHD, KHD)
  bool needs_walls = false;  ///< runs only where the plan has walls (outlines); every method needs corridors
  bool heading_source = true;  ///< a heading MPF's particles can walk
  MethodResult Analysis::*result = nullptr;  ///< where an analysis keeps its result
};

/// Every method of Headway's own, in kMethods order (not the brought ones).
std::span<const MethodInfo> method_registry();
/// Headway's method's row, or a brought method's (brought_method).
const MethodInfo& method_info(Method m);
/// The methods that are (paper) or are not (Headway's own) the paper's four, in order.
std::vector<Method> paper_methods();
/// "ohd, ghd, lhd, khd, rkhd, mpf": the names, for messages; only heading sources if asked.
std::string method_names(bool heading_sources_only = false);

/// A method brought from outside: the trajectories another program wrote (`evaluate --trajectory
/// NAME=PATTERN`, a manifest's `trajectory_NAME` column), scored and drawn beside Headway's own.
/// Its Method value lies past Headway's (kMethodCount and on), so that every table, figure and
/// legend finds its name and colour through method_info as for any method. Registered once per
/// process by name (the same name gives the same value); its label is its name, its colour the
/// next of a palette apart from Headway's. Throws std::invalid_argument for a name that is not 1 to
/// 32 of [A-Za-z0-9_.-], that is one of Headway's methods, or past the 16th brought.
Method brought_method(std::string_view name);
/// A brought method's value, when that name was registered.
std::optional<Method> find_brought_method(std::string_view name);
bool is_brought(Method m);

}  // namespace headway
