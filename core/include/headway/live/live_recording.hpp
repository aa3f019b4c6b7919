// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A walk recorded as it streams in: chunks of samples per sensor, possibly late, repeated or with
// gaps, appended to a Headway CSV (docs/formats.md) that Headway's reader reads. What a reader
// refuses a live stream only warns about and goes on: a sample not after the last one written of
// its sensor is dropped (a duplicate when its time was written, stale otherwise), a non-finite one
// is dropped, implausible units are said once. The file is flushed after every chunk, so a crash
// loses at most the chunk being written.
#include <array>
#include <cstdio>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "headway/base/diagnostics.hpp"
#include "headway/live/live_samples.hpp"

namespace headway {

/// The header of the CSV a live recording writes: one row a sample, the other sensors' fields empty.
inline constexpr const char* kLiveCsvHeader = "t_s,acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z,mag_x,mag_y,mag_z,yaw_deg";

/// An interval between two written samples of one sensor over kGapIntervals times its typical one.
inline constexpr double kGapIntervals = 5.0;

struct LiveSensorFigures {
  std::size_t written = 0;
  std::size_t duplicates = 0;  ///< dropped: the time of a sample already written
  std::size_t stale = 0;       ///< dropped: older than the last sample written, not seen before
  std::size_t invalid = 0;     ///< dropped: a time or value not finite
  std::size_t gaps = 0;
  double gap_s = 0.0;          ///< the gaps' total, less one typical interval each
  double rate_hz = 0.0;        ///< over the last kRateWindowS of the sensor's own clock
  double first_t_s = 0.0, last_t_s = 0.0;  ///< of the samples written (valid when written > 0)
};

struct LiveGap {
  LiveSensor sensor = LiveSensor::accelerometer;
  double from_t_s = 0.0, to_t_s = 0.0;  ///< the written samples either side
};

struct LinkFigures {
  std::array<LiveSensorFigures, kLiveSensors.size()> sensors{};  ///< indexed by LiveSensor
  std::size_t chunks = 0;
  /// How much later than the quickest chunk so far the last one arrived, against its newest sample
  /// (the phone's clock taken to run at the wall's rate); 0 for the quickest.
  double delay_s = 0.0;
  double delay_max_s = 0.0;
  const LiveSensorFigures& operator[](LiveSensor s) const { return sensors[static_cast<std::size_t>(s)]; }
};

class LiveRecording {
 public:
  static constexpr double kRateWindowS = 2.0;
  static constexpr std::size_t kKeptGaps = 100;

  /// Creates (or empties) the CSV at `csv_path` and writes its header; `source` (the phone's
  /// address) names the stream in warnings. Throws std::runtime_error naming the path on failure.
  LiveRecording(std::string csv_path, std::string source);
  ~LiveRecording();
  LiveRecording(const LiveRecording&) = delete;
  LiveRecording& operator=(const LiveRecording&) = delete;

  /// Appends the chunk's new samples and flushes; `received_s` is when the chunk arrived, on a
  /// steady clock in seconds. Returns how many samples were written; `accepted`, when given, gets
  /// them (what a live analysis takes: the samples the saved recording holds).
  std::size_t add(const SampleChunk& chunk, double received_s, SampleChunk* accepted = nullptr);

  const LinkFigures& figures() const { return figures_; }
  /// The first kKeptGaps gaps, in the order found.
  const std::vector<LiveGap>& gaps() const { return gaps_; }
  /// The newest time written of each sensor that has written one: where the next query starts.
  std::map<LiveSensor, double> last_written_t_s() const;
  /// The warnings so far (repeated kinds counted).
  std::vector<Diagnostic> warnings() const;
  const std::string& path() const { return path_; }
  /// Flushes and closes the file; add() after it throws.
  void close();

 private:
  struct Stream {
    std::deque<double> recent_t_s;      ///< the last times written, oldest first, for duplicates
    std::deque<double> intervals_s;     ///< the last intervals, for the typical one
    std::deque<double> window_t_s;      ///< the times within kRateWindowS of the newest
    std::vector<double> magnitudes;     ///< until the units are checked
    bool units_checked = false;
  };
  bool accept(LiveSensor sensor, const LiveSample& s);
  void check_units(LiveSensor sensor, Stream& st);
  void append_row(LiveSensor sensor, const LiveSample& s, std::string& out) const;

  std::string path_, source_;
  std::FILE* file_ = nullptr;
  std::array<Stream, kLiveSensors.size()> streams_{};
  LinkFigures figures_;
  std::vector<LiveGap> gaps_;
  DiagnosticSink sink_;
  double quickest_offset_s_ = 0.0;
  bool any_chunk_ = false;
};

}  // namespace headway
