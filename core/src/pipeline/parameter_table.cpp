// SPDX-License-Identifier: GPL-3.0-or-later
// The parameter table: its rows in order, lookup by key and flag, values to and from text and JSON.
#include "headway/pipeline/parameter_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "parameter_rows.hpp"

namespace headway {
namespace {
std::vector<ParameterRow> make_table() {
  std::vector<ParameterRow> rows;
  parameter_rows::add_pdr_rows(rows);
  parameter_rows::add_paper_rows(rows);
  parameter_rows::add_rkhd_rows(rows);
  parameter_rows::add_mpf_rows(rows);
  return rows;
}

// The shortest decimal form that reads back to the same double; whole numbers in full.
std::string shortest(double v) {
  if (v == std::floor(v) && std::abs(v) < 1e16) return std::to_string(static_cast<long long>(v));
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string choices_text(const ParameterRow& row) {
  std::string out;
  for (std::string_view c : row.choices) out += (out.empty() ? "" : "|") + std::string(c);
  return out;
}

bool in_range(const ParameterRow& row, double v) {
  const bool above = row.min_open ? v > row.min : v >= row.min;
  const bool below = row.max_open ? v < row.max : v <= row.max;
  return std::isfinite(v) && above && below;
}
}  // namespace

std::span<const ParameterRow> parameter_table() {
  static const std::vector<ParameterRow> rows = make_table();
  return rows;
}

const ParameterRow* find_parameter(std::string_view key) {
  for (const ParameterRow& r : parameter_table()) {
    if (r.key == key) return &r;
  }
  return nullptr;
}

std::string flag_name(const ParameterRow& row) {
  std::string f(row.key);
  std::replace(f.begin(), f.end(), '.', '-');
  std::replace(f.begin(), f.end(), '_', '-');
  return f;
}

const ParameterRow* find_parameter_by_flag(std::string_view flag) {
  for (const ParameterRow& r : parameter_table()) {
    if (flag_name(r) == flag) return &r;
  }
  return nullptr;
}

std::string_view section_of(const ParameterRow& row) { return row.key.substr(0, row.key.find('.')); }
std::string_view name_of(const ParameterRow& row) { return row.key.substr(row.key.find('.') + 1); }

std::string parameter_text(const ParameterRow& row, const ParameterValue& value) {
  if (std::holds_alternative<std::monostate>(value)) return "auto";
  if (const bool* b = std::get_if<bool>(&value)) return *b ? "on" : "off";
  if (const std::string* s = std::get_if<std::string>(&value)) return *s;
  const double v = std::get<double>(value);
  return row.kind == ParameterKind::integer ? shortest(std::round(v)) : shortest(v);
}

std::string default_text(const ParameterRow& row) { return parameter_text(row, row.get(Parameters{})); }

std::string range_text(const ParameterRow& row) {
  std::string out;
  switch (row.kind) {
    case ParameterKind::toggle: out = "on|off"; break;
    case ParameterKind::choice: out = choices_text(row); break;
    case ParameterKind::integer: out = "whole number, " + shortest(row.min) + " to " + shortest(row.max); break;
    case ParameterKind::number:
      out = row.min_open || row.max_open ? std::string(row.min_open ? "(" : "[") + shortest(row.min) + ", " +
                                               shortest(row.max) + (row.max_open ? ")" : "]")
                                         : shortest(row.min) + " to " + shortest(row.max);
      break;
  }
  return row.optional ? out + ", or auto" : out;
}

void check_parameter(const ParameterRow& row, const ParameterValue& value) {
  const auto fail = [&] { throw ParameterError("must be " + range_text(row)); };
  if (std::holds_alternative<std::monostate>(value)) {
    if (!row.optional) fail();
    return;
  }
  switch (row.kind) {
    case ParameterKind::toggle:
      if (!std::holds_alternative<bool>(value)) fail();
      return;
    case ParameterKind::choice: {
      const std::string* s = std::get_if<std::string>(&value);
      if (!s || std::find(row.choices.begin(), row.choices.end(), *s) == row.choices.end()) fail();
      return;
    }
    case ParameterKind::integer:
    case ParameterKind::number: {
      const double* v = std::get_if<double>(&value);
      if (!v || !in_range(row, *v) || (row.kind == ParameterKind::integer && *v != std::floor(*v))) fail();
      return;
    }
  }
}

ParameterValue parse_parameter(const ParameterRow& row, std::string_view text) {
  const auto fail = [&]() -> ParameterValue { throw ParameterError("must be " + range_text(row) + ", not '" + std::string(text) + "'"); };
  if (row.optional && text == "auto") return {};
  ParameterValue v;
  switch (row.kind) {
    case ParameterKind::toggle:
      if (text == "on" || text == "true" || text == "1") v = true;
      else if (text == "off" || text == "false" || text == "0") v = false;
      else return fail();
      break;
    case ParameterKind::choice: v = std::string(text); break;
    case ParameterKind::integer:
    case ParameterKind::number: {
      double d = 0.0;
      const auto r = std::from_chars(text.data(), text.data() + text.size(), d);
      if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size()) return fail();
      v = d;
      break;
    }
  }
  try {
    check_parameter(row, v);
  } catch (const ParameterError&) {
    return fail();
  }
  return v;
}

void set_parameter(const ParameterRow& row, Parameters& p, const ParameterValue& value) {
  check_parameter(row, value);
  row.set(p, value);
}

nlohmann::json parameters_to_json(const Parameters& p) {
  nlohmann::json j = nlohmann::json::object();
  for (const ParameterRow& row : parameter_table()) {
    const ParameterValue v = row.get(p);
    nlohmann::json& slot = j[std::string(section_of(row))][std::string(name_of(row))];
    if (const bool* b = std::get_if<bool>(&v)) slot = *b;
    else if (const std::string* s = std::get_if<std::string>(&v)) slot = *s;
    else if (const double* d = std::get_if<double>(&v)) {
      slot = row.kind == ParameterKind::integer ? nlohmann::json(static_cast<std::uint64_t>(*d)) : nlohmann::json(*d);
    } else {
      slot = nullptr;
    }
  }
  return j;
}

namespace {
ParameterValue value_from_json(const nlohmann::json& v) {
  if (v.is_null()) return {};
  if (v.is_boolean()) return v.get<bool>();
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number()) return v.get<double>();
  return std::string(v.dump());  // a list or an object: of no kind; check_parameter says what is wanted
}
}  // namespace

void parameters_from_json(const nlohmann::json& j, Parameters& p) {
  if (!j.is_object()) throw ParameterError("the parameters must be an object of sections");
  for (auto s = j.begin(); s != j.end(); ++s) {
    const std::string& section = s.key();
    const nlohmann::json& values = s.value();
    if (!values.is_object()) throw ParameterError(section + " must be an object");
    for (auto v = values.begin(); v != values.end(); ++v) {
      const std::string& name = v.key();
      const nlohmann::json& value = v.value();
      const ParameterRow* row = find_parameter(section + "." + name);
      if (!row) throw ParameterError(section + "." + name + ": no such parameter");
      try {
        set_parameter(*row, p, value_from_json(value));
      } catch (const ParameterError& e) {
        throw ParameterError(section + "." + name + ": " + e.what());
      }
    }
  }
}

void check_section(const Parameters& p, std::string_view section) {
  for (const ParameterRow& row : parameter_table()) {
    if (section_of(row) != section) continue;
    try {
      check_parameter(row, row.get(p));
    } catch (const ParameterError& e) {
      throw ParameterError(std::string(row.key) + ": " + e.what());
    }
  }
}

}  // namespace headway
