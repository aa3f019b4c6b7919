// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/evaluation/walk_manifest.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <regex>
#include <set>
#include <stdexcept>

#include "headway/base/diagnostics.hpp"
#include "headway/io/text_scan.hpp"

namespace headway {
namespace fs = std::filesystem;
namespace {

// Blanks and a carriage return around a field or line (quotes are the CSV's, not stripped here).
std::string_view trim_blanks(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::string resolve(const std::string& relative, const std::string& manifest) {
  const fs::path p(relative);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (fs::path(manifest).parent_path() / p).lexically_normal().string();
}

std::vector<double> parse_directions(std::string_view text, const std::string& path, std::size_t line) {
  std::vector<double> out;
  std::string token;
  auto flush = [&] {
    if (token.empty()) return;
    double v = 0.0;
    const NumberStatus s = parse_number(token, v);
    if (s != NumberStatus::ok) {
      throw InputError(path, line, "directions_deg: " + describe_number_problem(s, token));
    }
    out.push_back(v);
    token.clear();
  };
  for (char c : text) {
    if (c == ' ' || c == ',' || c == '\t' || c == ';') flush();
    else token += c;
  }
  flush();
  if (out.empty()) throw InputError(path, line, "directions_deg is empty (leave the column out, or give azimuths)");
  return out;
}

}  // namespace

std::vector<std::string> split_csv_record(std::string_view line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  if (quoted) throw std::invalid_argument("unterminated double quote");
  for (std::string& f : fields) f = std::string(trim_blanks(f));
  return fields;
}

std::vector<WalkEntry> parse_walk_manifest(std::string_view text, const std::string& path) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // UTF-8 byte-order mark
  LineCursor lines(text);
  std::string_view raw;
  std::vector<std::string> header;
  std::vector<WalkEntry> walks;
  auto split = [&](std::string_view l) {
    try {
      return split_csv_record(l);
    } catch (const std::invalid_argument& e) {
      throw InputError(path, lines.line_number(), e.what());
    }
  };
  while (lines.next(raw)) {
    const std::string_view l = trim_blanks(raw);
    if (l.empty() || l.starts_with('#')) continue;
    if (header.empty()) {
      header = split(l);
      for (std::string& h : header) h = to_lower(h);
      if (std::find(header.begin(), header.end(), "recording") == header.end()) {
        throw InputError(path, lines.line_number(), "the header has no 'recording' column");
      }
      std::set<std::string> seen;
      for (const std::string& h : header) {
        if (!h.empty() && !seen.insert(h).second) throw InputError(path, lines.line_number(), "column '" + h + "' appears twice");
      }
      continue;
    }
    const std::vector<std::string> cells = split(l);
    if (cells.size() > header.size()) {
      throw InputError(path, lines.line_number(),
                       std::to_string(cells.size()) + " fields, but the header has " + std::to_string(header.size()));
    }
    WalkEntry w;
    w.source = path;
    w.line = lines.line_number();
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const std::string& h = header[k];
      const std::string& v = cells[k];
      if (v.empty()) continue;
      if (h == "recording") w.recording = resolve(v, path);
      else if (h == "dataset") w.dataset = v;
      else if (h == "group") w.group = v;
      else if (h == "directions_deg") w.directions_deg = parse_directions(v, path, w.line);
      else if (h == "declination_deg") {
        double d = 0.0;
        const NumberStatus s = parse_number(v, d);
        if (s != NumberStatus::ok) throw InputError(path, w.line, "declination_deg: " + describe_number_problem(s, v));
        w.declination_deg = d;
      } else if (h == "plan") w.plan = resolve(v, path);
      else if (h == "profile") w.profile = resolve(v, path);
      else if (h == "notes") w.notes = v;
      else w.other_columns[h] = v;
    }
    if (w.recording.empty()) throw InputError(path, w.line, "this row names no recording");
    if (w.group.empty()) w.group = fs::path(w.recording).parent_path().filename().string();
    walks.push_back(std::move(w));
  }
  if (header.empty()) throw InputError(path, 0, "the manifest is empty (a header with a 'recording' column is needed)");
  name_walks(walks);
  return walks;
}

std::vector<WalkEntry> read_walk_manifest(const std::string& path) {
  return parse_walk_manifest(read_text_file(path), path);
}

namespace {
// The group of an IPIN competition logfile, from its name: "IPIN2023_T3_TrainingTrial22_repetition01"
// is trial22; nullopt for any other name.
std::optional<std::string> ipin_trial(const std::string& file_name) {
  static const std::regex trial(R"((?:Training|Testing|Validation)?Trial_?(\d+))", std::regex::icase);
  std::smatch m;
  if (!std::regex_search(file_name, m, trial) || file_name.find("IPIN") == std::string::npos) return std::nullopt;
  return "trial" + m[1].str();
}

// Dataset and group from a dataset's own layout; `w` unchanged where the path follows none.
void layout_groups(const fs::path& recording, WalkEntry& w) {
  const fs::path folder = recording.parent_path();
  if (folder.filename() == "path_data_files" && folder.has_parent_path() && folder.parent_path().has_parent_path()) {
    const fs::path floor = folder.parent_path();
    const std::string site = floor.parent_path().filename().string();
    if (site.empty() || floor.filename().empty()) return;
    w.dataset = site;
    w.group = site + "/" + floor.filename().string();
    return;
  }
  if (const auto trial = ipin_trial(recording.filename().string())) w.group = *trial;  // the dataset stays the folder's
}
}  // namespace

std::vector<WalkEntry> walks_in_folder(const std::string& folder, const std::vector<std::string>& recordings) {
  std::vector<WalkEntry> walks;
  const fs::path root = fs::path(folder).lexically_normal();
  const std::string root_name = (root.filename().empty() ? root.parent_path() : root).filename().string();
  for (const std::string& r : recordings) {
    WalkEntry w;
    w.recording = r;
    w.source = folder;
    const fs::path rel = fs::path(r).lexically_normal().lexically_relative(root);  // both normal: "a/../b" is "b"
    auto it = rel.begin();
    // Walks two or more levels down take their first level as the dataset (a folder of datasets).
    const std::size_t depth = static_cast<std::size_t>(std::distance(rel.begin(), rel.end()));
    w.dataset = depth >= 3 ? it->string() : root_name;
    w.group = fs::path(r).parent_path().filename().string();
    layout_groups(fs::path(r), w);
    const fs::path plan = fs::path(r).parent_path() / "plan.json";
    if (fs::exists(plan)) w.plan = plan.string();
    walks.push_back(std::move(w));
  }
  name_walks(walks);
  return walks;
}

void name_walks(std::vector<WalkEntry>& walks) {
  std::set<std::string> used;
  for (WalkEntry& w : walks) {
    fs::path file = fs::path(w.recording).filename();
    if (file.empty()) file = fs::path(w.recording).parent_path().filename();
    std::string base = (w.dataset.empty() ? std::string() : w.dataset + "_") + file.stem().string();
    for (char& c : base) {
      if (c == '/' || c == '\\' || c == ' ' || c == ':') c = '_';
    }
    if (base.empty()) base = "walk";
    std::string name = base;
    for (int k = 2; !used.insert(name).second; ++k) name = base + "_" + std::to_string(k);
    w.name = name;
  }
}

}  // namespace headway
