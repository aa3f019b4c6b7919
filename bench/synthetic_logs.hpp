#pragma once
// Long synthetic logs for the benchmarks, in the IPIN and MS formats, with realistic record mix
// and number widths (values are a plausible walk, not a simulation).
#include <cmath>
#include <cstdio>
#include <string>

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

}  // namespace headway::bench
