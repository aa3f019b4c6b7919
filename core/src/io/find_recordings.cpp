// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/io/find_recordings.hpp"

#include <algorithm>
#include <filesystem>

#include "headway/base/diagnostics.hpp"
#include "headway/io/read_recording.hpp"

namespace headway {
namespace fs = std::filesystem;
namespace {

void collect(const fs::path& dir, int depth, std::vector<std::string>& out) {
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().starts_with(".")) continue;
    entries.push_back(e.path());
  }
  std::sort(entries.begin(), entries.end());
  for (const fs::path& e : entries) {
    if (fs::is_directory(e)) {
      if (is_recording(e.string())) out.push_back(e.string());
      else if (depth < 3) collect(e, depth + 1, out);
    } else {
      const std::string ext = e.extension().string();
      if (ext == ".json" || ext == ".png" || ext == ".md" || ext == ".geojson" || ext == ".tum") continue;
      if (is_recording(e.string())) out.push_back(e.string());
    }
  }
}

}  // namespace

bool is_recording(const std::string& path) {
  try {
    detect_recording_format(path);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

std::vector<std::string> find_recordings(const std::string& folder) {
  std::vector<std::string> out;
  collect(fs::path(folder), 0, out);
  return out;
}

}  // namespace headway
