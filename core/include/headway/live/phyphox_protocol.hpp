// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// phyphox's remote-access REST interface, the client's side: the buffers of Headway's experiment
// (resources/phyphox/headway.phyphox), the incremental /get query, and its JSON reply read into
// chunks of samples. phyphox answers `/get?B=T|TB` with the values of buffer B whose matching
// element of the time buffer TB is greater than T, `/get?TB=T` with TB's own values above T, and
// `/get?B=full` with the whole buffer; the reply is
//   {"buffer": {B: {"size": N, "updateMode": "full|partial|single", "buffer": [v, ...]}, ...},
//    "status": {"session": ID, "measuring": bool, ...}}
// with NaN sent as null.
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "headway/live/live_samples.hpp"

namespace headway {

/// One sensor's buffers: its time buffer and its value buffers (3, or 4 for the quaternion w, x, y, z).
struct PhyphoxSensorBuffers {
  LiveSensor sensor = LiveSensor::accelerometer;
  std::string time;
  std::vector<std::string> values;
  bool required = true;  ///< false for the orientation, which phones without one leave empty
};

/// The buffers of resources/phyphox/headway.phyphox: acc_time, accX, accY, accZ; gyr_time, gyrX, ...;
/// mag_time, magX, ...; att_time, attW, attX, attY, attZ.
const std::vector<PhyphoxSensorBuffers>& headway_phyphox_buffers();

/// The query for what is new: each sensor's buffers above the last time seen of that sensor (its
/// own, so a sensor whose samples came late is asked again from where it stopped), the whole buffer
/// for a sensor not seen yet. Times are written in the shortest form that reads back exactly.
/// Example: "/get?acc_time=1.25&accX=1.25|acc_time&...".
std::string phyphox_get_query(const std::vector<PhyphoxSensorBuffers>& buffers,
                              const std::map<LiveSensor, double>& last_seen_t_s);

/// A reply that is not what phyphox sends: what is wrong and where (the buffer, the element).
class PhyphoxReplyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PhyphoxStatus {
  std::string session;
  bool measuring = false;
};

struct PhyphoxReply {
  std::vector<SampleChunk> chunks;  ///< one per sensor that brought samples
  PhyphoxStatus status;
};

/// Reads a /get reply. A required sensor's buffer missing, a time and a value buffer of different
/// lengths, an element that is neither a number nor null, a reply that is not JSON or lacks
/// "buffer" or "status": a PhyphoxReplyError. null (phyphox's NaN) becomes NaN in the sample,
/// for the recording's checks to count.
PhyphoxReply parse_phyphox_get_reply(std::string_view json, const std::vector<PhyphoxSensorBuffers>& buffers);

/// The buffers of `buffers` that a /config reply ({"buffers": [{"name": ...}, ...], ...}) does not
/// name, required ones only: empty when the phone runs Headway's experiment.
std::vector<std::string> phyphox_missing_buffers(std::string_view config_json,
                                                 const std::vector<PhyphoxSensorBuffers>& buffers);

/// The shortest decimal text that reads back to the same double.
std::string shortest_decimal(double v);

}  // namespace headway
