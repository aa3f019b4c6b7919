// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/evaluation/duplicate_walks.hpp"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "headway/base/diagnostics.hpp"
#include "headway/io/text_scan.hpp"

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

// FNV-1a over the file's bytes, read in blocks; nullopt when it cannot be read.
std::optional<std::uint64_t> file_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::uint64_t h = 1469598103934665603ULL;
  char block[1 << 16];
  while (in) {
    in.read(block, sizeof block);
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(block[i]);
      h *= 1099511628211ULL;
    }
  }
  return h;
}

bool same_bytes(const std::string& a, const std::string& b) {
  try {
    return read_text_file(a) == read_text_file(b);
  } catch (const InputError&) {
    return false;  // unreadable: left to the analysis to report
  }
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
    // The first walk of each file (by path) and of each content hash; a later one repeats it.
    std::map<std::string, std::size_t> first_of_path;
    std::map<std::uint64_t, std::vector<std::size_t>> first_of_hash;
    for (std::size_t w : members) {
      std::error_code ec;
      const std::string canonical = fs::weakly_canonical(walks[w].recording, ec).string();
      if (const auto it = first_of_path.find(canonical); it != first_of_path.end()) {
        repeats[w] = it->second;
        continue;
      }
      first_of_path.emplace(canonical, w);
      const std::optional<std::uint64_t> h = file_hash(walks[w].recording);
      if (!h) continue;
      std::vector<std::size_t>& alike = first_of_hash[*h];
      for (std::size_t earlier : alike) {
        if (same_bytes(walks[earlier].recording, walks[w].recording)) {
          repeats[w] = earlier;
          break;
        }
      }
      if (!repeats[w]) alike.push_back(w);
    }
  }
  return repeats;
}

}  // namespace headway
