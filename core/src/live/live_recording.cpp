// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/live/live_recording.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "headway/io/orientation_math.hpp"
#include "headway/live/phyphox_protocol.hpp"

namespace headway {
namespace {

constexpr std::size_t kRecentTimes = 1024;   // times kept per sensor to tell a duplicate from a stale sample
constexpr std::size_t kIntervalsKept = 32;   // intervals the typical one is the median of
constexpr std::size_t kIntervalsForGaps = 10;
constexpr std::size_t kSamplesForUnits = 50;

std::size_t index(LiveSensor s) { return static_cast<std::size_t>(s); }

double median(std::deque<double> v) {
  std::vector<double> w(v.begin(), v.end());
  std::nth_element(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(w.size() / 2), w.end());
  return w[w.size() / 2];
}

double magnitude(LiveSensor sensor, const LiveSample& s) {
  const double sq = s.v[0] * s.v[0] + s.v[1] * s.v[1] + s.v[2] * s.v[2];
  return std::sqrt(sensor == LiveSensor::orientation ? sq + s.v[3] * s.v[3] : sq);
}

// What is implausible about a sensor's median magnitude, or empty.
std::string implausible_units(LiveSensor sensor, double m) {
  switch (sensor) {
    case LiveSensor::accelerometer:
      if (m < 3.0) return "looks like g or acceleration without gravity, not m/s^2 with gravity";
      if (m > 30.0) return "is over 3 g while the phone is carried";
      return {};
    case LiveSensor::gyroscope:
      return m > 10.0 ? "looks like deg/s, not rad/s" : std::string();
    case LiveSensor::magnetometer:
      return m < 5.0 || m > 500.0 ? "is not the Earth's field in µT (25 to 65 µT)" : std::string();
    case LiveSensor::orientation:
      return std::abs(m - 1.0) > 0.1 ? "is not a unit quaternion" : std::string();
  }
  return {};
}

}  // namespace

LiveRecording::LiveRecording(std::string csv_path, std::string source)
    : path_(std::move(csv_path)), source_(std::move(source)) {
  file_ = std::fopen(path_.c_str(), "wb");
  if (!file_) throw std::runtime_error(path_ + ": cannot write: " + std::strerror(errno));
  const std::string header = std::string(kLiveCsvHeader) + '\n';
  if (std::fwrite(header.data(), 1, header.size(), file_) != header.size() || std::fflush(file_) != 0) {
    throw std::runtime_error(path_ + ": cannot write: " + std::strerror(errno));
  }
}

LiveRecording::~LiveRecording() {
  if (file_) std::fclose(file_);
}

void LiveRecording::close() {
  if (!file_) return;
  const bool ok = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok) throw std::runtime_error(path_ + ": cannot write: " + std::strerror(errno));
}

bool LiveRecording::accept(LiveSensor sensor, const LiveSample& s) {
  Stream& st = streams_[index(sensor)];
  LiveSensorFigures& f = figures_.sensors[index(sensor)];
  const std::size_t used = sensor == LiveSensor::orientation ? 4 : 3;
  bool finite = std::isfinite(s.t_s);
  for (std::size_t c = 0; c < used; ++c) finite = finite && std::isfinite(s.v[c]);
  const std::string name = to_string(sensor);
  if (!finite) {
    ++f.invalid;
    sink_.warn(source_, 0, name + " sample at t = " + shortest_decimal(s.t_s) + " s is not finite; dropped",
               name + " not finite");
    return false;
  }
  if (f.written > 0 && s.t_s <= f.last_t_s) {
    const bool seen = std::binary_search(st.recent_t_s.begin(), st.recent_t_s.end(), s.t_s);
    ++(seen ? f.duplicates : f.stale);
    if (!seen) {
      sink_.warn(source_, 0, name + " sample at t = " + shortest_decimal(s.t_s) + " s is older than the last written (" +
                                 shortest_decimal(f.last_t_s) + " s); dropped",
                 name + " stale");
    }
    return false;
  }
  if (f.written > 0) {
    const double dt = s.t_s - f.last_t_s;
    if (st.intervals_s.size() >= kIntervalsForGaps) {
      const double typical = median(st.intervals_s);
      if (dt > kGapIntervals * typical) {
        ++f.gaps;
        f.gap_s += dt - typical;
        if (gaps_.size() < kKeptGaps) gaps_.push_back({sensor, f.last_t_s, s.t_s});
      }
    }
    st.intervals_s.push_back(dt);
    if (st.intervals_s.size() > kIntervalsKept) st.intervals_s.pop_front();
  } else {
    f.first_t_s = s.t_s;
  }
  f.last_t_s = s.t_s;
  ++f.written;
  st.recent_t_s.push_back(s.t_s);
  if (st.recent_t_s.size() > kRecentTimes) st.recent_t_s.pop_front();
  st.window_t_s.push_back(s.t_s);
  while (st.window_t_s.front() < s.t_s - kRateWindowS) st.window_t_s.pop_front();
  if (!st.units_checked) {
    st.magnitudes.push_back(magnitude(sensor, s));
    if (st.magnitudes.size() >= kSamplesForUnits) check_units(sensor, st);
  }
  return true;
}

void LiveRecording::check_units(LiveSensor sensor, Stream& st) {
  const double m = median(std::deque<double>(st.magnitudes.begin(), st.magnitudes.end()));
  const std::string what = implausible_units(sensor, m);
  if (!what.empty()) {
    sink_.warn(source_, 0, std::string(to_string(sensor)) + ": the median magnitude of the first " +
                               std::to_string(st.magnitudes.size()) + " samples, " + shortest_decimal(m) + ", " + what);
  }
  st.units_checked = true;
  st.magnitudes = {};
}

void LiveRecording::append_row(LiveSensor sensor, const LiveSample& s, std::string& out) const {
  out += shortest_decimal(s.t_s);
  const std::size_t first_field = 3 * index(sensor);  // acc 0, gyro 3, mag 6, yaw 9 (after t_s)
  for (std::size_t k = 0; k < 10; ++k) {
    out += ',';
    if (sensor == LiveSensor::orientation) {
      if (k == 9) out += shortest_decimal(orientation_from_quaternion(s.t_s, s.v[0], s.v[1], s.v[2], s.v[3]).yaw_deg);
    } else if (k >= first_field && k < first_field + 3) {
      out += shortest_decimal(s.v[k - first_field]);
    }
  }
  out += '\n';
}

std::size_t LiveRecording::add(const SampleChunk& chunk, double received_s, SampleChunk* accepted) {
  if (!file_) throw std::runtime_error(path_ + ": the live recording is closed");
  std::string rows;
  std::size_t written = 0;
  if (accepted) {
    accepted->sensor = chunk.sensor;
    accepted->samples.clear();
  }
  for (const LiveSample& s : chunk.samples) {
    if (!accept(chunk.sensor, s)) continue;
    append_row(chunk.sensor, s, rows);
    if (accepted) accepted->samples.push_back(s);
    ++written;
  }
  if (std::fwrite(rows.data(), 1, rows.size(), file_) != rows.size() || std::fflush(file_) != 0) {
    throw std::runtime_error(path_ + ": cannot write: " + std::strerror(errno));
  }
  LiveSensorFigures& f = figures_.sensors[index(chunk.sensor)];
  const Stream& st = streams_[index(chunk.sensor)];
  if (st.window_t_s.size() >= 2) {
    f.rate_hz = static_cast<double>(st.window_t_s.size() - 1) / (st.window_t_s.back() - st.window_t_s.front());
  }
  ++figures_.chunks;
  if (written > 0) {
    const double offset_s = received_s - f.last_t_s;
    if (!any_chunk_ || offset_s < quickest_offset_s_) quickest_offset_s_ = offset_s;
    any_chunk_ = true;
    figures_.delay_s = offset_s - quickest_offset_s_;
    figures_.delay_max_s = std::max(figures_.delay_max_s, figures_.delay_s);
  }
  return written;
}

std::map<LiveSensor, double> LiveRecording::last_written_t_s() const {
  std::map<LiveSensor, double> out;
  for (LiveSensor s : kLiveSensors) {
    if (figures_[s].written > 0) out[s] = figures_[s].last_t_s;
  }
  return out;
}

std::vector<Diagnostic> LiveRecording::warnings() const {
  DiagnosticSink copy = sink_;
  return copy.take();
}

}  // namespace headway
