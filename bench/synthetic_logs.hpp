// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Long synthetic logs for the benchmarks, in the IPIN and MS formats, with realistic record mix
// and number widths (values are a plausible walk, not a simulation).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>

namespace headway::bench {

inline std::string synthetic_ipin_log(double duration_s) {
  std::string out = "% LogFile created by the 'GetSensorData' App for Android.\n";
  char line[160];
  const double sensor0 = 82183.7920;
  for (int i = 0; i * 0.01 < duration_s; ++i) {
    const double t = i * 0.01;
    const double a = 1.5 * std::sin(2 * 3.14159 * 1.8 * t);
    std::snprintf(line, sizeof line, "GYRO;%.4f;%.4f;%.5f;%.5f;%.5f;3\n", t + 0.003, sensor0 + t, 0.1 * a, -0.05 * a, 0.02);
    out += line;
    if (i % 2 == 0) {
      std::snprintf(line, sizeof line, "ACCE;%.4f;%.4f;%.5f;%.5f;%.5f;3\n", t + 0.004, sensor0 + t, 0.3 * a, 0.5 + a, 9.81 + a);
      out += line;
      std::snprintf(line, sizeof line, "MAGN;%.4f;%.4f;%.5f;%.5f;%.5f;3\n", t + 0.004, sensor0 + t, -21.48 + a, -29.04, -17.94);
      out += line;
      std::snprintf(line, sizeof line, "AHRS;%.4f;%.4f;%.6f;%.6f;%.6f;%.8f;%.8f;%.8f;3\n", t + 0.005, sensor0 + t, 39.77,
                    15.12, -130.84 + a, 0.2528, -0.2551, -0.8291);
      out += line;
    }
    if (i % 100 == 0) {
      std::snprintf(line, sizeof line, "PRES;%.4f;%.4f;964.1234;3\n", t + 0.001, sensor0 + t);
      out += line;
    }
    if (i % 1000 == 0) {
      std::snprintf(line, sizeof line, "POSI;%.4f;%d;49.461282667648;11.111404024309;-2;100\n", t, i / 1000 + 1);
      out += line;
    }
  }
  return out;
}

inline std::string synthetic_msilc_trace(double duration_s) {
  std::string out = "#\tstartTime:1574567416699\n";
  char line[160];
  const long long t0 = 1574567416699LL;
  for (int i = 0; i * 0.02 < duration_s; ++i) {
    const long long t = t0 + i * 20;
    const double a = 1.5 * std::sin(2 * 3.14159 * 1.8 * i * 0.02);
    std::snprintf(line, sizeof line, "%lld\tTYPE_ACCELEROMETER\t%.7f\t%.7f\t%.6f\t2\n", t, 0.3 * a, 0.5 + a, 9.81 + a);
    out += line;
    std::snprintf(line, sizeof line, "%lld\tTYPE_MAGNETIC_FIELD\t%.6f\t%.7f\t%.5f\t3\n", t, 23.66 + a, 2.27, -47.94);
    out += line;
    std::snprintf(line, sizeof line, "%lld\tTYPE_GYROSCOPE\t%.8f\t%.9f\t%.8f\t3\n", t, 0.1 * a, -0.05, 0.02);
    out += line;
    std::snprintf(line, sizeof line, "%lld\tTYPE_ROTATION_VECTOR\t%.9f\t%.8f\t%.8f\t3\n", t, -0.0088, 0.0335, 0.6179);
    out += line;
    std::snprintf(line, sizeof line, "%lld\tTYPE_GYROSCOPE_UNCALIBRATED\t%.8f\t%.8f\t%.7f\t0.0018\t0.0021\t9.3E-4\t3\n", t,
                  0.1 * a, -0.03, -0.22);
    out += line;
    if (i % 250 == 0) {
      std::snprintf(line, sizeof line, "%lld\tTYPE_WAYPOINT\t%.5f\t%.5f\n", t, 92.3 + i * 0.001, 143.6);
      out += line;
    }
  }
  return out;
}

/// A long IPIN log made by repeating a real one (IPIN 2023 trial 22 in the benchmarks) until it
/// covers duration_s: the comment header once, then the records again and again, each repetition's
/// AppTs (field 2) and sensor timestamp (field 3 of the records that have one) shifted by the
/// repetition's start, and POSI's counter continued. Every repetition keeps the original's bytes
/// otherwise, so the record mix, widths and WiFi/BLE/GNSS noise are the real ones.
inline std::string repeated_ipin_log(std::string_view trial, double duration_s) {
  std::string_view header, body = trial;
  while (body.starts_with("%") || body.starts_with("\n") || body.starts_with("\r")) {
    const std::size_t nl = body.find('\n');
    if (nl == std::string_view::npos) break;
    body.remove_prefix(nl + 1);
  }
  header = trial.substr(0, trial.size() - body.size());
  double first_s = -1.0, last_s = 0.0;
  int truth_count = 0;
  for (std::size_t pos = 0; pos < body.size();) {
    std::size_t nl = body.find('\n', pos);
    if (nl == std::string_view::npos) nl = body.size();
    const std::string_view line = body.substr(pos, nl - pos);
    if (line.size() > 5 && line[4] == ';') {
      const double t = std::strtod(std::string(line.substr(5, 24)).c_str(), nullptr);
      if (first_s < 0.0) first_s = t;
      last_s = std::max(last_s, t);
      if (line.starts_with("POSI")) ++truth_count;
    }
    pos = nl + 1;
  }
  const double period_s = std::ceil(last_s + 1.0);  // one repetition, rounded up to whole seconds
  std::string out(header);
  out.reserve(static_cast<std::size_t>(static_cast<double>(body.size()) * (duration_s / period_s + 1.0)) + header.size());
  char number[32];
  const auto shifted = [&](std::string_view field, double shift) {
    const double v = std::strtod(std::string(field).c_str(), nullptr) + shift;
    std::snprintf(number, sizeof number, "%.4f", v);
    out += number;
  };
  for (int k = 0; k * period_s < duration_s; ++k) {
    const double shift_s = k * period_s;
    for (std::size_t pos = 0; pos < body.size();) {
      std::size_t nl = body.find('\n', pos);
      if (nl == std::string_view::npos) nl = body.size();
      const std::string_view line = body.substr(pos, nl - pos);
      pos = nl + 1;
      if (line.size() < 6 || line[4] != ';' || k == 0) {
        out += line;
        out += '\n';
        continue;
      }
      const std::string_view type = line.substr(0, 4);
      const bool sensor_clock = type != "POSI" && type != "BLE4" && type != "BLUE" && type != "SOUN";
      std::size_t f1 = line.find(';', 5);
      if (f1 == std::string_view::npos) f1 = line.size();
      const double app_s = std::strtod(std::string(line.substr(5, f1 - 5)).c_str(), nullptr) + shift_s;
      if (app_s >= duration_s) continue;  // the log ends at duration_s exactly
      out += line.substr(0, 5);
      std::snprintf(number, sizeof number, "%.4f", app_s);
      out += number;
      if (f1 == line.size()) {
        out += '\n';
        continue;
      }
      std::size_t f2 = line.find(';', f1 + 1);
      if (f2 == std::string_view::npos) f2 = line.size();
      out += ';';
      if (sensor_clock) {
        shifted(line.substr(f1 + 1, f2 - f1 - 1), shift_s);
      } else if (type == "POSI") {
        out += std::to_string(std::atoi(std::string(line.substr(f1 + 1, f2 - f1 - 1)).c_str()) + k * truth_count);
      } else {
        out += line.substr(f1 + 1, f2 - f1 - 1);
      }
      out += line.substr(f2);
      out += '\n';
    }
  }
  return out;
}

/// The shared IPIN 2023 trial 22 (../shared/data beside the source tree), or "" when absent.
inline std::string read_trial22(const std::string& source_dir) {
  std::ifstream in(source_dir + "/../shared/data/ipin2023-t3/IPIN2023_T3_TrainingTrial22_repetition01.txt",
                   std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace headway::bench
