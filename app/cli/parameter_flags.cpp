// SPDX-License-Identifier: GPL-3.0-or-later
#include "parameter_flags.hpp"

#include <algorithm>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

namespace headway::cli {
namespace {

/// The names options had before each took its key's (`--step-k` for `--pdr-step-k`).
struct OldName {
  const char* flag;
  const char* key;
};
constexpr OldName kOldNames[] = {
    {"step-k", "pdr.step_k"},
    {"step-length-model", "pdr.step_length_model"},
    {"min-stride-amplitude", "pdr.min_stride_amplitude_ratio"},
    {"stride-ramp", "pdr.stride_ramp"},
    {"min-stride-period", "pdr.min_stride_period_ratio"},
    {"heading-source", "pdr.heading_source"},
    {"declination", "pdr.declination_deg"},
    {"fusion-weight", "pdr.fusion_weight"},
    {"start-time", "pdr.start_time_s"},
    {"turn-threshold", "methods.turn_threshold_deg"},
    {"train-steps", "methods.train_steps"},
    {"gate", "methods.gate_deg"},
    {"kf-p0", "methods.kf_p0"},
    {"kf-q", "methods.kf_q"},
    {"kf-r", "methods.kf_r"},
    {"rkhd-gyro", "rkhd.gyro_propagation"},
    {"rkhd-gate", "rkhd.gate_deg"},
    {"rkhd-corridor-sd", "rkhd.corridor_sd_deg"},
    {"rkhd-pause-sd", "rkhd.pause_sd_deg"},
    {"rkhd-pause-after", "rkhd.pause_after_s"},
    {"rkhd-gyro-bias-sd", "rkhd.gyro_bias_prior_sd_dps"},
    {"mpf", "mpf.enabled"},
    {"mpf-heading", "mpf.heading_source"},
    {"mpf-heading-offset-sd", "mpf.heading_offset_sd_deg"},
    {"mpf-heading-drift-sd", "mpf.heading_drift_sd_deg"},
    {"mpf-alternative", "mpf.alternative_source"},
};
/// `--start X,Y`, once the start's two coordinates; now --pdr-start-x-m and --pdr-start-y-m.
constexpr const char* kOldStart = "start";

/// Options that no longer exist (RKHD's rule-based model and the options only it read): given, they
/// are an error that says why and what to do, not an unknown option.
struct RetiredOption {
  const char* flag;
  const char* key;
  const char* message;
};
constexpr const char* kRulesOption =
    "an option of RKHD's rule-based model, which was retired (the filter is RKHD); drop the option";
constexpr RetiredOption kRetired[] = {
    {"rkhd-model", "rkhd.model", "RKHD's rule-based model was retired (the filter is RKHD); drop the option"},
    {"rkhd-settle-steps", "rkhd.settle_steps", kRulesOption},
    {"rkhd-support-sd-deg", "rkhd.support_sd_deg", kRulesOption},
    {"rkhd-disturbance-run", "rkhd.disturbance_run", kRulesOption},
    {"rkhd-inflation", "rkhd.inflation", kRulesOption},
    {"rkhd-compass-rejections-reset", "rkhd.compass_rejections_reset", kRulesOption},
    {"rkhd-compass-sd-unsupported-deg", "rkhd.compass_sd_unsupported_deg", kRulesOption},
};
constexpr std::string_view kRetiredSection = "rkhd";

bool retired_in_sections(Sections sections) {
  return sections.size() == 0 || std::find(sections.begin(), sections.end(), kRetiredSection) != sections.end();
}

bool in_sections(const ParameterRow& row, Sections sections) {
  return sections.size() == 0 || std::find(sections.begin(), sections.end(), section_of(row)) != sections.end();
}

// Once per old name and program run (evaluate reads the command line once per grid point).
void warn_old_name(std::ostream& warnings, const std::string& old_flag, const std::string& now) {
  static std::set<std::string> warned;
  if (warned.insert(old_flag).second) warnings << "warning: --" << old_flag << " is now " << now << " (the old name still works)\n";
}

void set_from_flag(const ParameterRow& row, Parameters& p, const std::string& text, const std::string& flag) {
  try {
    set_parameter(row, p, parse_parameter(row, text));
  } catch (const ParameterError& e) {
    throw UsageError("--" + flag + ": " + e.what());
  }
}

// `text` in lines of at most `width` characters, each after `indent`.
std::string wrapped(const std::string& text, const std::string& indent, std::size_t width) {
  std::string out, line;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    if (!line.empty() && indent.size() + line.size() + 1 + word.size() > width) {
      out += indent + line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    start = end + 1;
  }
  if (!line.empty()) out += indent + line + "\n";
  return out;
}

std::string metavar(const ParameterRow& row) {
  switch (row.kind) {
    case ParameterKind::toggle: return "on|off";
    case ParameterKind::choice: {
      std::string names;
      for (std::string_view c : row.choices) names += (names.empty() ? "" : "|") + std::string(c);
      return row.optional ? names + "|auto" : names;
    }
    case ParameterKind::integer: return "N";
    case ParameterKind::number: break;
  }
  return "X";
}
}  // namespace

std::set<std::string> parameter_flags(Sections sections) {
  std::set<std::string> out;
  for (const ParameterRow& row : parameter_table()) {
    if (in_sections(row, sections)) out.insert(flag_name(row));
  }
  for (const OldName& o : kOldNames) {
    if (in_sections(*find_parameter(o.key), sections)) out.insert(o.flag);
  }
  if (in_sections(*find_parameter("pdr.start_x_m"), sections)) out.insert(kOldStart);
  if (retired_in_sections(sections)) {
    for (const RetiredOption& r : kRetired) out.insert(r.flag);
  }
  return out;
}

void apply_parameter_flags(const Arguments& a, Parameters& p, std::ostream& warnings, Sections sections) {
  if (retired_in_sections(sections)) {
    for (const RetiredOption& r : kRetired) {
      if (a.has(r.flag)) throw UsageError("--" + std::string(r.flag) + ": " + r.message);
    }
  }
  for (const OldName& o : kOldNames) {
    const ParameterRow& row = *find_parameter(o.key);
    if (!in_sections(row, sections) || !a.has(o.flag)) continue;
    const std::string now = "--" + flag_name(row);
    if (a.has(flag_name(row))) throw UsageError("--" + std::string(o.flag) + " and " + now + " are one option: give one");
    warn_old_name(warnings, o.flag, now);
    set_from_flag(row, p, *a.get(o.flag), o.flag);
  }
  if (in_sections(*find_parameter("pdr.start_x_m"), sections) && a.has(kOldStart)) {
    warn_old_name(warnings, kOldStart, "--pdr-start-x-m X --pdr-start-y-m Y");
    const auto xy = a.pair(kOldStart);
    p.pdr.start_x_m = xy->first;
    p.pdr.start_y_m = xy->second;
  }
  for (const ParameterRow& row : parameter_table()) {
    const std::string flag = flag_name(row);
    if (in_sections(row, sections) && a.has(flag)) set_from_flag(row, p, *a.get(flag), flag);
  }
}

const ParameterRow* find_parameter_named(std::string_view name, std::ostream& warnings) {
  if (const ParameterRow* row = find_parameter(name)) return row;
  if (const ParameterRow* row = find_parameter_by_flag(name)) return row;
  for (const RetiredOption& r : kRetired) {
    if (name == r.flag || name == r.key) throw UsageError(std::string(name) + ": " + r.message);
  }
  for (const OldName& o : kOldNames) {
    if (name == o.flag) {
      const ParameterRow* row = find_parameter(o.key);
      warn_old_name(warnings, o.flag, std::string(row->key));
      return row;
    }
  }
  return nullptr;
}

std::string parameter_help(bool all, Sections sections) {
  std::string out;
  std::string_view group;
  std::size_t hidden = 0;
  for (const ParameterRow& row : parameter_table()) {
    if (!in_sections(row, sections)) continue;
    if (row.advanced && !all) {
      ++hidden;
      continue;
    }
    if (row.group != group) {
      group = row.group;
      out += std::string(group) + ":\n";
    }
    std::string line = "  --" + flag_name(row) + " " + metavar(row) + "   ";
    if (row.kind == ParameterKind::number || row.kind == ParameterKind::integer) {
      line += (row.unit.empty() ? "" : std::string(row.unit) + " ") + "in " + range_text(row) + ", ";
    }
    line += "default " + default_text(row);
    out += line + "\n" + wrapped(std::string(row.help), "      ", 100);
  }
  if (hidden > 0) out += "(" + std::to_string(hidden) + " advanced options more: --help-all lists them)\n";
  return out;
}

namespace {
std::string markdown_cell(std::string text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string parameters_markdown() {
  std::string out = "| option | key | unit | range | default | what it is |\n| --- | --- | --- | --- | --- | --- |\n";
  std::string_view group;
  for (const ParameterRow& row : parameter_table()) {
    if (row.group != group) {
      group = row.group;
      out += "| **" + std::string(group) + "** | | | | | |\n";
    }
    out += "| `--" + flag_name(row) + "`" + (row.advanced ? " (advanced)" : "") + " | `" + std::string(row.key) + "` | " +
           markdown_cell(std::string(row.unit)) +
           " | " + markdown_cell(range_text(row)) + " | " + markdown_cell(default_text(row)) + " | " +
           markdown_cell(std::string(row.help)) + " |\n";
  }
  return out;
}

nlohmann::json parameters_json() {
  nlohmann::json rows = nlohmann::json::array();
  for (const ParameterRow& row : parameter_table()) {
    rows.push_back({{"key", row.key}, {"flag", "--" + flag_name(row)}, {"label", row.label}, {"unit", row.unit},
                    {"range", range_text(row)}, {"default", default_text(row)}, {"group", row.group},
                    {"advanced", row.advanced}, {"help", row.help}});
  }
  return rows;
}
}  // namespace

int command_parameters(const std::vector<std::string>& args) {
  const Arguments a(args, {"format"}, {"help"});
  constexpr const char* usage =
      "usage: headway-cli parameters [--format markdown|json]\n"
      "  every parameter of an analysis: its flag, its key in projects and summary.json, unit, range,\n"
      "  default and help (markdown: the table of docs/cli.md)\n";
  if (a.has("help")) {
    std::cout << usage;
    return 0;
  }
  const std::string format = a.get("format").value_or("markdown");
  if (format == "markdown") std::cout << parameters_markdown();
  else if (format == "json") std::cout << parameters_json().dump(2) << '\n';
  else throw UsageError("--format must be markdown or json, not '" + format + "'\n" + usage);
  return 0;
}

}  // namespace headway::cli
