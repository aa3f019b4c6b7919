// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One analysis of a recording: the PDR chain, the paper's four heading methods, RKHD, the
// map-matched particle filter (MPF, when the plan has walls), their trajectories and their
// accuracy against the truth. What `headway-cli run`, the paper reproduction and the GUI
// compute; they differ only in what they show.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "headway/heading/heading_methods.hpp"
#include "headway/metrics/metrics.hpp"
#include "headway/pdr/pdr.hpp"
#include "headway/plan/plan.hpp"
#include "headway/io/recording.hpp"
#include "headway/heading/robust_heading.hpp"
#include "headway/mapmatching/particle_filter.hpp"
#include "headway/mapmatching/wall_index.hpp"
#include "headway/plan/wall_extraction.hpp"
#include "headway/plan/wall_paint.hpp"

namespace headway {

struct MpfWalls;  // pipeline/mpf_walls.hpp

/// The paper's four methods, then Headway's own: the robust heading (RKHD) and the map-matched
/// particle filter (MPF), neither in the paper.
enum class Method { ohd, ghd, lhd, khd, rkhd, mpf };
inline constexpr Method kMethods[] = {Method::ohd, Method::ghd, Method::lhd, Method::khd, Method::rkhd, Method::mpf};
inline constexpr std::size_t kMethodCount = std::size(kMethods);
const char* to_string(Method m);
/// "ohd" ... "mpf" (as to_string writes them); nullopt for anything else.
std::optional<Method> parse_method(std::string_view name);
/// A method MPF can walk the heading of: any but MPF itself; nullopt otherwise.
std::optional<Method> parse_mpf_heading_source(std::string_view name);

/// Where MPF's walls come from: the plan's outlines (a GeoJSON floor's shapes), its floor image
/// (a walls mask beside it, else the walls found from its colours), or the outlines where the plan
/// has them and else the image.
enum class WallSource { outlines, image, automatic };
const char* to_string(WallSource s);  ///< "outlines", "image", "auto"
/// From those names; false, `s` untouched, for any other.
bool parse_wall_source(std::string_view name, WallSource& s);

/// MPF's options: the particle filter's own, and which method's heading the particles walk.
struct MpfOptions {
  bool enabled = true;                  ///< run MPF where the plan has walls
  WallSource walls = WallSource::outlines;
  WallImageOptions image_walls;         ///< how walls are found in a floor image (walls image or auto)
  Method heading_source = Method::rkhd; ///< any method but MPF itself
  /// The heading filter.alternative_share of the particles walk instead: the raw compass (OHD) by
  /// default; none, or the heading source itself, gives every particle the source's heading.
  std::optional<Method> alternative_source = Method::ohd;
  /// The per-step heading noise from RKHD's estimate of the walk's gait jitter (else the filter's
  /// own heading_jitter_sd_deg).
  bool jitter_from_data = true;
  MapMatchingOptions filter;
  bool operator==(const MpfOptions&) const = default;
};
/// Throws std::invalid_argument naming the option that is not usable.
void validate(const MpfOptions& o);
/// The method a share of MPF's particles walk instead of the heading source: none where it is unset
/// or the source itself.
std::optional<Method> mpf_alternative(const MpfOptions& o);
/// The alternative by name, as the CLI, the project file and the panel spell it: a method, or "none".
const char* alternative_name(const MpfOptions& o);
/// Sets the alternative from such a name; false, the options untouched, for any other name (MPF included).
bool set_alternative(MpfOptions& o, std::string_view name);

/// Every tunable option of an analysis, by stage. Each leaf is declared once more, with its key,
/// flag, unit, range and help, in the parameter table (parameter_table.hpp), from which the command
/// line, the project file, summary.json, the parameter panel and the docs are made.
struct Parameters {
  PdrOptions pdr;
  HeadingMethodOptions methods;
  RobustHeadingOptions robust;                        ///< RKHD's (Headway's own method)
  MpfOptions mpf;                                     ///< MPF's (needs a plan with walls)
  bool operator==(const Parameters&) const = default;
};

/// What an analysis needs besides the recording: the parameters, and the corridors (a plan,
/// directions, or the walk's own axes).
struct AnalysisOptions : Parameters {
  std::optional<std::vector<double>> directions_deg;  ///< overrides the plan's
  std::optional<Plan> plan;
  std::string plan_file;  ///< the file the plan came from: its relative image paths are resolved against its folder
  /// Without directions or a plan: take the dominant axes of the raw walk itself (for recordings
  /// with no floor plan; the axes are learned from the walk that is then scored).
  bool directions_from_walk = false;
  /// Walls painted in the editor (the GUI's walls layer) over the plan's floor image: wherever MPF's
  /// walls come from the image they are these, instead of its mask or its colours. Null: none.
  std::shared_ptr<const PaintedWalls> painted_walls;
};

/// True when the options name the corridors themselves (a plan, directions, or the walk's own
/// axes); without them a plan found beside the recording may be taken (find_plan_beside).
inline bool names_corridors(const AnalysisOptions& o) { return o.plan || o.directions_deg || o.directions_from_walk; }

/// With directions named but no plan, a plan found beside the recording still gives MPF its walls
/// when it has outlines and shares the recording's own frame (its up is north, as an MS ILC
/// floor's): the named directions override the plan's, so the other methods' results are unchanged.
inline bool takes_walls_beside(const AnalysisOptions& o, const Plan& found) {
  const bool outlines = !found.outlines.empty(), image = found.image.has_value();
  const bool walls = o.mpf.walls == WallSource::outlines ? outlines : o.mpf.walls == WallSource::image ? image : outlines || image;
  return !o.plan && o.directions_deg && o.mpf.enabled && walls && found.up_azimuth_deg == 0.0;
}
/// Whether a plan beside the recording is worth looking for: the options name no corridors, or
/// name directions without a plan (its walls may serve MPF).
inline bool wants_plan_beside(const AnalysisOptions& o) {
  return !names_corridors(o) || (!o.plan && o.directions_deg && o.mpf.enabled);
}
/// Whether the plan found is taken: whole where no corridors are named, else for its walls.
inline bool takes_plan_beside(const AnalysisOptions& o, const Plan& found) {
  return !names_corridors(o) || takes_walls_beside(o, found);
}

struct MethodResult {
  std::vector<double> heading_deg;
  Track track;
  std::optional<ErrorStats> position_error_m;  ///< when the recording has truth
  std::vector<double> position_errors_m;       ///< at each truth point from the start on
  std::vector<SegmentHeadingError> segment_heading_errors;
  std::optional<ErrorStats> heading_error_vs_truth_deg;  ///< against the truth's bearing between marks, when there is truth
  double end_to_start_m = 0.0;  ///< distance from the last position to the start: the loop-closure error of a loop
};

struct Analysis {
  /// The recording (truth moved into the plan frame when a plan is given) and the PDR result are
  /// shared between analyses that differ only in the heading methods' inputs (corridors, gate,
  /// Kalman noise...): recomputing after a corridor edit does not rerun the PDR chain.
  std::shared_ptr<const Recording> recording_data;
  std::shared_ptr<const PdrResult> pdr_data;
  const Recording& recording() const { return *recording_data; }
  const PdrResult& pdr() const { return *pdr_data; }
  Track raw_track;      ///< positions with the raw heading
  std::vector<double> directions_deg;            ///< empty when none were given
  double up_azimuth_deg = 0.0;                   ///< the plan's up, clockwise from north (0 without a plan)
  PdrOptions pdr_options;                        ///< what the analysis was computed with
  HeadingMethodOptions method_options;
  RobustHeadingOptions robust_options;
  std::optional<HeadingMethodsResult> methods;   ///< when directions were given
  std::optional<RobustHeadingResult> robust;     ///< RKHD's details, when directions were given
  MpfOptions mpf_options;
  std::shared_ptr<const WallIndex> walls;        ///< the plan's walls, when MPF ran (the teaching mode replays it)
  std::shared_ptr<const WallGrid> wall_grid;     ///< the grid they came from, when they came from the floor image
  std::string walls_source;                      ///< "outlines", "image" (its colours) or "mask", when MPF ran
  std::string walls_file;                        ///< the image or mask the walls came from
  std::string mpf_why_not;                       ///< why MPF did not run, where it was asked for and did not
  std::shared_ptr<const MpfWalls> built_walls;   ///< the walls MPF ran in, kept for another run on the same plan
  std::optional<MapMatchingResult> map_matching; ///< MPF's details, when it ran
  MethodResult ohd, ghd, lhd, khd, rkhd;         ///< empty when no directions
  MethodResult mpf;                              ///< empty when MPF did not run (no directions, no walls, disabled)
  std::vector<Diagnostic> warnings;              ///< the methods' own (MPF's recoveries, a plan without walls)

  /// The per-step inputs MPF walks: each step's length, the heading source's heading, and whether
  /// the step is integrated. Empty when the heading source has no result.
  struct MpfInputs {
    std::vector<double> length_m, heading_deg;
    std::vector<double> alternative_heading_deg;  ///< empty where there is none (or it is the source's)
    std::vector<bool> integrated;
  };
  MpfInputs mpf_inputs() const;
  /// The options MPF's filter runs with: mpf_options.filter, its heading jitter RKHD's estimate of
  /// the walk's when jitter_from_data (what run_mpf runs and the teaching mode replays).
  MapMatchingOptions mpf_filter_options() const;

  const MethodResult& result(Method m) const;
  /// True when the method ran: the heading methods need directions, MPF also a plan with walls.
  bool has(Method m) const { return methods.has_value() && (m != Method::mpf || map_matching.has_value()); }
  /// The methods that ran, in kMethods order.
  std::vector<Method> methods_run() const {
    std::vector<Method> out;
    for (Method m : kMethods) {
      if (has(m)) out.push_back(m);
    }
    return out;
  }
};

/// The dominant axes of a walk's raw track (each axis and its opposite), strongest first, from
/// the step-by-step segments weighted by length; peaks within 20° merge (a corridor walked both
/// ways), and axes under 0.3 of the strongest are dropped.
std::vector<double> directions_from_walk(const PdrResult& pdr, const Track& raw_track);

/// A method's |wrap(h_i − d)| over the straight steps of every fitted segment, pooled by the
/// segment's matched direction d (the paper's Table 1, per corridor). Empty without directions.
std::map<double, std::vector<double>> heading_errors_by_direction(const Analysis& a, Method m);

/// Throws InputError (the recording lacks what the options need) or std::invalid_argument.
Analysis analyse(Recording recording, const AnalysisOptions& options);

/// True when `options` would give `previous` the same PDR result (same PDR options, same plan
/// frame), so that reanalyse() can reuse it.
bool same_pdr_inputs(const AnalysisOptions& previous, const AnalysisOptions& options);

/// The heading methods and metrics again on `previous`'s recording and PDR result (shared, not
/// copied). Only valid when same_pdr_inputs(previous options, options).
Analysis reanalyse(const Analysis& previous, const AnalysisOptions& options);

/// MPF run again on an analysis with `options`' MPF options (another seed; the same plan, whose wall
/// index is reused): its MPF result and details replaced, every other method kept (evaluate's mean
/// over seeds).
void rerun_mpf(Analysis& a, const AnalysisOptions& options);

}  // namespace headway
