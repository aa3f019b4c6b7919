// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Building blocks of the parameter table's rows: a row's access to its field from the path of
// member pointers that leads to it (Parameters → section → field), for each kind of field.
#include <cstdint>
#include <limits>
#include <optional>
#include <type_traits>
#include <vector>

#include "headway/pipeline/parameter_table.hpp"

namespace headway::parameter_rows {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// The field at the end of a path of member pointers: at<&Parameters::mpf, &MpfOptions::filter,
/// &MapMatchingOptions::seed>(p) is p.mpf.filter.seed.
template <auto... Path>
auto& at(Parameters& p) {
  return (p .* ... .* Path);
}
template <auto... Path>
const auto& at(const Parameters& p) {
  return (p .* ... .* Path);
}

/// A real-valued field (double).
template <auto... Path>
ParameterRow number(ParameterRow row) {
  row.kind = ParameterKind::number;
  row.get = [](const Parameters& p) -> ParameterValue { return static_cast<double>(at<Path...>(p)); };
  row.set = [](Parameters& p, const ParameterValue& v) { at<Path...>(p) = std::get<double>(v); };
  return row;
}

/// An optional real-valued field: unset is automatic.
template <auto... Path>
ParameterRow optional_number(ParameterRow row) {
  row.kind = ParameterKind::number;
  row.optional = true;
  row.get = [](const Parameters& p) -> ParameterValue {
    const std::optional<double>& f = at<Path...>(p);
    return f ? ParameterValue(*f) : ParameterValue();
  };
  row.set = [](Parameters& p, const ParameterValue& v) {
    at<Path...>(p) = std::holds_alternative<double>(v) ? std::optional<double>(std::get<double>(v)) : std::nullopt;
  };
  return row;
}

/// A whole-numbered field (int, std::size_t, std::uint64_t); the range must fit its type.
template <auto... Path>
ParameterRow integer(ParameterRow row) {
  row.kind = ParameterKind::integer;
  row.decimals = 0;
  row.get = [](const Parameters& p) -> ParameterValue { return static_cast<double>(at<Path...>(p)); };
  row.set = [](Parameters& p, const ParameterValue& v) {
    using T = std::remove_cvref_t<decltype(at<Path...>(p))>;
    at<Path...>(p) = static_cast<T>(std::get<double>(v));
  };
  return row;
}

/// A boolean field.
template <auto... Path>
ParameterRow toggle(ParameterRow row) {
  row.kind = ParameterKind::toggle;
  row.get = [](const Parameters& p) -> ParameterValue { return static_cast<bool>(at<Path...>(p)); };
  row.set = [](Parameters& p, const ParameterValue& v) { at<Path...>(p) = std::get<bool>(v); };
  return row;
}

/// A field of names (an enum, a name for two fields): the getter and setter given, the names listed.
inline ParameterRow choice(ParameterRow row, ParameterValue (*get)(const Parameters&),
                           void (*set)(Parameters&, const ParameterValue&)) {
  row.kind = ParameterKind::choice;
  row.get = get;
  row.set = set;
  return row;
}

void add_pdr_rows(std::vector<ParameterRow>& rows);
void add_paper_rows(std::vector<ParameterRow>& rows);
void add_rkhd_rows(std::vector<ParameterRow>& rows);
void add_mpf_rows(std::vector<ParameterRow>& rows);

}  // namespace headway::parameter_rows
