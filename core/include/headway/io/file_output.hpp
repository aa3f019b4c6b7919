// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Writing result files: atomically (a temporary file renamed over the target, so a crash never
// leaves a half-written file) and with numbers formatted for tables.
#include <string>

namespace headway {

/// Writes `content` to `path` via a temporary file in the same folder and a rename.
/// Throws std::runtime_error naming the path on failure.
void write_file_atomically(const std::string& path, const std::string& content);

/// Fixed-point text of a number with `decimals` digits; "nan" never appears: NaN gives "".
std::string format_fixed(double value, int decimals);

/// An azimuth as it is written with `decimals` digits after the point: rounded first, then wrapped
/// into [0, 360), so 359.99996 with 4 decimals is 0, never 360. Every writer of an azimuth (files,
/// tables, the GUI) goes through this or format_azimuth. NaN and infinities are returned as they are.
double azimuth_for_output(double azimuth_deg, int decimals);

/// A signed angle difference as written with `decimals` digits: rounded first, then folded into
/// (-180, 180], so -179.99996 with 4 decimals is 180. NaN and infinities are returned as they are.
double angle_diff_for_output(double diff_deg, int decimals);

/// An azimuth's text with `decimals` digits, in [0, 360) as written (azimuth_for_output); NaN gives "".
std::string format_azimuth(double azimuth_deg, int decimals);

/// A signed angle difference's text, in (-180, 180] as written (angle_diff_for_output); NaN gives "".
std::string format_angle_diff(double diff_deg, int decimals);

}  // namespace headway
