// SPDX-License-Identifier: GPL-3.0-or-later
// The wall test's cost with walls from a floor image against the outlines of the same floor
// (goal: at most 1.5 times). On two MS ILC floors from ../shared/data (site1-F1, the fewest walls,
// and site2-B1, the most: their GeoJSON outlines and their floor_image.png's walls, default
// extraction): MPF on a real trace of the floor, per step (1,000 particles: the filter's wall test
// for the whole cloud and the rest of its step), and one move's crosses() on 0.7 m moves from the
// image's walkable cells. The extraction itself (decode, classify, clean, segments) is timed too:
// evaluate pays it once per floor.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <optional>

#include "headway/io/read_recording.hpp"
#include "headway/mapmatching/grid_walls.hpp"
#include "headway/mapmatching/seeded_random.hpp"
#include "headway/pipeline/analysis.hpp"
#include "headway/plan/plan_beside.hpp"
#include "headway/plan/wall_extraction.hpp"

namespace {

using namespace headway;

const std::string kFloors = std::string(HEADWAY_SHARED_DATA_DIR) + "/bench/msilc2020";
const std::string kTraces[2] = {kFloors + "/site1-F1/5dd9e7c29191710006b57061.txt",
                                kFloors + "/site2-B1/5dd506b6d48f840006f1481a.txt"};
const char* const kFloorNames[2] = {"site1-F1", "site2-B1"};

// One analysis of the trace with each kind of walls, made once.
struct Floor {
  Analysis outlines, image;
};

std::optional<Floor> analyse_floor(const std::string& trace) {
  if (!std::filesystem::exists(trace)) return std::nullopt;
  const Recording rec = read_recording(trace);
  const PlanBeside found = find_plan_beside(trace, rec);
  if (!found.plan) return std::nullopt;
  AnalysisOptions o;
  o.plan = found.plan;
  Floor out{analyse(rec, o), {}};
  o.mpf.walls = WallSource::image;
  out.image = analyse(rec, o);
  if (!out.outlines.has(Method::mpf) || !out.image.has(Method::mpf)) return std::nullopt;
  return out;
}

// range(0): the floor; range(1): 0 the outlines, 1 the image.
const std::optional<Floor>& floor_walks(std::int64_t floor) {
  static const std::optional<Floor> f[2] = {analyse_floor(kTraces[0]), analyse_floor(kTraces[1])};
  return f[floor];
}

const Analysis* walk_for(benchmark::State& state) {
  const auto& f = floor_walks(state.range(0));
  if (!f) {
    state.SkipWithError("the MS floors in ../shared/data/bench/msilc2020 are missing");
    return nullptr;
  }
  state.SetLabel(std::string(kFloorNames[state.range(0)]) + (state.range(1) == 0 ? " outlines" : " image"));
  return state.range(1) == 0 ? &f->outlines : &f->image;
}

void BM_MpfOnAnMsTracePerStep(benchmark::State& state) {
  const Analysis* a = walk_for(state);
  if (!a) return;
  const Analysis::MpfInputs in = a->mpf_inputs();
  const MapMatchingOptions o = a->mpf_filter_options();
  for (auto _ : state) {
    const MapMatchingResult r = run_map_matching(*a->walls, in.length_m, in.heading_deg, in.integrated, a->pdr().start_x_m,
                                                 a->pdr().start_y_m, o, in.alternative_heading_deg);
    benchmark::DoNotOptimize(r.x_m.back());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(in.length_m.size()));
  state.counters["walls"] = static_cast<double>(a->walls->size());
  state.counters["s_per_step"] = benchmark::Counter(static_cast<double>(in.length_m.size()),
                                                     benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert,
                                                     benchmark::Counter::OneK::kIs1000);
}
BENCHMARK(BM_MpfOnAnMsTracePerStep)->ArgsProduct({{0, 1}, {0, 1}})->ArgNames({"floor", "image"})->Unit(benchmark::kMillisecond);

void BM_OneMoveCrossesOnAnMsFloor(benchmark::State& state) {
  const Analysis* a = walk_for(state);
  if (!a) return;
  const WallGrid& grid = *floor_walks(state.range(0))->image.wall_grid;
  // 4,096 moves of 0.7 m in any direction from walkable cells of the image (the same for both walls).
  std::vector<std::array<double, 4>> moves;
  SeededRandom rng(3);
  while (moves.size() < 4096) {
    const double cx = grid.width * rng.uniform(), cy = grid.height * rng.uniform();
    if (grid.blocked_at(static_cast<long>(cx), static_cast<long>(cy))) continue;
    const auto [x, y] = grid.cell_to_plan(cx, cy);
    const double h = 6.283185307179586 * rng.uniform();
    moves.push_back({x, y, x + 0.7 * std::sin(h), y + 0.7 * std::cos(h)});
  }
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    const auto& m = moves[i++ & 4095];
    hits += a->walls->crosses(m[0], m[1], m[2], m[3]);
  }
  benchmark::DoNotOptimize(hits);
}
BENCHMARK(BM_OneMoveCrossesOnAnMsFloor)->ArgsProduct({{0, 1}, {0, 1}})->ArgNames({"floor", "image"});

void BM_WallsFromTheMsFloorImage(benchmark::State& state) {
  const auto& f = floor_walks(state.range(0));
  if (!f) {
    state.SkipWithError("the MS floors in ../shared/data/bench/msilc2020 are missing");
    return;
  }
  state.SetLabel(kFloorNames[state.range(0)]);
  const FloorImage& im = f->image.wall_grid->placement;
  for (auto _ : state) {
    const WallGridResult r = extract_walls(im, WallImageOptions{});
    const WallIndex walls(grid_wall_segments(r.grid));
    benchmark::DoNotOptimize(walls.size());
  }
}
BENCHMARK(BM_WallsFromTheMsFloorImage)->Arg(0)->Arg(1)->ArgName("floor")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
