// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A recording served as phyphox serves a measurement, for testing the live client without a phone:
// the buffers of Headway's experiment (headway_phyphox_buffers) filled up to an experiment time,
// answered as phyphox's /get answers (full, above a threshold of a time buffer, or the last value),
// with optional faults: a reply dropped with its samples lost, a reply that repeats samples already
// sent, a reply that holds one sensor's new samples back until the next.
#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "headway/io/recording.hpp"
#include "headway/live/phyphox_protocol.hpp"

namespace headway {

/// Every N-th /get request (0: never) is dropped, repeats, or is late.
struct ReplayFaults {
  std::size_t drop_every = 0;       ///< no answer; the samples it would have had are lost
  std::size_t duplicate_every = 0;  ///< the answer repeats the samples of the duplicate_span_s before it
  std::size_t late_every = 0;       ///< one sensor's new samples (in turn) held back to the next answer
  double duplicate_span_s = 0.5;
};

struct ReplayAnswer {
  bool dropped = false;  ///< close the connection without an answer
  std::string body;      ///< the JSON reply
};

class PhyphoxReplay {
 public:
  /// The recording's accelerometer, gyroscope, magnetometer and orientation (as quaternions) on
  /// the clock of its first sample, which is 0 s, as phyphox's experiment time is.
  PhyphoxReplay(const Recording& rec, ReplayFaults faults, std::string session);

  /// The experiment time of the last sample: the walk ends there.
  double span_s() const { return span_s_; }
  /// The recording's time of experiment time 0.
  double origin_t_s() const { return origin_t_s_; }

  /// The answer to `/get?QUERY` (`query`: what follows '?', percent-encoded or not) with the
  /// samples up to experiment time `now_s`; `measuring` goes into the status.
  ReplayAnswer get(std::string_view query, double now_s, bool measuring);
  /// The answer to /config: the experiment's title and buffers.
  std::string config() const;
  /// /control's answer: {"result": ok}.
  static std::string control_result(bool ok);
  /// Forgets the faults' lost spans (a /control?cmd=clear restarts the buffers).
  void clear();
  std::size_t gets() const { return gets_; }
  std::size_t dropped() const { return dropped_; }

 private:
  struct Stream {
    PhyphoxSensorBuffers buffers;
    std::vector<double> t_s;
    std::vector<std::array<double, 4>> v;
    std::vector<std::pair<double, double>> lost;  ///< spans (from, to] a dropped reply took
  };
  std::vector<std::size_t> select(const Stream& s, const std::string& mode, double now_s, bool duplicate,
                                  bool late) const;

  std::vector<Stream> streams_;
  ReplayFaults faults_;
  std::string session_;
  double origin_t_s_ = 0.0, span_s_ = 0.0;
  std::size_t gets_ = 0, dropped_ = 0;
};

/// Percent-decodes a URL component ("%7C" is '|', '+' stays '+').
std::string percent_decode(std::string_view text);

}  // namespace headway
