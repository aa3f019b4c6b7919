// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The parameter table: every option of an analysis (Parameters) declared once, with its key, unit,
// range, kind, one-line help and place in the panel, and access to its field. The command line
// (flags and --help), `evaluate --sweep`, the project file, summary.json, the GUI's parameter panel
// and the option tables of the docs are all made from it; defaults live only in the options
// structs' initialisers. Rules that tie two options together stay in their stage's validate().
//
// A key is "section.name" (`mpf.length_scale_sd`): the section is the project file's and
// summary.json's object (pdr, methods, rkhd, mpf), the name the option's, units in the name where
// the value has one. Its flag is the key with dots and underscores as dashes
// (`--mpf-length-scale-sd`).
#include <nlohmann/json.hpp>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "headway/pipeline/analysis.hpp"

namespace headway {

enum class ParameterKind {
  number,   ///< a finite real number in the row's range
  integer,  ///< a whole number in the row's range
  choice,   ///< one of the row's choices, by name
  toggle,   ///< on or off (true or false in JSON)
};

/// A parameter's value: unset (an optional parameter left to its automatic value: "auto" on the
/// command line, null in JSON), a number (integers too), a choice's name, or a switch.
using ParameterValue = std::variant<std::monostate, double, std::string, bool>;

/// What is wrong with a value, without the parameter's name (the caller says the name the user
/// wrote: a flag, a key, a panel label).
class ParameterError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct ParameterRow {
  std::string_view key{};  ///< "mpf.length_scale_sd"
  std::string_view label{};  ///< the panel's short label: "MPF scale sd"
  std::string_view unit{};  ///< "deg", "m", "s", "deg/s", ...; empty: a pure number
  std::string_view help{};  ///< one line: what it is, what 0 or off means
  std::string_view group{};  ///< the panel's group (kGroup* below)
  bool advanced = false;   ///< folded in the panel, listed by --help-all only
  double min = 0.0, max = 0.0;  ///< number and integer: the range
  bool min_open = false, max_open = false;  ///< the range excludes that end
  bool optional = false;   ///< may be unset (automatic)
  std::vector<std::string_view> choices{};  ///< choice: the names, in the panel's order
  int decimals = 2;        ///< number: the panel's precision
  ParameterKind kind = ParameterKind::number;
  ParameterValue (*get)(const Parameters&) = nullptr;
  void (*set)(Parameters&, const ParameterValue&) = nullptr;  ///< the value already checked
};

inline constexpr std::string_view kGroupPdr = "Steps and step length";
inline constexpr std::string_view kGroupHeading = "Heading source";
inline constexpr std::string_view kGroupStart = "Start";
inline constexpr std::string_view kGroupPaper = "Paper's methods (GHD, LHD, KHD)";
inline constexpr std::string_view kGroupRkhd = "RKHD";
inline constexpr std::string_view kGroupMpf = "MPF";

/// Every parameter, in the panel's and the docs' order.
std::span<const ParameterRow> parameter_table();
/// The row of a key ("mpf.particles"), of a flag without its dashes ("mpf-particles"); nullptr.
const ParameterRow* find_parameter(std::string_view key);
const ParameterRow* find_parameter_by_flag(std::string_view flag);
/// "mpf-length-scale-sd": the key with dots and underscores as dashes (no leading dashes).
std::string flag_name(const ParameterRow& row);
/// "mpf": the part of the key before its dot.
std::string_view section_of(const ParameterRow& row);
/// "length_scale_sd": the part of the key after its dot.
std::string_view name_of(const ParameterRow& row);

/// The value as the command line takes it and the docs show it: "0.38", "1000", "rkhd", "on",
/// "auto". Numbers in the shortest form that reads back to the same double.
std::string parameter_text(const ParameterRow& row, const ParameterValue& value);
/// The row's default (from Parameters{}), as text.
std::string default_text(const ParameterRow& row);
/// What the row takes: "0 to 1", "(0, 2]", "whole number, 1 to 1000000", "ohd|ghd|lhd|khd|rkhd",
/// "on|off"; ", or auto" where optional.
std::string range_text(const ParameterRow& row);

/// A value read from text: a number, a whole number, one of the choices, on|off (also true|false,
/// 1|0), or "auto" where optional. Throws ParameterError saying what the row takes.
ParameterValue parse_parameter(const ParameterRow& row, std::string_view text);
/// Throws ParameterError when `value` is not of the row's kind or outside its range.
void check_parameter(const ParameterRow& row, const ParameterValue& value);
/// check_parameter, then sets the field.
void set_parameter(const ParameterRow& row, Parameters& p, const ParameterValue& value);

/// {"pdr": {...}, "methods": {...}, "rkhd": {...}, "mpf": {...}}: every parameter under its key,
/// numbers as JSON numbers, unset ones null.
nlohmann::json parameters_to_json(const Parameters& p);
/// The parameters present in `j` (the same shape) set on `p`; absent ones keep `p`'s value.
/// Throws ParameterError("mpf.particles: must be ...") for a bad value, a section that is not an
/// object, or a name no row has.
void parameters_from_json(const nlohmann::json& j, Parameters& p);

/// Every parameter of one section checked against its row (the stage's own validate() then checks
/// the rules that tie options together). Throws ParameterError naming the key.
void check_section(const Parameters& p, std::string_view section);

}  // namespace headway
