// SPDX-License-Identifier: GPL-3.0-or-later
#include "evaluate_partial.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "arguments.hpp"
#include "headway/base/diagnostics.hpp"
#include "headway/pipeline/method_registry.hpp"

namespace headway::cli {
namespace {
using nlohmann::json;

json optional_json(const auto& v) { return v ? json(*v) : json(); }
template <class T>
std::optional<T> optional_from(const json& j, const char* key) {
  return j.contains(key) && !j.at(key).is_null() ? std::optional<T>(j.at(key).get<T>()) : std::nullopt;
}

json stats_json(const std::optional<ErrorStats>& s) {
  if (!s) return json();
  return {s->count, s->min, s->mean, s->max, s->std, s->rmse, s->p75};
}
std::optional<ErrorStats> stats_from(const json& j) {
  if (j.is_null()) return std::nullopt;
  ErrorStats s;
  s.count = j.at(0).get<std::size_t>();
  s.min = j.at(1).get<double>();
  s.mean = j.at(2).get<double>();
  s.max = j.at(3).get<double>();
  s.std = j.at(4).get<double>();
  s.rmse = j.at(5).get<double>();
  s.p75 = j.at(6).get<double>();
  return s;
}

json entry_json(const WalkEntry& w) {
  return {{"recording", w.recording}, {"dataset", w.dataset}, {"group", w.group}, {"name", w.name},
          {"directions_deg", optional_json(w.directions_deg)}, {"declination_deg", optional_json(w.declination_deg)},
          {"plan", optional_json(w.plan)}, {"profile", optional_json(w.profile)}, {"step_k", optional_json(w.step_k)},
          {"notes", w.notes}, {"other_columns", w.other_columns}, {"source", w.source}, {"line", w.line}};
}
WalkEntry entry_from(const json& j) {
  WalkEntry w;
  w.recording = j.at("recording").get<std::string>();
  w.dataset = j.at("dataset").get<std::string>();
  w.group = j.at("group").get<std::string>();
  w.name = j.at("name").get<std::string>();
  w.directions_deg = optional_from<std::vector<double>>(j, "directions_deg");
  w.declination_deg = optional_from<double>(j, "declination_deg");
  w.plan = optional_from<std::string>(j, "plan");
  w.profile = optional_from<std::string>(j, "profile");
  w.step_k = optional_from<double>(j, "step_k");
  w.notes = j.at("notes").get<std::string>();
  w.other_columns = j.at("other_columns").get<std::map<std::string, std::string>>();
  w.source = j.at("source").get<std::string>();
  w.line = j.at("line").get<std::size_t>();
  return w;
}

json method_score_json(const WalkMethodScore& m) {
  json j = {{"ran", m.ran}, {"position_m", stats_json(m.position_m)}, {"errors_m", m.position_errors_m},
            {"heading_vs_truth_deg", stats_json(m.heading_vs_truth_deg)}};
  if (!m.error.empty()) j["error"] = m.error;
  return j;
}
WalkMethodScore method_score_from(const json& j) {
  WalkMethodScore m;
  m.ran = j.at("ran").get<bool>();
  m.position_m = stats_from(j.at("position_m"));
  m.position_errors_m = j.at("errors_m").get<std::vector<double>>();
  m.heading_vs_truth_deg = stats_from(j.at("heading_vs_truth_deg"));
  m.error = j.value("error", std::string());
  return m;
}

json score_json(const WalkScore& s) {
  json methods = json::array(), brought = json::object();
  for (const WalkMethodScore& m : s.methods) methods.push_back(method_score_json(m));
  for (const auto& [m, score] : s.brought) brought[std::string(method_info(m).name)] = method_score_json(score);
  return {{"ok", s.ok}, {"error", s.error}, {"repeats", optional_json(s.repeats)}, {"steps", s.steps},
          {"distance_m", s.distance_m}, {"truth_points", s.truth_points}, {"truth_walked_m", s.truth_walked_m},
          {"has_methods", s.has_methods}, {"plan_source", s.plan_source}, {"plan_walls_only", s.plan_walls_only},
          {"methods", methods}, {"brought", brought}};
}
WalkScore score_from(const json& j) {
  WalkScore s;
  s.ok = j.at("ok").get<bool>();
  s.error = j.at("error").get<std::string>();
  s.repeats = optional_from<std::size_t>(j, "repeats");
  s.steps = j.at("steps").get<std::size_t>();
  s.distance_m = j.at("distance_m").get<double>();
  s.truth_points = j.at("truth_points").get<std::size_t>();
  s.truth_walked_m = j.at("truth_walked_m").get<std::vector<double>>();
  s.has_methods = j.at("has_methods").get<bool>();
  s.plan_source = j.at("plan_source").get<std::string>();
  s.plan_walls_only = j.at("plan_walls_only").get<bool>();
  const json& methods = j.at("methods");
  if (methods.size() != s.methods.size()) throw std::invalid_argument("the methods differ from this build's");
  for (std::size_t m = 0; m < s.methods.size(); ++m) s.methods[m] = method_score_from(methods[m]);
  const json brought = j.value("brought", json::object());
  for (const auto& [name, score] : brought.items()) {
    s.brought.emplace_back(brought_method(name), method_score_from(score));
  }
  return s;
}

}  // namespace

nlohmann::json partial_json(const PartialResult& p) {
  json walks = json::array(), variants = json::array();
  for (const WalkEntry& w : p.walks) walks.push_back(entry_json(w));
  for (const std::vector<WalkScore>& scores : p.result.scores) {
    json v = json::array();
    for (const WalkScore& s : scores) v.push_back(score_json(s));
    variants.push_back(std::move(v));
  }
  return {{"format", "headway-evaluate-partial"}, {"version", 1}, {"args", p.args}, {"shard", p.shard},
          {"shards", p.shards}, {"walks_in_set", p.walks_in_set}, {"indices", p.indices},
          {"mpf_seeds", p.result.mpf_seeds}, {"mpf_first_seed", p.result.mpf_first_seed}, {"walks", walks},
          {"scores", variants}};
}

PartialResult read_partial(const std::string& dir) {
  const std::string path = dir + "/partial.json";
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "no partial result here (evaluate --shard K/N writes it)");
  PartialResult p;
  try {
    const json j = json::parse(in);
    if (j.at("format") != "headway-evaluate-partial" || j.at("version") != 1) throw std::invalid_argument("not a partial result of version 1");
    p.args = j.at("args").get<std::vector<std::string>>();
    p.shard = j.at("shard").get<std::size_t>();
    p.shards = j.at("shards").get<std::size_t>();
    p.walks_in_set = j.at("walks_in_set").get<std::size_t>();
    p.indices = j.at("indices").get<std::vector<std::size_t>>();
    p.result.mpf_seeds = j.at("mpf_seeds").get<int>();
    p.result.mpf_first_seed = j.at("mpf_first_seed").get<std::uint64_t>();
    for (const json& w : j.at("walks")) p.walks.push_back(entry_from(w));
    for (const json& v : j.at("scores")) {
      std::vector<WalkScore>& scores = p.result.scores.emplace_back();
      for (const json& s : v) scores.push_back(score_from(s));
      if (scores.size() != p.walks.size()) throw std::invalid_argument("scores and walks differ in number");
    }
    if (p.indices.size() != p.walks.size()) throw std::invalid_argument("indices and walks differ in number");
  } catch (const std::exception& e) {
    throw InputError(path, 0, std::string("not a readable partial result: ") + e.what());
  }
  p.result.walks = p.walks;
  p.dir = dir;
  return p;
}

PartialResult merge_partials(const std::vector<PartialResult>& parts) {
  if (parts.empty()) throw UsageError("--merge needs the shards' output folders");
  const PartialResult& first = parts.front();
  PartialResult whole;
  whole.args = first.args;
  whole.walks_in_set = first.walks_in_set;
  whole.result.mpf_seeds = first.result.mpf_seeds;
  whole.result.mpf_first_seed = first.result.mpf_first_seed;
  whole.walks.resize(first.walks_in_set);
  whole.result.scores.assign(first.result.scores.size(), std::vector<WalkScore>(first.walks_in_set));
  std::vector<int> seen(first.walks_in_set, 0);
  for (const PartialResult& p : parts) {
    if (p.args != first.args || p.walks_in_set != first.walks_in_set || p.shards != first.shards ||
        p.result.scores.size() != first.result.scores.size()) {
      throw UsageError(p.dir + " is a shard of another evaluation than " + first.dir + " (its command or set differs)");
    }
    for (std::size_t k = 0; k < p.indices.size(); ++k) {
      const std::size_t i = p.indices[k];
      if (i >= whole.walks_in_set || seen[i]++) throw UsageError(p.dir + ": walk " + p.walks[k].name + " is in two shards");
      whole.walks[i] = p.walks[k];
      for (std::size_t v = 0; v < p.result.scores.size(); ++v) whole.result.scores[v][i] = p.result.scores[v][k];
    }
  }
  std::size_t missing = 0;
  for (int s : seen) missing += s == 0 ? 1 : 0;
  if (missing > 0) {
    throw UsageError(std::to_string(missing) + " of the set's " + std::to_string(whole.walks_in_set) +
                     " walks are in none of the shards given (" + std::to_string(first.shards) + " shards were made)");
  }
  whole.result.walks = whole.walks;
  return whole;
}

}  // namespace headway::cli
