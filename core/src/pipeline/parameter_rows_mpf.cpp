// SPDX-License-Identifier: GPL-3.0-or-later
// The parameter table's rows of MPF, the map-matched particle filter (section mpf).
#include "headway/pipeline/method_registry.hpp"
#include "parameter_rows.hpp"

namespace headway::parameter_rows {
namespace {
using P = Parameters;
using F = MapMatchingOptions;

ParameterValue get_heading_source(const P& p) { return std::string(to_string(p.mpf.heading_source)); }
void set_heading_source(P& p, const ParameterValue& v) {
  p.mpf.heading_source = *parse_mpf_heading_source(std::get<std::string>(v));
}
ParameterValue get_alternative(const P& p) { return std::string(alternative_name(p.mpf)); }
void put_alternative(P& p, const ParameterValue& v) { set_alternative(p.mpf, std::get<std::string>(v)); }
ParameterValue get_walls(const P& p) { return std::string(to_string(p.mpf.walls)); }
void put_walls(P& p, const ParameterValue& v) { parse_wall_source(std::get<std::string>(v), p.mpf.walls); }
ParameterValue get_wall_rule(const P& p) { return std::string(to_string(p.mpf.image_walls.rule)); }
void put_wall_rule(P& p, const ParameterValue& v) { parse_wall_rule(std::get<std::string>(v), p.mpf.image_walls.rule); }
ParameterValue get_track(const P& p) { return std::string(track_name(p.mpf.filter)); }
void put_track(P& p, const ParameterValue& v) { set_track(p.mpf.filter, std::get<std::string>(v)); }

// The methods whose heading MPF's particles can walk, by name (and "none" first, for the alternative).
std::vector<std::string_view> heading_source_names(bool with_none) {
  std::vector<std::string_view> names;
  if (with_none) names.push_back("none");
  for (const MethodInfo& m : method_registry()) {
    if (m.heading_source) names.push_back(m.name);
  }
  return names;
}

template <auto Field>
ParameterRow mpf(ParameterRow row) {
  row.group = kGroupMpf;
  return number<&P::mpf, &MpfOptions::filter, Field>(row);
}
template <auto Field>
ParameterRow mpf_integer(ParameterRow row) {
  row.group = kGroupMpf;
  return integer<&P::mpf, &MpfOptions::filter, Field>(row);
}
template <auto Field>
ParameterRow image_number(ParameterRow row) {
  row.group = kGroupMpf;
  return number<&P::mpf, &MpfOptions::image_walls, Field>(row);
}
template <auto Field>
ParameterRow image_integer(ParameterRow row) {
  row.group = kGroupMpf;
  row.advanced = true;
  return integer<&P::mpf, &MpfOptions::image_walls, Field>(row);
}

// The walls: where they come from, and how a floor image's are found.
void add_wall_rows(std::vector<ParameterRow>& rows) {
  using W = WallImageOptions;
  rows.push_back(choice({.key = "mpf.walls", .label = "MPF walls",
                         .help = "where the walls come from: the plan's outlines, its floor image (a walls mask beside "
                                 "it, else found from its colours), or auto (the outlines where the plan has them)",
                         .group = kGroupMpf, .choices = {"outlines", "image", "auto"}},
                        get_walls, put_walls));
  rows.push_back(choice({.key = "mpf.walls_rule", .label = "MPF walls rule",
                         .help = "how a floor image's pixels are judged: colour (walkable near the walkable colour) or "
                                 "darkness (wall where darker than mpf.walls_dark_below)",
                         .group = kGroupMpf, .choices = {"colour", "darkness"}},
                        get_wall_rule, put_wall_rule));
  rows.push_back(image_number<&W::colour_tolerance>({.key = "mpf.walls_colour_tolerance", .label = "MPF walkable tolerance",
                                                     .help = "largest RGB distance from the walkable colour that is still walkable",
                                                     .min = 0.0, .max = 442.0, .decimals = 0}));
  rows.push_back(image_number<&W::dark_below>({.key = "mpf.walls_dark_below", .label = "MPF wall darkness",
                                               .help = "rule darkness: a pixel whose luminance (0 to 255) is below this is wall",
                                               .min = 0.0, .max = 256.0, .decimals = 0}));
  rows.push_back(image_number<&W::opening_m>({.key = "mpf.walls_opening_m", .label = "MPF thin walls", .unit = "m",
                                              .help = "walls thinner than this (text strokes, hairlines) are opened; 0: none",
                                              .min = 0.0, .max = 100.0, .decimals = 2}));
  rows.push_back(image_number<&W::speck_area_m2>({.key = "mpf.walls_speck_area_m2", .label = "MPF wall specks", .unit = "m2",
                                                  .help = "walls smaller than this (text on a corridor, a stray mark) are "
                                                          "removed; 0: none",
                                                  .min = 0.0, .max = 10000.0, .decimals = 1}));
  rows.push_back(toggle<&P::mpf, &MpfOptions::image_walls, &W::outside_blocked>(
      {.key = "mpf.walls_outside", .label = "MPF block outside",
       .help = "the outside of the floor, the walkable pixels reached from the image's border (through gaps no wider "
               "than mpf.walls_outside_gap_m), is blocked",
       .group = kGroupMpf}));
  rows.push_back(image_number<&W::outside_gap_m>({.key = "mpf.walls_outside_gap_m", .label = "MPF boundary gaps", .unit = "m",
                                                  .help = "gaps in the floor's outer boundary up to this wide do not let the "
                                                          "outside in",
                                                  .advanced = true, .min = 0.0, .max = 1000.0, .decimals = 1}));
  rows.push_back(image_integer<&W::walkable_red>({.key = "mpf.walls_walkable_red", .label = "MPF walkable red",
                                                  .help = "the walkable colour's red, 0 to 255", .min = 0.0, .max = 255.0}));
  rows.push_back(image_integer<&W::walkable_green>({.key = "mpf.walls_walkable_green", .label = "MPF walkable green",
                                                    .help = "the walkable colour's green, 0 to 255", .min = 0.0, .max = 255.0}));
  rows.push_back(image_integer<&W::walkable_blue>({.key = "mpf.walls_walkable_blue", .label = "MPF walkable blue",
                                                   .help = "the walkable colour's blue, 0 to 255", .min = 0.0, .max = 255.0}));
  rows.push_back(image_integer<&W::max_cells>({.key = "mpf.walls_max_cells", .label = "MPF walls cells",
                                               .help = "the walls grid's largest number of cells: a larger image is "
                                                       "downsampled (a warning says so)",
                                               .min = 10000.0, .max = 1e9}));
}
}  // namespace

void add_mpf_rows(std::vector<ParameterRow>& rows) {
  rows.push_back(toggle<&P::mpf, &MpfOptions::enabled>(
      {.key = "mpf.enabled", .label = "MPF", .help = "run MPF where the plan has walls", .group = kGroupMpf}));
  add_wall_rows(rows);
  rows.push_back(mpf_integer<&F::particle_count>({.key = "mpf.particles", .label = "MPF particles",
                                                  .help = "how many walker hypotheses; the cost grows with it",
                                                  .min = 1.0, .max = 1e6}));
  rows.push_back(choice({.key = "mpf.heading_source", .label = "MPF heading",
                         .help = "the method whose heading the particles walk",
                         .group = kGroupMpf, .choices = heading_source_names(false)},
                        get_heading_source, set_heading_source));
  rows.push_back(mpf_integer<&F::seed>({.key = "mpf.seed", .label = "MPF seed",
                                        .help = "seed of its random numbers: the same seed gives the same output",
                                        .min = 0.0, .max = 9007199254740992.0}));
  rows.push_back(mpf<&F::heading_offset_sd_deg>({.key = "mpf.heading_offset_sd_deg", .label = "MPF offset sd", .unit = "deg",
                                                 .help = "prior sd of a particle's heading offset: what is left of the source's error",
                                                 .min = 0.0, .max = 90.0, .decimals = 1}));
  rows.push_back(mpf<&F::heading_drift_sd_deg>({.key = "mpf.heading_drift_sd_deg", .label = "MPF drift sd", .unit = "deg",
                                                .help = "random walk of a particle's heading offset per step",
                                                .min = 0.0, .max = 45.0}));
  rows.push_back(mpf<&F::length_scale_sd>({.key = "mpf.length_scale_sd", .label = "MPF scale sd",
                                           .help = "prior sd of a particle's step-length scale, what the step model gets wrong "
                                                   "for one walker and the walls may adjust",
                                           .min = 0.0, .max = 1.0, .decimals = 3}));
  rows.push_back(mpf<&F::length_scale_mean>({.key = "mpf.length_scale_mean", .label = "MPF scale centre",
                                             .help = "centre of that prior, a factor on the steps' length",
                                             .min = 0.3, .max = 2.0, .decimals = 3}));
  rows.push_back(mpf<&F::length_scale_drift>({.key = "mpf.length_scale_drift", .label = "MPF scale drift",
                                              .help = "random walk of a particle's scale per step; 0: a walker's scale is one number",
                                              .min = 0.0, .max = 1.0, .decimals = 4}));
  rows.push_back(choice({.key = "mpf.alternative_source", .label = "MPF alternative heading",
                         .help = "the heading a share of the particles walk instead, for where the source's correction "
                                 "is wrong (the walls choose); none: every particle walks the source",
                         .group = kGroupMpf, .choices = heading_source_names(true)},
                        get_alternative, put_alternative));
  rows.push_back(mpf<&F::alternative_share>({.key = "mpf.alternative_share", .label = "MPF alternative share",
                                             .help = "the share of the particles that walk the alternative heading",
                                             .min = 0.0, .max = 1.0}));
  rows.push_back(choice({.key = "mpf.track", .label = "MPF track",
                         .help = "the track it reports: mean (each step's posterior mean given the whole walk), lineage "
                                 "(one surviving particle's path) or filtered (the real-time estimate)",
                         .group = kGroupMpf, .choices = {"mean", "lineage", "filtered"}},
                        get_track, put_track));
  rows.push_back(toggle<&P::mpf, &MpfOptions::jitter_from_data>(
      {.key = "mpf.jitter_from_data", .label = "MPF jitter from RKHD",
       .help = "the per-step heading noise from RKHD's estimate of the walk's gait jitter; off: mpf.heading_jitter_sd_deg",
       .group = kGroupMpf, .advanced = true}));
  rows.push_back(mpf<&F::heading_jitter_sd_deg>({.key = "mpf.heading_jitter_sd_deg", .label = "MPF heading jitter", .unit = "deg",
                                                 .help = "per-step heading noise, not carried over (where not from RKHD)",
                                                 .advanced = true, .min = 0.0, .max = 90.0, .decimals = 1}));
  rows.push_back(mpf<&F::start_sd_m>({.key = "mpf.start_sd_m", .label = "MPF start spread", .unit = "m",
                                      .help = "spread of the start: the first truth mark's own uncertainty",
                                      .advanced = true, .min = 0.0, .max = 100.0}));
  rows.push_back(mpf<&F::scale_limit_sd>({.key = "mpf.scale_limit_sd", .label = "MPF scale limit",
                                          .help = "the scale stays within its centre plus or minus this many sd; 0: only 0.3 to 2",
                                          .advanced = true, .min = 0.0, .max = 100.0, .decimals = 1}));
  rows.push_back(mpf<&F::length_jitter>({.key = "mpf.length_jitter", .label = "MPF length jitter",
                                         .help = "per-step length noise, a fraction of the step (stride variability)",
                                         .advanced = true, .min = 0.0, .max = 1.0, .decimals = 3}));
  rows.push_back(mpf<&F::cluster_cell_m>({.key = "mpf.cluster_cell_m", .label = "MPF cluster cell", .unit = "m",
                                          .help = "grid cell of the clusters: under the depth of the shops between parallel corridors",
                                          .advanced = true, .min = 0.0, .max = 100.0, .min_open = true, .decimals = 1}));
  rows.push_back(mpf<&F::resample_below>({.key = "mpf.resample_below", .label = "MPF resample below",
                                          .help = "resample when the effective sample size is below this share of the particles",
                                          .advanced = true, .min = 0.0, .max = 1.0}));
  rows.push_back(mpf<&F::recovery_spread_m>({.key = "mpf.recovery_spread_m", .label = "MPF recovery spread", .unit = "m",
                                             .help = "when every particle dies: the cloud is drawn again this far (doubling per "
                                                     "attempt) around the last survivors; 0: only widen the noise",
                                             .advanced = true, .min = 0.0, .max = 100.0, .decimals = 1}));
  rows.push_back(mpf<&F::recovery_offset_sd_deg>({.key = "mpf.recovery_offset_sd_deg", .label = "MPF recovery offset sd",
                                                  .unit = "deg",
                                                  .help = "and the heading offsets spread by this (doubling per attempt); 0: kept",
                                                  .advanced = true, .min = 0.0, .max = 90.0, .decimals = 1}));
  rows.push_back(mpf_integer<&F::recovery_patience>({.key = "mpf.recovery_patience", .label = "MPF recovery patience",
                                                     .help = "recoveries in a run (under 10 steps apart) re-seeded before a wall is "
                                                             "taken for a missing door",
                                                     .advanced = true, .min = 0.0, .max = 1000.0}));
}

}  // namespace headway::parameter_rows
