// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Trajectories brought from outside (a researcher's own method, in Python or MATLAB), scored with
// Headway's methods under a name of their own: `evaluate --trajectory NAME=PATTERN` or a manifest
// column `trajectory_NAME`. Read as TUM or as CSV with t_s, x_m, y_m.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "headway/evaluation/walk_manifest.hpp"
#include "headway/io/recording.hpp"
#include "headway/metrics/metrics.hpp"
#include "headway/pipeline/analysis.hpp"

namespace headway {

struct WalkMethodScore;

/// One brought method: its Method (brought_method) and where each walk's trajectory lies.
struct BroughtTrajectory {
  Method method = Method::ohd;
  /// A path in which `{stem}` stands for the recording's file name without its extension
  /// (relative: to the working folder); a walk's `trajectory_NAME` column, when it has one, wins.
  std::string pattern;
};

/// "NAME=PATTERN" registered as a brought method. Throws std::invalid_argument for a spec without
/// '=', an empty pattern, or a name brought_method refuses.
BroughtTrajectory parse_brought_trajectory(std::string_view spec);

/// The manifest column that names a walk's trajectory for a brought method: "trajectory_NAME".
std::string brought_column(Method m);

/// The brought methods of a set: those given (in their order), then one per `trajectory_NAME`
/// column of the walks not given already (in order of the columns' names), registered. Throws
/// std::invalid_argument for a column whose name brought_method refuses.
std::vector<BroughtTrajectory> brought_trajectories(const std::vector<WalkEntry>& walks,
                                                    std::vector<BroughtTrajectory> given);

/// The file of a walk's trajectory: its row's column (relative to its manifest's folder) when not
/// empty, else the pattern with `{stem}` replaced.
std::string brought_path(const BroughtTrajectory& b, const WalkEntry& walk);

/// Parses a trajectory: TUM (`timestamp tx ty tz qx qy qz qw`, blank-separated, `#` comments) or,
/// when its first line that is not a comment has a comma, CSV whose header names t_s, x_m and y_m
/// (in any order; other columns ignored). Times in seconds on the recording's clock, positions in
/// metres in its frame: the clock and frame of the truth.tum and trajectory_*.tum `run` writes.
/// Throws InputError ("path:line: error: ...") for a missing column, a bad or non-finite number,
/// times that do not increase, or no pose at all.
TimedTrack parse_brought_track(std::string_view text, const std::string& path);
TimedTrack read_brought_track(const std::string& path);

/// The brought track's score on a walk, as a built-in method's: its distance from the truth at
/// every truth point after `start_time_s` (the points Headway's methods are scored at), the
/// track taken linearly between its poses and held before its first and after its last. Throws
/// InputError naming `path` when the track's times cover less than half of the time those truth
/// points span (another clock, or another walk's file).
WalkMethodScore score_brought_track(const TimedTrack& track, std::span<const TruthPoint> truth, double start_time_s,
                                    const std::string& path);

}  // namespace headway
