// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/live/phyphox_replay.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>

#include "headway/io/orientation_math.hpp"

namespace headway {
namespace {

using nlohmann::json;

struct QueryItem {
  std::string name;
  std::string value;  ///< empty without '='
};

std::vector<QueryItem> parse_query(std::string_view query) {
  std::vector<QueryItem> items;
  while (!query.empty()) {
    const std::size_t amp = query.find('&');
    const std::string_view item = query.substr(0, amp);
    query = amp == std::string_view::npos ? std::string_view() : query.substr(amp + 1);
    if (item.empty()) continue;
    const std::size_t eq = item.find('=');
    items.push_back({percent_decode(item.substr(0, eq)),
                     eq == std::string_view::npos ? std::string() : percent_decode(item.substr(eq + 1))});
  }
  return items;
}

std::optional<double> parse_number(std::string_view text) {
  double v = 0.0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size()) return std::nullopt;
  return v;
}

// The threshold of a mode "T" or "T|REF", or nullopt for "full" and "" (and anything unreadable).
std::optional<double> threshold_of(const std::string& mode) {
  if (mode.empty() || mode == "full") return std::nullopt;
  return parse_number(std::string_view(mode).substr(0, mode.find('|')));
}

template <class Sample>
void add_vec3(std::vector<double>& t, std::vector<std::array<double, 4>>& v, const std::vector<Sample>& samples) {
  for (const auto& s : samples) {
    t.push_back(s.t_s);
    v.push_back({s.x, s.y, s.z, 0.0});
  }
}

}  // namespace

std::string percent_decode(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t k = 0; k < text.size(); ++k) {
    unsigned value = 0;
    if (text[k] == '%' && k + 2 < text.size() &&
        std::from_chars(text.data() + k + 1, text.data() + k + 3, value, 16).ptr == text.data() + k + 3) {
      out += static_cast<char>(value);
      k += 2;
    } else {
      out += text[k];
    }
  }
  return out;
}

PhyphoxReplay::PhyphoxReplay(const Recording& rec, ReplayFaults faults, std::string session)
    : faults_(faults), session_(std::move(session)) {
  for (const auto& b : headway_phyphox_buffers()) {
    Stream s;
    s.buffers = b;
    if (b.sensor == LiveSensor::accelerometer) add_vec3(s.t_s, s.v, rec.accel);
    if (b.sensor == LiveSensor::gyroscope) add_vec3(s.t_s, s.v, rec.gyro);
    if (b.sensor == LiveSensor::magnetometer) add_vec3(s.t_s, s.v, rec.mag);
    if (b.sensor == LiveSensor::orientation) {
      for (const auto& o : rec.orientation) {
        s.t_s.push_back(o.t_s);
        s.v.push_back(quaternion_from_orientation(o));
      }
    }
    streams_.push_back(std::move(s));
  }
  origin_t_s_ = std::numeric_limits<double>::infinity();
  double last = -std::numeric_limits<double>::infinity();
  for (const auto& s : streams_) {
    if (s.t_s.empty()) continue;
    origin_t_s_ = std::min(origin_t_s_, s.t_s.front());
    last = std::max(last, s.t_s.back());
  }
  if (!std::isfinite(origin_t_s_)) origin_t_s_ = last = 0.0;
  for (auto& s : streams_) {
    for (double& t : s.t_s) t -= origin_t_s_;
  }
  span_s_ = last - origin_t_s_;
}

std::vector<std::size_t> PhyphoxReplay::select(const Stream& s, const std::string& mode, double now_s, bool duplicate,
                                               bool late) const {
  const auto& t = s.t_s;
  const auto end = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), now_s) - t.begin());
  auto kept = [&](std::size_t i) {
    return std::none_of(s.lost.begin(), s.lost.end(), [&](const auto& span) { return t[i] > span.first && t[i] <= span.second; });
  };
  std::vector<std::size_t> out;
  std::size_t begin = 0;
  if (mode.empty()) {
    if (end > 0) begin = end - 1;
  } else if (const auto threshold = threshold_of(mode)) {
    begin = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), *threshold) - t.begin());
    if (duplicate) {
      const auto from = std::upper_bound(t.begin(), t.end(), *threshold - faults_.duplicate_span_s) - t.begin();
      for (auto i = static_cast<std::size_t>(from); i < std::min(begin, end); ++i) {
        if (kept(i)) out.push_back(i);
      }
    }
    if (late) return out;
  } else if (mode != "full") {
    return out;
  }
  for (std::size_t i = begin; i < end; ++i) {
    if (kept(i)) out.push_back(i);
  }
  return out;
}

ReplayAnswer PhyphoxReplay::get(std::string_view query, double now_s, bool measuring) {
  const auto items = parse_query(query);
  const std::size_t n = ++gets_;
  auto every = [n](std::size_t k) { return k > 0 && n % k == 0; };
  // The stream and component (-1: the time buffer) of each buffer's name.
  auto locate = [&](const std::string& name) -> std::pair<Stream*, int> {
    for (auto& s : streams_) {
      if (s.buffers.time == name) return {&s, -1};
      const auto it = std::find(s.buffers.values.begin(), s.buffers.values.end(), name);
      if (it != s.buffers.values.end()) return {&s, static_cast<int>(it - s.buffers.values.begin())};
    }
    return {nullptr, 0};
  };
  if (every(faults_.drop_every)) {
    ++dropped_;
    for (const auto& item : items) {
      const auto [stream, component] = locate(item.name);
      if (!stream) continue;
      const double from = threshold_of(item.value).value_or(-std::numeric_limits<double>::infinity());
      if (from < now_s) stream->lost.emplace_back(from, now_s);
    }
    return {true, {}};
  }
  const bool duplicate = every(faults_.duplicate_every);
  const std::size_t late_stream = every(faults_.late_every) ? (n / faults_.late_every) % 3 : streams_.size();
  json buffers = json::object();
  for (const auto& item : items) {
    const auto [stream, component] = locate(item.name);
    if (!stream) continue;
    const bool late = static_cast<std::size_t>(stream - streams_.data()) == late_stream;
    json values = json::array();
    for (std::size_t i : select(*stream, item.value, now_s, duplicate, late)) {
      values.push_back(component < 0 ? stream->t_s[i] : stream->v[i][static_cast<std::size_t>(component)]);
    }
    const char* mode = item.value.empty() ? "single" : item.value == "full" ? "full" : "partial";
    buffers[item.name] = {{"size", 0}, {"updateMode", mode}, {"buffer", std::move(values)}};
  }
  const json reply = {{"buffer", std::move(buffers)},
                      {"status", {{"session", session_}, {"measuring", measuring}, {"timedRun", false}, {"countDown", 0}}}};
  return {false, reply.dump()};
}

std::string PhyphoxReplay::config() const {
  json buffers = json::array();
  for (const auto& s : streams_) {
    buffers.push_back({{"name", s.buffers.time}, {"size", 0}});
    for (const auto& v : s.buffers.values) buffers.push_back({{"name", v}, {"size", 0}});
  }
  return json{{"title", "Headway PDR (headway-cli serve-phone)"}, {"category", "Headway"}, {"buffers", buffers}}.dump();
}

std::string PhyphoxReplay::control_result(bool ok) { return json{{"result", ok}}.dump(); }

void PhyphoxReplay::clear() {
  for (auto& s : streams_) s.lost.clear();
}

}  // namespace headway
