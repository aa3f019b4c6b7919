// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Finding recordings in a folder, as `batch` and `evaluate` do.
#include <string>
#include <vector>

namespace headway {

/// True when the path (a file, or a phyphox / Sensor Logger folder) is a recording in a format
/// Headway reads.
bool is_recording(const std::string& path);

/// Recordings in a folder, depth first and sorted, up to three levels down: a recording folder
/// (phyphox, Sensor Logger) is taken whole; other files are taken when their format is recognised
/// (plans, images, reports and trajectories are skipped).
std::vector<std::string> find_recordings(const std::string& folder);

}  // namespace headway
