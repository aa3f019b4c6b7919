// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The parameter table on the command line: every parameter's flag (`--mpf-particles N`), its help
// and its parsing, made from the table (core's parameter_table.hpp). The names the options had
// before the table gave every option one name are still accepted, with a warning.
#include <initializer_list>
#include <iosfwd>
#include <set>
#include <string>
#include <string_view>

#include "arguments.hpp"
#include "headway/pipeline/parameter_table.hpp"

namespace headway::cli {

/// The sections a command takes parameters of ("methods" for `headings`); empty: every section.
using Sections = std::initializer_list<std::string_view>;

/// The flags (without dashes) of the parameters of `sections`, their old names and the retired
/// options (which apply_parameter_flags refuses with the reason), for Arguments.
std::set<std::string> parameter_flags(Sections sections = {});

/// Sets on `p` every parameter of `sections` given on the command line (by its flag or an old
/// name: the old name is reported once on `warnings`). Throws UsageError("--flag: must be ...").
void apply_parameter_flags(const Arguments& a, Parameters& p, std::ostream& warnings, Sections sections = {});

/// The row a name given on the command line names: a key (`pdr.step_k`), a flag without its
/// dashes (`pdr-step-k`) or an old name (`step-k`, reported on `warnings`); nullptr for none.
/// Throws UsageError with the reason for a retired option (`rkhd.model`).
const ParameterRow* find_parameter_named(std::string_view name, std::ostream& warnings);

/// The help of the parameters of `sections`, grouped as the panel groups them: two lines each,
/// the flag with its value, unit, range and default, then the help. Without `all`, the advanced
/// ones are left out and a last line says that --help-all lists them.
std::string parameter_help(bool all, Sections sections = {});

/// `headway-cli parameters`: every parameter as a Markdown table (docs/cli.md's, generated) or as
/// JSON (key, flag, kind, unit, range, default, help).
int command_parameters(const std::vector<std::string>& args);

}  // namespace headway::cli
