// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/io/file_output.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

#include "headway/base/angles.hpp"

namespace headway {

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
  const bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size() && std::fflush(f) == 0 &&
                  ::fsync(::fileno(f)) == 0;
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": write failed: " + std::strerror(errno));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot replace: " + ec.message());
  }
}

std::string format_fixed(double value, int decimals) {
  if (std::isnan(value)) return {};
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  if (std::strcmp(buf, "-0") == 0 || (buf[0] == '-' && std::strspn(buf + 1, "0.") == std::strlen(buf + 1))) {
    return std::string(buf + 1);  // no "-0.0000"
  }
  return buf;
}

namespace {
double round_to(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(v * scale) / scale;
}
}  // namespace

double azimuth_for_output(double azimuth_deg, int decimals) {
  if (!std::isfinite(azimuth_deg)) return azimuth_deg;
  double r = round_to(wrap360(azimuth_deg), decimals);
  if (r >= 360.0) r -= 360.0;
  return r == 0.0 ? 0.0 : r;  // no -0
}

double angle_diff_for_output(double diff_deg, int decimals) {
  if (!std::isfinite(diff_deg)) return diff_deg;
  double r = round_to(wrap180(diff_deg), decimals);
  if (r <= -180.0) r += 360.0;
  return r == 0.0 ? 0.0 : r;
}

std::string format_azimuth(double azimuth_deg, int decimals) {
  return format_fixed(azimuth_for_output(azimuth_deg, decimals), decimals);
}

std::string format_angle_diff(double diff_deg, int decimals) {
  return format_fixed(angle_diff_for_output(diff_deg, decimals), decimals);
}

}  // namespace headway
