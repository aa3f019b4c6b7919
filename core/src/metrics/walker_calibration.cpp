// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/metrics/walker_calibration.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "headway/base/angles.hpp"
#include "headway/base/diagnostics.hpp"
#include "headway/io/file_output.hpp"
#include "headway/metrics/metrics.hpp"
#include "headway/io/text_scan.hpp"

namespace headway {

WalkerProfile calibrate_walker(const Recording& rec, const PdrOptions& options) {
  if (rec.truth.size() < 2) throw InputError(rec.source_path, 0, "calibration needs at least two truth points");
  const PdrResult pdr = run_pdr(rec, options);
  WalkerProfile p;
  p.fitted_on = rec.source_path;
  p.step_length_model = options.step_length_model;
  for (std::size_t i = 1; i < rec.truth.size(); ++i) {
    p.truth_distance_m += std::hypot(rec.truth[i].x_m - rec.truth[i - 1].x_m, rec.truth[i].y_m - rec.truth[i - 1].y_m);
  }
  for (const Step& s : pdr.steps) {
    if (s.integrated && s.t_s <= rec.truth.back().t_s) p.pdr_distance_m += s.length_m;
  }
  if (!(p.pdr_distance_m > 0.0)) throw InputError(rec.source_path, 0, "no steps between the first and last truth points");
  p.step_k = options.step_k * p.truth_distance_m / p.pdr_distance_m;

  // The raw track with the fitted K, then the best rotation about the start onto the truth.
  std::vector<double> raw(pdr.steps.size());
  std::vector<Step> steps = pdr.steps;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    raw[i] = steps[i].heading_raw_deg;
    steps[i].length_m *= p.step_k / options.step_k;
  }
  PdrResult scaled = pdr;
  scaled.steps = steps;
  const TimedTrack track = timed_track(scaled, dead_reckon(steps, raw, pdr.start_x_m, pdr.start_y_m));
  double dot = 0.0, cross = 0.0;
  std::vector<std::pair<std::pair<double, double>, std::pair<double, double>>> pairs;
  for (const TruthPoint& t : rec.truth) {
    if (t.t_s < pdr.start_time_s) continue;
    const auto [x, y] = position_at(track, t.t_s);
    const double px = x - pdr.start_x_m, py = y - pdr.start_y_m, tx = t.x_m - pdr.start_x_m, ty = t.y_m - pdr.start_y_m;
    dot += px * tx + py * ty;
    cross += px * ty - py * tx;  // counter-clockwise rotation from p to t
    pairs.push_back({{px, py}, {tx, ty}});
  }
  const double ccw = std::atan2(cross, dot);
  p.heading_offset_deg = wrap180(-rad_to_deg(ccw));  // azimuths turn clockwise
  double sq = 0.0;
  for (const auto& [pp, tt] : pairs) {
    const double rx = pp.first * std::cos(ccw) - pp.second * std::sin(ccw);
    const double ry = pp.first * std::sin(ccw) + pp.second * std::cos(ccw);
    sq += (rx - tt.first) * (rx - tt.first) + (ry - tt.second) * (ry - tt.second);
  }
  p.residual_m = pairs.empty() ? 0.0 : std::sqrt(sq / static_cast<double>(pairs.size()));
  return p;
}

std::string profile_to_json(const WalkerProfile& p) {
  const nlohmann::json j = {{"format", "headway-walker"},         {"version", 1},
                            {"name", p.name},                     {"step_k", p.step_k},
                            {"step_length_model", to_string(p.step_length_model)},
                            {"heading_offset_deg", p.heading_offset_deg}, {"fitted_on", p.fitted_on},
                            {"truth_distance_m", p.truth_distance_m},     {"pdr_distance_m", p.pdr_distance_m},
                            {"residual_m", p.residual_m}};
  return j.dump(2) + "\n";
}

WalkerProfile profile_from_json(const std::string& text, const std::string& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path, 0, std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object() || j.value("format", "") != "headway-walker") {
    throw InputError(path, 0, "not a Headway walker profile (\"format\": \"headway-walker\" missing)");
  }
  WalkerProfile p;
  p.name = j.value("name", "");
  if (!j.contains("step_k") || !j["step_k"].is_number() || !(j["step_k"].get<double>() > 0.0)) {
    throw InputError(path, 0, "step_k must be a positive number");
  }
  p.step_k = j["step_k"].get<double>();
  // Profiles written before the excursion model existed were fitted with Weinberg's.
  const nlohmann::json model = j.value("step_length_model", nlohmann::json("weinberg"));
  const std::optional<StepLengthModel> m = model.is_string() ? parse_step_length_model(model.get<std::string>()) : std::nullopt;
  if (!m) throw InputError(path, 0, "step_length_model must be \"excursion\" or \"weinberg\", not " + model.dump());
  p.step_length_model = *m;
  const double offset = j.value("heading_offset_deg", 0.0);
  if (!std::isfinite(offset)) throw InputError(path, 0, "heading_offset_deg must be finite");
  p.heading_offset_deg = offset;
  p.fitted_on = j.value("fitted_on", "");
  p.truth_distance_m = j.value("truth_distance_m", 0.0);
  p.pdr_distance_m = j.value("pdr_distance_m", 0.0);
  p.residual_m = j.value("residual_m", 0.0);
  return p;
}

WalkerProfile read_profile(const std::string& path) { return profile_from_json(read_text_file(path), path); }

void write_profile(const std::string& path, const WalkerProfile& p) { write_file_atomically(path, profile_to_json(p)); }

PdrOptions apply_profile(PdrOptions o, const WalkerProfile& p) {
  o.step_length_model = p.step_length_model;
  o.step_k = p.step_k;
  o.declination_deg += p.heading_offset_deg;
  return o;
}

}  // namespace headway
