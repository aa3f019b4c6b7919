// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Reading fields of the JSON files Headway reads (plans, projects, GeoJSON floors) so that a field
// of the wrong type is an InputError naming the file and the field, never a nlohmann exception.
#include <nlohmann/json.hpp>
#include <string>

#include "headway/base/diagnostics.hpp"

namespace headway {

/// obj[key] as a string; `fallback` when obj is not an object, has no such key, or holds null.
inline std::string json_string(const nlohmann::json& obj, const char* key, const std::string& fallback,
                               const std::string& path, const std::string& where = {}) {
  if (!obj.is_object() || !obj.contains(key) || obj[key].is_null()) return fallback;
  if (!obj[key].is_string()) throw InputError(path, 0, where + key + " must be a string");
  return obj[key].get<std::string>();
}

/// obj[key] as true or false; `fallback` when absent (as json_string).
inline bool json_bool(const nlohmann::json& obj, const char* key, bool fallback, const std::string& path,
                      const std::string& where = {}) {
  if (!obj.is_object() || !obj.contains(key) || obj[key].is_null()) return fallback;
  if (!obj[key].is_boolean()) throw InputError(path, 0, where + key + " must be true or false");
  return obj[key].get<bool>();
}

/// obj[key] whatever it holds; `fallback` when obj is not an object or has no such key.
inline nlohmann::json json_field(const nlohmann::json& obj, const char* key, const nlohmann::json& fallback) {
  if (!obj.is_object() || !obj.contains(key)) return fallback;
  return obj[key];
}

}  // namespace headway
