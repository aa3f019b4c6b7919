// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/evaluation/brought_trajectory.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "headway/base/diagnostics.hpp"
#include "headway/evaluation/walk_set.hpp"
#include "headway/io/text_scan.hpp"
#include "headway/pipeline/method_registry.hpp"

namespace headway {
namespace {

constexpr std::string_view kColumnPrefix = "trajectory_";

// The values of one pose's fields: TUM's first three of eight, or CSV's three named columns.
struct PoseColumns {
  bool csv = false;
  char separator = ' ';
  std::array<std::size_t, 3> index{0, 1, 2};  // t, x, y
  std::size_t fields = 8;                      // TUM's count; CSV: the header's
};

std::vector<std::string_view> split_fields(std::string_view line, bool csv) {
  std::vector<std::string_view> out;
  if (csv) {
    FieldCursor c(line, ',');
    for (std::string_view f; c.next(f);) out.push_back(trim(f));
    return out;
  }
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

PoseColumns csv_columns(std::string_view header, const std::string& path, std::size_t line) {
  PoseColumns c;
  c.csv = true;
  c.separator = ',';
  const std::vector<std::string_view> names = split_fields(header, true);
  c.fields = names.size();
  constexpr std::array<std::string_view, 3> wanted{"t_s", "x_m", "y_m"};
  for (std::size_t k = 0; k < wanted.size(); ++k) {
    const auto at = std::ranges::find(names, wanted[k]);
    if (at == names.end()) {
      throw InputError(path, line, "a CSV trajectory needs the columns t_s, x_m and y_m; the header has no " + std::string(wanted[k]));
    }
    c.index[k] = static_cast<std::size_t>(at - names.begin());
  }
  return c;
}

void add_pose(TimedTrack& track, const std::vector<std::string_view>& fields, const PoseColumns& c, const std::string& path,
              std::size_t line) {
  if (fields.size() != c.fields) {
    throw InputError(path, line, std::to_string(fields.size()) + " fields where the " + (c.csv ? "header has " : "TUM format has ") +
                                     std::to_string(c.fields));
  }
  std::array<double, 3> v{};
  for (std::size_t k = 0; k < 3; ++k) {
    const std::string_view text = fields[c.index[k]];
    const NumberStatus s = parse_number(text, v[k]);
    if (s != NumberStatus::ok) throw InputError(path, line, describe_number_problem(s, text));
  }
  if (!track.t_s.empty() && v[0] <= track.t_s.back()) {
    throw InputError(path, line, "the time does not increase (" + std::to_string(v[0]) + " s after " + std::to_string(track.t_s.back()) + " s)");
  }
  track.t_s.push_back(v[0]);
  track.x_m.push_back(v[1]);
  track.y_m.push_back(v[2]);
}

}  // namespace

BroughtTrajectory parse_brought_trajectory(std::string_view spec) {
  const std::size_t eq = spec.find('=');
  if (eq == std::string_view::npos) throw std::invalid_argument("'" + std::string(spec) + "' is not NAME=PATTERN");
  BroughtTrajectory b;
  b.method = brought_method(spec.substr(0, eq));
  b.pattern = std::string(spec.substr(eq + 1));
  if (b.pattern.empty()) throw std::invalid_argument("'" + std::string(spec) + "' has no path after '='");
  return b;
}

std::string brought_column(Method m) { return std::string(kColumnPrefix) + std::string(method_info(m).name); }

std::vector<BroughtTrajectory> brought_trajectories(const std::vector<WalkEntry>& walks, std::vector<BroughtTrajectory> given) {
  std::vector<std::string> columns;  // sorted: other_columns is a map
  for (const WalkEntry& w : walks) {
    for (const auto& [column, value] : w.other_columns) {
      if (column.starts_with(kColumnPrefix) && std::ranges::find(columns, column) == columns.end()) columns.push_back(column);
    }
  }
  std::ranges::sort(columns);
  for (const std::string& column : columns) {
    const Method m = brought_method(std::string_view(column).substr(kColumnPrefix.size()));
    if (std::ranges::none_of(given, [m](const BroughtTrajectory& b) { return b.method == m; })) given.push_back({m, {}});
  }
  return given;
}

std::string brought_path(const BroughtTrajectory& b, const WalkEntry& walk) {
  const auto column = walk.other_columns.find(brought_column(b.method));
  if (column != walk.other_columns.end() && !trim(column->second).empty()) {
    const std::filesystem::path p(std::string(trim(column->second)));
    if (p.is_absolute() || walk.source.empty()) return p.string();
    return (std::filesystem::path(walk.source).parent_path() / p).string();
  }
  if (b.pattern.empty()) throw std::invalid_argument("no trajectory for " + std::string(method_info(b.method).name) + " in the row");
  std::string path = b.pattern;
  const std::string stem = std::filesystem::path(walk.recording).stem().string();
  for (std::size_t at = path.find("{stem}"); at != std::string::npos; at = path.find("{stem}", at + stem.size())) {
    path.replace(at, 6, stem);
  }
  return path;
}

TimedTrack parse_brought_track(std::string_view text, const std::string& path) {
  reject_utf16(text, path);
  TimedTrack track;
  std::optional<PoseColumns> columns;
  LineCursor lines(text);
  for (std::string_view line; lines.next(line);) {
    const std::string_view t = trim(line);
    if (t.empty() || t.front() == '#') continue;
    if (!columns) {
      if (t.find(',') != std::string_view::npos) {
        columns = csv_columns(t, path, lines.line_number());
        continue;
      }
      columns = PoseColumns{};
    }
    add_pose(track, split_fields(t, columns->csv), *columns, path, lines.line_number());
  }
  if (track.t_s.empty()) throw InputError(path, 0, "no pose in the trajectory (TUM lines, or CSV with t_s, x_m, y_m)");
  return track;
}

TimedTrack read_brought_track(const std::string& path) { return parse_brought_track(read_text_file(path), path); }

WalkMethodScore score_brought_track(const TimedTrack& track, std::span<const TruthPoint> truth, double start_time_s,
                                    const std::string& path) {
  WalkMethodScore out;
  std::vector<const TruthPoint*> scored;
  for (const TruthPoint& p : truth) {
    if (p.t_s > start_time_s) scored.push_back(&p);
  }
  if (scored.empty()) return out;
  const double first = scored.front()->t_s, last = scored.back()->t_s;
  const double covered = std::min(last, track.t_s.back()) - std::max(first, track.t_s.front());
  if (covered < 0.5 * (last - first)) {  // one truth point: its time must lie within the track's
    char b[200];
    std::snprintf(b, sizeof b, "its times (%.3f to %.3f s) cover less than half of the truth's (%.3f to %.3f s): another clock, or another walk's file?",
                  track.t_s.front(), track.t_s.back(), first, last);
    throw InputError(path, 0, b);
  }
  out.ran = true;
  for (const TruthPoint* p : scored) {
    const auto [x, y] = position_at(track, p->t_s);
    out.position_errors_m.push_back(std::hypot(x - p->x_m, y - p->y_m));
  }
  out.position_m = error_stats(out.position_errors_m);
  return out;
}

}  // namespace headway
