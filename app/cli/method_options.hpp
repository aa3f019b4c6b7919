// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The heading-method options shared by `run` and `headings`, and the columns both write.
#include <nlohmann/json.hpp>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "headway/pipeline/analysis.hpp"
#include "headway/heading/heading_methods.hpp"
#include "headway/pdr/pdr.hpp"

namespace headway::cli {

/// The options of the paper's methods (the parameter table's section methods) and --directions.
std::set<std::string> method_option_names();
/// Their help: --directions and every parameter of the section methods.
std::string method_options_help();

HeadingMethodOptions method_options(const Arguments& a);

/// --directions as a validated list, or nullopt when not given.
std::optional<std::vector<double>> directions_option(const Arguments& a);

/// The positions of the four methods, in the order ohd, ghd, lhd, khd.
using MethodTracks = std::array<const Track*, 4>;

/// "turning,ohd_deg,ghd_deg,lhd_deg,khd_deg,lhd_delta_deg,khd_delta_deg"
std::string method_heading_header();
std::string method_heading_cells(const HeadingMethodsResult& r, std::size_t i);
/// "x_ohd_m,y_ohd_m,...,x_khd_m,y_khd_m"
std::string method_position_header();
std::string method_position_cells(const MethodTracks& t, std::size_t i);

/// RKHD's columns, after the paper's four: "rkhd_deg,rkhd_delta_deg" and, with positions,
/// ",x_rkhd_m,y_rkhd_m".
std::string rkhd_header(bool with_positions);
std::string rkhd_cells(const RobustHeadingResult& r, const Track* positions, std::size_t i);
nlohmann::json describe_rkhd(const RobustHeadingResult& r);

/// MPF's columns, after RKHD's: "mpf_deg,x_mpf_m,y_mpf_m,mpf_alive,mpf_ess,mpf_resampled,mpf_recovery"
/// (written only where MPF ran).
std::string mpf_header();
std::string mpf_cells(const Analysis& a, std::size_t i);
/// summary.json's "mpf": whether it ran (and why not), its options, and what the filter did.
nlohmann::json describe_mpf(const Analysis& a);

/// kf_trace.csv: one row per Kalman update.
std::string kf_trace_csv(const HeadingMethodsResult& r);
/// rkhd_trace.csv: RKHD's single filter at every step, its state [h, A…E] and the diagonal of P.
std::string rkhd_trace_csv(const RobustHeadingResult& r);

/// What summary.json and the command line say where an error statistic has no value to average
/// (no truth point after the start), instead of a 0.00 that would read like a result.
inline constexpr const char* kNothingToAverage = "no truth point after the start: nothing to average";

/// summary.json's "methods" (position errors against the truth, heading errors per segment and
/// per direction) and "segments".
nlohmann::json describe_methods(const Analysis& a);
nlohmann::json describe_segments(const HeadingMethodsResult& r);
/// summary.json's "options": the corridor directions the methods used (the parameters are under
/// "parameters", every one under its key).
nlohmann::json describe_options(std::span<const double> directions);

}  // namespace headway::cli
