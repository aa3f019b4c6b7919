// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/evaluation/duplicate_walks.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace headway {
namespace {

// What the row asks of the analysis, as one comparable string (the recording's size first).
std::string row_key(const WalkEntry& w, std::uintmax_t size) {
  std::ostringstream key;
  key.precision(17);
  key << size << '|' << w.dataset << '|';
  if (w.directions_deg) {
    for (double d : *w.directions_deg) key << d << ' ';
  }
  key << '|' << (w.declination_deg ? std::to_string(*w.declination_deg) : "-") << '|' << w.plan.value_or("-") << '|'
      << w.profile.value_or("-") << '|';
  if (w.step_k) key << *w.step_k;
  return key.str();
}

std::optional<std::string> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

}  // namespace

std::vector<std::optional<std::size_t>> find_repeated_walks(const std::vector<WalkEntry>& walks) {
  namespace fs = std::filesystem;
  std::vector<std::optional<std::size_t>> repeats(walks.size());
  std::map<std::string, std::vector<std::size_t>> same_row;  // the walks of one row key, in order
  for (std::size_t w = 0; w < walks.size(); ++w) {
    std::error_code ec;
    if (!fs::is_regular_file(walks[w].recording, ec)) continue;
    const std::uintmax_t size = fs::file_size(walks[w].recording, ec);
    if (!ec) same_row[row_key(walks[w], size)].push_back(w);
  }
  for (const auto& entry : same_row) {
    const std::vector<std::size_t>& members = entry.second;
    if (members.size() < 2) continue;
    // Files of the same size: read each once and compare bytes (sets rarely have many).
    std::vector<std::optional<std::string>> bytes;
    for (std::size_t w : members) bytes.push_back(file_bytes(walks[w].recording));
    for (std::size_t i = 1; i < members.size(); ++i) {
      for (std::size_t j = 0; j < i && bytes[i]; ++j) {
        if (!repeats[members[j]] && bytes[j] && *bytes[j] == *bytes[i]) {
          repeats[members[i]] = members[j];
          break;
        }
      }
    }
  }
  return repeats;
}

}  // namespace headway
