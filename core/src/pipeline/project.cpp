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

namespace headway {
using nlohmann::json;
namespace fs = std::filesystem;

std::string project_to_json(const Project& p) {
  json j;
  j["format"] = "headway-project";
  j["version"] = 1;
  j["recording"] = {{"path", p.recording_path}};
  if (p.format) j["recording"]["format"] = to_string(*p.format);
  j["plan"] = p.plan ? json::parse(plan_to_json(*p.plan)) : json();
  j["directions_deg"] = p.directions_deg ? json(*p.directions_deg) : json();
  if (p.directions_from_walk) j["directions_from_walk"] = true;
  j["pdr"] = {{"step_k", p.pdr.step_k},
              {"step_length_model", to_string(p.pdr.step_length_model)},
              {"min_stride_amplitude_ratio", p.pdr.min_stride_amplitude_ratio},
              {"stride_ramp", p.pdr.stride_ramp},
              {"min_stride_period_ratio", p.pdr.min_stride_period_ratio},
              {"heading_source", p.pdr.heading_source ? json(to_string(*p.pdr.heading_source)) : json()},
              {"declination_deg", p.pdr.declination_deg},
              {"fusion_weight", p.pdr.fusion_weight},
              {"start_x_m", p.pdr.start_x_m ? json(*p.pdr.start_x_m) : json()},
              {"start_y_m", p.pdr.start_y_m ? json(*p.pdr.start_y_m) : json()},
              {"start_time_s", p.pdr.start_time_s ? json(*p.pdr.start_time_s) : json()}};
  j["methods"] = {{"turn_threshold_deg", p.methods.turn_threshold_deg}, {"train_steps", p.methods.train_steps},
                  {"gate_deg", p.methods.gate_deg},                     {"kf_p0", p.methods.kf_p0},
                  {"kf_q", p.methods.kf_q},                             {"kf_r", p.methods.kf_r}};
  j["rkhd"] = {{"gyro_propagation", p.robust.gyro_propagation},
               {"gate_deg", p.robust.gate_deg},
               {"corridor_sd_deg", p.robust.corridor_sd_deg},
               {"model", to_string(p.robust.model)},
               {"smoother", p.robust.smoother},
               {"pause_after_s", p.robust.pause_after_s},
               {"pause_sd_deg", p.robust.pause_sd_deg},
               {"gyro_bias_sd_dps", p.robust.gyro_bias_prior_sd_dps}};
  const MapMatchingOptions& f = p.mpf.filter;
  j["mpf"] = {{"enabled", p.mpf.enabled},
              {"heading_source", to_string(p.mpf.heading_source)},
              {"jitter_from_data", p.mpf.jitter_from_data},
              {"particles", f.particle_count},
              {"seed", f.seed},
              {"start_sd_m", f.start_sd_m},
              {"heading_jitter_sd_deg", f.heading_jitter_sd_deg},
              {"heading_offset_sd_deg", f.heading_offset_sd_deg},
              {"heading_drift_sd_deg", f.heading_drift_sd_deg},
              {"length_scale_sd", f.length_scale_sd},
              {"length_scale_mean", f.length_scale_mean},
              {"length_scale_drift", f.length_scale_drift},
              {"length_jitter", f.length_jitter},
              {"track", track_name(f)},
              {"alternative_source", alternative_name(p.mpf)},
              {"alternative_share", f.alternative_share}};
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
      if (!m) throw InputError(path, 0, "lesson.methods_shown: unknown method '" + name + "' (ohd, ghd, lhd, khd, rkhd, mpf)");
      l.methods_shown.push_back(*m);
    }
  }
  return l;
}

namespace {
double number(const json& obj, const char* key, double fallback, const std::string& path) {
  if (!obj.contains(key) || obj[key].is_null()) return fallback;
  if (!obj[key].is_number() || !std::isfinite(obj[key].get<double>())) {
    throw InputError(path, 0, std::string(key) + " must be a finite number");
  }
  return obj[key].get<double>();
}
std::optional<double> optional_number(const json& obj, const char* key, const std::string& path) {
  if (!obj.contains(key) || obj[key].is_null()) return std::nullopt;
  return number(obj, key, 0.0, path);
}

bool boolean(const json& obj, const char* key, bool fallback, const std::string& path, const char* section) {
  if (!obj.contains(key)) return fallback;
  if (!obj[key].is_boolean()) throw InputError(path, 0, std::string(section) + "." + key + " must be true or false");
  return obj[key].get<bool>();
}

// A whole number in [lo, hi]; the fallback where the key is absent.
std::uint64_t whole(const json& obj, const char* key, std::uint64_t fallback, double lo, double hi, const std::string& path) {
  if (!obj.contains(key) || obj[key].is_null()) return fallback;
  const double v = number(obj, key, 0.0, path);
  if (v < lo || v > hi || v != std::floor(v)) {
    throw InputError(path, 0, std::string("mpf.") + key + " must be a whole number from " + format_fixed(lo, 0) + " to " + format_fixed(hi, 0));
  }
  return static_cast<std::uint64_t>(v);
}

MpfOptions mpf_from_json(const json& m, const std::string& path) {
  MpfOptions o;
  if (!m.is_object()) throw InputError(path, 0, "mpf must be an object");
  o.enabled = boolean(m, "enabled", o.enabled, path, "mpf");
  o.jitter_from_data = boolean(m, "jitter_from_data", o.jitter_from_data, path, "mpf");
  if (m.contains("heading_source")) {
    const std::string name = m["heading_source"].is_string() ? m["heading_source"].get<std::string>() : m["heading_source"].dump();
    const std::optional<Method> src = parse_mpf_heading_source(name);
    if (!src) throw InputError(path, 0, "mpf.heading_source must be ohd, ghd, lhd, khd or rkhd, not '" + name + "'");
    o.heading_source = *src;
  }
  MapMatchingOptions& f = o.filter;
  f.particle_count = static_cast<std::size_t>(whole(m, "particles", f.particle_count, 1, 1e6, path));
  f.seed = whole(m, "seed", f.seed, 0, 9007199254740992.0, path);
  f.start_sd_m = number(m, "start_sd_m", f.start_sd_m, path);
  f.heading_jitter_sd_deg = number(m, "heading_jitter_sd_deg", f.heading_jitter_sd_deg, path);
  f.heading_offset_sd_deg = number(m, "heading_offset_sd_deg", f.heading_offset_sd_deg, path);
  f.heading_drift_sd_deg = number(m, "heading_drift_sd_deg", f.heading_drift_sd_deg, path);
  f.length_scale_sd = number(m, "length_scale_sd", f.length_scale_sd, path);
  f.length_scale_mean = number(m, "length_scale_mean", f.length_scale_mean, path);
  f.length_scale_drift = number(m, "length_scale_drift", f.length_scale_drift, path);
  f.length_jitter = number(m, "length_jitter", f.length_jitter, path);
  f.alternative_share = number(m, "alternative_share", f.alternative_share, path);
  if (m.contains("alternative_source")) {
    const std::string name = m["alternative_source"].is_string() ? m["alternative_source"].get<std::string>() : m["alternative_source"].dump();
    if (!set_alternative(o, name)) {
      throw InputError(path, 0, "mpf.alternative_source must be ohd, ghd, lhd, khd, rkhd or none, not '" + name + "'");
    }
  }
  if (m.contains("track")) {
    const std::string name = m["track"].is_string() ? m["track"].get<std::string>() : m["track"].dump();
    if (!set_track(f, name)) throw InputError(path, 0, "mpf.track must be mean, lineage or filtered, not '" + name + "'");
  }
  try {
    validate(o);
  } catch (const std::invalid_argument& e) {
    throw InputError(path, 0, e.what());
  }
  return o;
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
  const json pdr = j.value("pdr", json::object());
  p.pdr.step_k = number(pdr, "step_k", p.pdr.step_k, path);
  // A project saved before the excursion model existed had its K for Weinberg's: it keeps that
  // model, so it opens with the results it was saved with.
  if (j.contains("pdr") && !pdr.contains("step_length_model")) p.pdr.step_length_model = StepLengthModel::weinberg;
  if (pdr.contains("step_length_model")) {
    const json& m = pdr["step_length_model"];
    const std::optional<StepLengthModel> model = m.is_string() ? parse_step_length_model(m.get<std::string>()) : std::nullopt;
    if (!model) throw InputError(path, 0, "pdr.step_length_model must be \"excursion\" or \"weinberg\", not " + m.dump());
    p.pdr.step_length_model = *model;
  }
  p.pdr.min_stride_amplitude_ratio = number(pdr, "min_stride_amplitude_ratio", p.pdr.min_stride_amplitude_ratio, path);
  if (!(p.pdr.min_stride_amplitude_ratio >= 0.0 && p.pdr.min_stride_amplitude_ratio < 1.0)) {
    throw InputError(path, 0, "pdr.min_stride_amplitude_ratio must be in [0, 1)");
  }
  p.pdr.stride_ramp = number(pdr, "stride_ramp", p.pdr.stride_ramp, path);
  if (!(p.pdr.stride_ramp >= 0.0 && p.pdr.stride_ramp < 1.0)) throw InputError(path, 0, "pdr.stride_ramp must be in [0, 1)");
  // A pdr section saved before the period rule existed keeps what it computed then: no rule.
  p.pdr.min_stride_period_ratio =
      number(pdr, "min_stride_period_ratio", j.contains("pdr") ? 0.0 : p.pdr.min_stride_period_ratio, path);
  if (!(p.pdr.min_stride_period_ratio >= 0.0 && p.pdr.min_stride_period_ratio < 1.0)) {
    throw InputError(path, 0, "pdr.min_stride_period_ratio must be in [0, 1)");
  }
  if (pdr.contains("heading_source") && pdr["heading_source"].is_string()) {
    p.pdr.heading_source = parse_heading_source(pdr["heading_source"].get<std::string>());
    if (!p.pdr.heading_source) throw InputError(path, 0, "unknown heading source");
  }
  p.pdr.declination_deg = number(pdr, "declination_deg", 0.0, path);
  p.pdr.fusion_weight = number(pdr, "fusion_weight", p.pdr.fusion_weight, path);
  p.pdr.start_x_m = optional_number(pdr, "start_x_m", path);
  p.pdr.start_y_m = optional_number(pdr, "start_y_m", path);
  p.pdr.start_time_s = optional_number(pdr, "start_time_s", path);
  const json m = j.value("methods", json::object());
  p.methods.turn_threshold_deg = number(m, "turn_threshold_deg", p.methods.turn_threshold_deg, path);
  const double n = number(m, "train_steps", static_cast<double>(p.methods.train_steps), path);
  if (n < 1 || n != std::floor(n)) throw InputError(path, 0, "methods.train_steps must be a whole number >= 1");
  p.methods.train_steps = static_cast<std::size_t>(n);
  p.methods.gate_deg = number(m, "gate_deg", p.methods.gate_deg, path);
  p.methods.kf_p0 = number(m, "kf_p0", p.methods.kf_p0, path);
  p.methods.kf_q = number(m, "kf_q", p.methods.kf_q, path);
  p.methods.kf_r = number(m, "kf_r", p.methods.kf_r, path);
  try {
    validate(p.methods);
    if (p.directions_deg) validate_directions(*p.directions_deg);
  } catch (const std::invalid_argument& e) {
    throw InputError(path, 0, e.what());
  }
  const json rk = j.value("rkhd", json::object());
  p.robust.gyro_propagation = boolean(rk, "gyro_propagation", p.robust.gyro_propagation, path, "rkhd");
  p.robust.smoother = boolean(rk, "smoother", p.robust.smoother, path, "rkhd");
  if (rk.contains("model")) {
    const json& model = rk["model"];
    const std::optional<RkhdModel> parsed = model.is_string() ? parse_rkhd_model(model.get<std::string>()) : std::nullopt;
    if (!parsed) throw InputError(path, 0, "rkhd.model must be \"filter\" or \"rules\"");
    p.robust.model = *parsed;
  }
  p.robust.pause_sd_deg = number(rk, "pause_sd_deg", p.robust.pause_sd_deg, path);
  if (!(p.robust.pause_sd_deg >= 0.0)) throw InputError(path, 0, "rkhd.pause_sd_deg must not be negative");
  // A project saved before the pause's onset was an option had 1.5 s (session 8 made it 3 s): kept.
  if (j.contains("rkhd") && !rk.contains("pause_after_s")) p.robust.pause_after_s = 1.5;
  p.robust.pause_after_s = number(rk, "pause_after_s", p.robust.pause_after_s, path);
  if (!(p.robust.pause_after_s >= 0.0)) throw InputError(path, 0, "rkhd.pause_after_s must not be negative");
  p.robust.gyro_bias_prior_sd_dps = number(rk, "gyro_bias_sd_dps", p.robust.gyro_bias_prior_sd_dps, path);
  if (!(p.robust.gyro_bias_prior_sd_dps >= 0.0)) throw InputError(path, 0, "rkhd.gyro_bias_sd_dps must not be negative");
  p.robust.gate_deg = number(rk, "gate_deg", p.robust.gate_deg, path);
  p.robust.corridor_sd_deg = number(rk, "corridor_sd_deg", p.robust.corridor_sd_deg, path);
  if (!(p.robust.gate_deg > 0.0) || !(p.robust.corridor_sd_deg > 0.0)) {
    throw InputError(path, 0, "rkhd.gate_deg and rkhd.corridor_sd_deg must be positive");
  }
  p.mpf = mpf_from_json(j.value("mpf", json::object()), path);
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
  o.pdr = p.pdr;
  o.methods = p.methods;
  o.robust = p.robust;
  o.mpf = p.mpf;
  o.directions_deg = p.directions_deg;
  o.directions_from_walk = p.directions_from_walk;
  o.plan = p.plan;
  return o;
}

}  // namespace headway
