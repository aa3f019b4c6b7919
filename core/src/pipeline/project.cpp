// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/pipeline/project.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>

#include "headway/base/diagnostics.hpp"
#include "headway/io/file_output.hpp"
#include "headway/io/read_recording.hpp"
#include "headway/io/text_scan.hpp"
#include "headway/plan/json_fields.hpp"
#include "headway/pipeline/method_registry.hpp"
#include "headway/pipeline/parameter_table.hpp"

namespace headway {
using nlohmann::json;
namespace fs = std::filesystem;

namespace {
constexpr int kProjectVersion = 2;
// The file's sections that hold parameters, as the parameter table's keys name them.
constexpr const char* kParameterSections[] = {"pdr", "methods", "rkhd", "mpf"};
}  // namespace

std::string project_to_json(const Project& p) {
  json j;
  j["format"] = "headway-project";
  j["version"] = kProjectVersion;
  j["recording"] = {{"path", p.recording_path}};
  if (p.format) j["recording"]["format"] = to_string(*p.format);
  j["plan"] = p.plan ? json::parse(plan_to_json(*p.plan)) : json();
  j["directions_deg"] = p.directions_deg ? json(*p.directions_deg) : json();
  if (p.directions_from_walk) j["directions_from_walk"] = true;
  const json parameters = parameters_to_json(p);
  for (auto it = parameters.begin(); it != parameters.end(); ++it) j[it.key()] = it.value();
  if (p.lesson) j["lesson"] = lesson_to_json(*p.lesson);
  j["view"] = p.view;
  return j.dump(2) + "\n";
}

nlohmann::json lesson_to_json(const Lesson& l) {
  json shown = json::array();
  for (Method m : l.methods_shown) shown.push_back(to_string(m));
  return {{"title", l.title}, {"text", l.text}, {"methods_shown", shown}};
}

Lesson lesson_from_json(const json& j, const std::string& path) {
  if (!j.is_object()) throw InputError(path, 0, "lesson must be an object with a title and a text");
  Lesson l;
  for (const char* key : {"title", "text"}) {
    if (!j.contains(key) || !j[key].is_string() || j[key].get<std::string>().empty()) {
      throw InputError(path, 0, std::string("lesson.") + key + " must be a non-empty string");
    }
  }
  l.title = j["title"].get<std::string>();
  l.text = j["text"].get<std::string>();
  if (j.contains("methods_shown")) {
    if (!j["methods_shown"].is_array()) throw InputError(path, 0, "lesson.methods_shown must be a list of method names");
    for (const json& v : j["methods_shown"]) {
      const std::string name = v.is_string() ? v.get<std::string>() : v.dump();
      const std::optional<Method> m = parse_method(name);
      if (!m) throw InputError(path, 0, "lesson.methods_shown: unknown method '" + name + "' (" + method_names() + ")");
      l.methods_shown.push_back(*m);
    }
  }
  return l;
}

namespace {
// A version 1 file kept some of the parameters, one of them under another name, and a section it
// wrote without a later option meant that option's absence: what it computed then is kept.
void upgrade_version_1(json& j) {
  if (j.contains("rkhd") && j["rkhd"].is_object()) {
    json& rk = j["rkhd"];
    if (rk.contains("gyro_bias_sd_dps")) {
      rk["gyro_bias_prior_sd_dps"] = rk["gyro_bias_sd_dps"];
      rk.erase("gyro_bias_sd_dps");
    }
    if (!rk.contains("pause_after_s")) rk["pause_after_s"] = 1.5;  // the onset before it was an option
    // Before legs were tested against a leg at any angle: the gate alone, and A's prior of 30°.
    if (!rk.contains("corridor_share")) rk["corridor_share"] = 1.0;
    if (!rk.contains("prior_sd_offset_deg")) rk["prior_sd_offset_deg"] = 30.0;
    // Before the compass's error that stays for a few steps was in its variance.
    if (!rk.contains("compass_place_sd_deg")) rk["compass_place_sd_deg"] = 0.0;
  }
  if (j.contains("pdr") && j["pdr"].is_object()) {
    json& pdr = j["pdr"];
    // Saved before the excursion model: its K was Weinberg's. Before the period rule: no rule.
    if (!pdr.contains("step_length_model")) pdr["step_length_model"] = "weinberg";
    if (!pdr.contains("min_stride_period_ratio")) pdr["min_stride_period_ratio"] = 0.0;
  }
}

// Options RKHD no longer has, those of its rule-based model (docs/decisions.md): files of either
// version written before hold them, with any value, and open without them (the filter is RKHD).
constexpr const char* kRetiredRkhdKeys[] = {"model",     "settle_steps",          "support_sd_deg",
                                            "disturbance_run", "inflation", "compass_rejections_reset",
                                            "compass_sd_unsupported_deg"};

void drop_retired_keys(json& j) {
  if (!j.contains("rkhd") || !j["rkhd"].is_object()) return;
  for (const char* key : kRetiredRkhdKeys) j["rkhd"].erase(key);
}

void read_parameters(const json& j, Project& p, const std::string& path) {
  json sections = json::object();
  for (const char* s : kParameterSections) {
    if (j.contains(s)) sections[s] = j[s];
  }
  try {
    parameters_from_json(sections, p);
    validate(p.methods);
    validate(p.mpf);
    if (p.directions_deg) validate_directions(*p.directions_deg);
  } catch (const std::invalid_argument& e) {
    throw InputError(path, 0, e.what());
  }
}
}  // namespace

Project project_from_json(const std::string& text, const std::string& path) {
  reject_utf16(text, path);
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for a number too large (fuzzing)
    throw InputError(path, 0, std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object() || json_string(j, "format", "", path) != "headway-project") {
    throw InputError(path, 0, "not a Headway project (\"format\": \"headway-project\" missing)");
  }
  const json version = j.value("version", json(1));
  if (!version.is_number_integer() || version.get<int>() < 1 || version.get<int>() > kProjectVersion) {
    throw InputError(path, 0, "project format version " + version.dump() + " is not one this Headway reads (1 to " +
                                  std::to_string(kProjectVersion) + ")");
  }
  if (version.get<int>() == 1) upgrade_version_1(j);
  drop_retired_keys(j);
  Project p;
  const json rec = j.value("recording", json::object());
  if (!rec.contains("path") || !rec["path"].is_string() || rec["path"].get<std::string>().empty()) {
    throw InputError(path, 0, "the project names no recording (recording.path)");
  }
  p.recording_path = rec["path"].get<std::string>();
  if (rec.contains("format") && rec["format"].is_string()) {
    p.format = parse_recording_format(rec["format"].get<std::string>());
    if (!p.format) throw InputError(path, 0, "unknown recording format '" + rec["format"].get<std::string>() + "'");
  }
  if (j.contains("plan") && !j["plan"].is_null()) p.plan = plan_from_json(j["plan"].dump(), path);
  if (j.contains("directions_deg") && !j["directions_deg"].is_null()) {
    std::vector<double> d;
    for (const json& v : j["directions_deg"]) {
      if (!v.is_number()) throw InputError(path, 0, "directions_deg must hold numbers");
      d.push_back(v.get<double>());
    }
    p.directions_deg = d;
  }
  if (j.contains("directions_from_walk")) {
    if (!j["directions_from_walk"].is_boolean()) throw InputError(path, 0, "directions_from_walk must be true or false");
    p.directions_from_walk = j["directions_from_walk"].get<bool>();
  }
  read_parameters(j, p, path);
  if (j.contains("lesson") && !j["lesson"].is_null()) p.lesson = lesson_from_json(j["lesson"], path);
  if (j.contains("view") && j["view"].is_object()) p.view = j["view"];
  return p;
}

Project read_project(const std::string& path) { return project_from_json(read_text_file(path), path); }

void write_project(const std::string& path, const Project& p) { write_file_atomically(path, project_to_json(p)); }

std::string resolve_project_path(const std::string& project_file, const std::string& stored) {
  const fs::path s(stored);
  if (s.is_absolute()) return s.string();
  return (fs::absolute(project_file).parent_path() / s).lexically_normal().string();
}

AnalysisOptions analysis_options(const Project& p) {
  AnalysisOptions o;
  static_cast<Parameters&>(o) = p;
  o.directions_deg = p.directions_deg;
  o.directions_from_walk = p.directions_from_walk;
  o.plan = p.plan;
  o.painted_walls = p.painted_walls;
  return o;
}

}  // namespace headway
