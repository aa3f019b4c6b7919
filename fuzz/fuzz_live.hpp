// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the phyphox reply fuzz target does with one input: the bytes as a phone's /get reply, read
// into chunks and written to a live recording. A reply may be refused, but only with
// PhyphoxReplyError and a message; what is accepted must be written without a crash, and the
// recording then holds only samples whose times increase per sensor.
#include <cmath>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "headway/live/live_recording.hpp"
#include "headway/live/phyphox_protocol.hpp"

namespace headway::fuzz {

inline void phyphox_reply(std::string_view in) {
  PhyphoxReply reply;
  try {
    reply = parse_phyphox_get_reply(in, headway_phyphox_buffers());
  } catch (const PhyphoxReplyError& e) {
    if (std::string_view(e.what()).empty()) throw FuzzFinding("a phyphox reply refused without a message");
    return;
  }
  static ScratchFolder folder;
  LiveRecording recording((folder.path() / "live.csv").string(), "fuzz");
  for (const SampleChunk& chunk : reply.chunks) {
    if (chunk.samples.empty()) throw FuzzFinding("a chunk without samples");
    recording.add(chunk, 0.0);
  }
  for (LiveSensor s : kLiveSensors) {
    const LiveSensorFigures& f = recording.figures()[s];
    if (f.written > 0 && !(f.last_t_s >= f.first_t_s)) throw FuzzFinding("a sensor's written times decrease");
    if (f.written > 0 && (!std::isfinite(f.first_t_s) || !std::isfinite(f.last_t_s))) {
      throw FuzzFinding("a sample written with a time not finite");
    }
  }
  recording.close();
}

}  // namespace headway::fuzz
