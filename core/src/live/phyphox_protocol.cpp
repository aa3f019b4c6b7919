// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/live/phyphox_protocol.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

namespace headway {
namespace {

using nlohmann::json;

json parse_json(std::string_view text, const char* what) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    throw PhyphoxReplyError(std::string(what) + " is not JSON (at byte " + std::to_string(e.byte) + ")");
  } catch (const json::exception& e) {  // a number too large for a double (out_of_range 406), and the like
    throw PhyphoxReplyError(std::string(what) + " is not JSON that phyphox sends: " + e.what());
  }
}

// The "buffer" array of one named buffer in the reply, or nullptr when the reply lacks it.
const json* buffer_values(const json& buffers, const std::string& name) {
  const auto it = buffers.find(name);
  if (it == buffers.end()) return nullptr;
  if (!it->is_object()) throw PhyphoxReplyError("buffer '" + name + "' is not an object");
  const auto values = it->find("buffer");
  if (values == it->end() || !values->is_array()) {
    throw PhyphoxReplyError("buffer '" + name + "' has no \"buffer\" array");
  }
  return &*values;
}

double element(const json& values, std::size_t k, const std::string& name) {
  const json& v = values[k];
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!v.is_number()) {
    throw PhyphoxReplyError("buffer '" + name + "' element " + std::to_string(k) + " is " + v.type_name() +
                            ", not a number");
  }
  return v.get<double>();
}

PhyphoxStatus read_status(const json& reply) {
  const auto it = reply.find("status");
  if (it == reply.end() || !it->is_object()) throw PhyphoxReplyError("the reply has no \"status\" object");
  PhyphoxStatus s;
  const auto session = it->find("session");
  if (session != it->end()) {
    if (session->is_string()) s.session = session->get<std::string>();
    else if (session->is_number()) s.session = session->dump();
    else throw PhyphoxReplyError("status \"session\" is " + std::string(session->type_name()));
  }
  const auto measuring = it->find("measuring");
  if (measuring == it->end() || !measuring->is_boolean()) {
    throw PhyphoxReplyError("status has no boolean \"measuring\"");
  }
  s.measuring = measuring->get<bool>();
  return s;
}

// One sensor's chunk from its time buffer and value buffers; empty when the reply has none of them.
SampleChunk read_chunk(const json& buffers, const PhyphoxSensorBuffers& b) {
  SampleChunk chunk;
  chunk.sensor = b.sensor;
  const json* times = buffer_values(buffers, b.time);
  std::vector<const json*> values;
  for (const auto& name : b.values) values.push_back(buffer_values(buffers, name));
  const bool any = times || std::any_of(values.begin(), values.end(), [](const json* v) { return v; });
  if (!any && !b.required) return chunk;
  if (!times) throw PhyphoxReplyError("the reply has no buffer '" + b.time + "'");
  for (std::size_t c = 0; c < values.size(); ++c) {
    if (!values[c]) throw PhyphoxReplyError("the reply has no buffer '" + b.values[c] + "'");
    if (values[c]->size() != times->size()) {
      throw PhyphoxReplyError("buffer '" + b.values[c] + "' has " + std::to_string(values[c]->size()) +
                              " values but its time buffer '" + b.time + "' has " + std::to_string(times->size()));
    }
  }
  chunk.samples.resize(times->size());
  for (std::size_t k = 0; k < times->size(); ++k) {
    LiveSample& s = chunk.samples[k];
    s.t_s = element(*times, k, b.time);
    for (std::size_t c = 0; c < values.size(); ++c) s.v[c] = element(*values[c], k, b.values[c]);
  }
  return chunk;
}

}  // namespace

std::string shortest_decimal(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

const std::vector<PhyphoxSensorBuffers>& headway_phyphox_buffers() {
  static const std::vector<PhyphoxSensorBuffers> buffers{
      {LiveSensor::accelerometer, "acc_time", {"accX", "accY", "accZ"}, true},
      {LiveSensor::gyroscope, "gyr_time", {"gyrX", "gyrY", "gyrZ"}, true},
      {LiveSensor::magnetometer, "mag_time", {"magX", "magY", "magZ"}, true},
      {LiveSensor::orientation, "att_time", {"attW", "attX", "attY", "attZ"}, false},
  };
  return buffers;
}

std::string phyphox_get_query(const std::vector<PhyphoxSensorBuffers>& buffers,
                              const std::map<LiveSensor, double>& last_seen_t_s) {
  std::string q = "/get?";
  for (const auto& b : buffers) {
    const auto seen = last_seen_t_s.find(b.sensor);
    const std::string from = seen == last_seen_t_s.end() ? std::string() : shortest_decimal(seen->second);
    if (q.size() > 5) q += '&';
    q += b.time + '=' + (from.empty() ? "full" : from);
    for (const auto& v : b.values) q += '&' + v + '=' + (from.empty() ? "full" : from + '|' + b.time);
  }
  return q;
}

PhyphoxReply parse_phyphox_get_reply(std::string_view text, const std::vector<PhyphoxSensorBuffers>& buffers) {
  const json reply = parse_json(text, "the /get reply");
  if (!reply.is_object()) throw PhyphoxReplyError("the /get reply is " + std::string(reply.type_name()) + ", not an object");
  const auto buf = reply.find("buffer");
  if (buf == reply.end() || !buf->is_object()) throw PhyphoxReplyError("the reply has no \"buffer\" object");
  PhyphoxReply out;
  out.status = read_status(reply);
  for (const auto& b : buffers) {
    SampleChunk chunk = read_chunk(*buf, b);
    if (!chunk.samples.empty()) out.chunks.push_back(std::move(chunk));
  }
  return out;
}

std::vector<std::string> phyphox_missing_buffers(std::string_view config_json,
                                                 const std::vector<PhyphoxSensorBuffers>& buffers) {
  const json config = parse_json(config_json, "the /config reply");
  const auto list = config.is_object() ? config.find("buffers") : config.end();
  if (!config.is_object() || list == config.end() || !list->is_array()) {
    throw PhyphoxReplyError("the /config reply has no \"buffers\" array");
  }
  std::vector<std::string> names;
  for (const auto& b : *list) {
    if (b.is_object() && b.contains("name") && b["name"].is_string()) names.push_back(b["name"].get<std::string>());
  }
  std::vector<std::string> missing;
  for (const auto& b : buffers) {
    if (!b.required) continue;
    std::vector<std::string> all = b.values;
    all.push_back(b.time);
    for (const auto& n : all) {
      if (std::find(names.begin(), names.end(), n) == names.end()) missing.push_back(n);
    }
  }
  return missing;
}

}  // namespace headway
