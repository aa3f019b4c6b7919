// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// `live`'s link to the phone: it checks the experiment (/config), starts the measurement, polls
// /get for what is new and writes it to a live recording, says the link's figures once a second,
// retries a dropped link and says what it missed, and ends when the walk does.
#include <atomic>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "headway/live/live_recording.hpp"

namespace headway::phone {

struct LiveSessionOptions {
  std::string address;      ///< host:port, or a URL
  bool start = true;        ///< send /control?cmd=start
  int poll_ms = 100;        ///< time from one /get to the next
  double idle_s = 5.0;      ///< the walk has ended when no sample came for this long
  double max_seconds = 0.0; ///< 0: no limit
  int timeout_ms = 2000;    ///< one request's longest wait
};

/// What a caller does with the link as it runs (the window's live walk; the CLI needs none).
struct LiveSessionHooks {
  /// Each reply's samples as `rec` accepted them (what the saved recording holds), one sensor a call.
  std::function<void(const SampleChunk& accepted)> samples;
  /// After each poll, answered or not, with the seconds since the link started.
  std::function<void(double now_s)> after_poll;
  /// A line about the link (lost, back, its figures once a second, the end); default: stderr.
  std::function<void(const std::string& line)> say;
  /// Set to end the walk (the measurement is stopped on the phone when the link started it);
  /// without it, Ctrl-C ends it.
  const std::atomic<bool>* stop = nullptr;
};

/// Runs the link until the walk ends; the samples go to `rec`. Returns what the link did (for
/// link.json): the reason it ended, requests, failures, the link's losses and the figures.
/// Throws std::runtime_error when the phone never answered or runs another experiment.
nlohmann::json run_live_session(const LiveSessionOptions& options, LiveRecording& rec, const LiveSessionHooks& hooks = {});

/// One line of the link's figures: the time reached, samples per second of each sensor, the
/// delay, the gaps and the duplicates.
std::string link_figures_line(const LinkFigures& f);

}  // namespace headway::phone
