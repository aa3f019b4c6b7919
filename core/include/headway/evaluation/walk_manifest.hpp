// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A set of walks to evaluate together: a manifest (CSV with a header) or a folder of recordings.
//
// Manifest columns: `recording` (required; a path relative to the manifest), and optional
// `dataset`, `group`, `directions_deg` (azimuths separated by blanks or commas; quoted when it has
// commas), `declination_deg`, `plan`, `profile` (paths relative to the manifest) and `notes`.
// Unknown columns are kept. Lines starting with '#' and blank lines are skipped.
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace headway {

struct WalkEntry {
  std::string recording;   ///< path of the recording, resolved against the manifest's folder
  std::string dataset;     ///< e.g. "ipin2023-t3"; a folder set: its top folder
  std::string group;       ///< walks that share a route or a floor (held out together)
  std::string name;        ///< unique, usable as a folder name
  std::optional<std::vector<double>> directions_deg;
  std::optional<double> declination_deg;
  std::optional<std::string> plan, profile;  ///< resolved paths
  std::optional<double> step_k;  ///< a K set by the caller, applied after the profile (evaluate's
                                 ///< calibration on other walks); never read from a manifest
  std::string notes;
  std::map<std::string, std::string> other_columns;
  std::string source;      ///< the manifest (or folder) the walk came from
  std::size_t line = 0;    ///< its line in the manifest, 0 for a folder's walks
};

/// Splits one CSV record at commas; double quotes enclose fields ("" is a quote inside them).
/// Throws std::invalid_argument on an unterminated quote.
std::vector<std::string> split_csv_record(std::string_view line);

/// Parses a manifest's text. `path` names it in errors and anchors relative paths.
/// Throws InputError ("path:line: error: ...") for a missing `recording` column, a row without a
/// recording, a malformed number or direction list, or a ragged row.
std::vector<WalkEntry> parse_walk_manifest(std::string_view text, const std::string& path);

/// Reads and parses a manifest file.
std::vector<WalkEntry> read_walk_manifest(const std::string& path);

/// Walks of a folder searched for recordings (`is_recording` decides what is one). A dataset's own
/// layout gives the dataset and group: MS ILC's `SITE/FLOOR/path_data_files/ID.txt` is dataset
/// SITE, group SITE/FLOOR (walks of one floor share its plan and corridors); an IPIN logfile
/// named `..._TrainingTrialNN_...` (or Testing, Validation) is group trialNN. Otherwise the
/// dataset is the folder's own name (or its first level below, when walks lie deeper) and the
/// group the recording's parent folder. A plan.json beside a recording is its plan.
std::vector<WalkEntry> walks_in_folder(const std::string& folder, const std::vector<std::string>& recordings);

/// Gives every entry a unique name from its dataset and recording file ("dataset_file").
void name_walks(std::vector<WalkEntry>& walks);

}  // namespace headway
