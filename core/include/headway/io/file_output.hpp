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

}  // namespace headway
