// SPDX-License-Identifier: GPL-3.0-or-later
// MPF's speed: 1,000 particles over a one-hour walk (6,500 steps) on a mall-like floor: a 20 × 20
// grid of 8 m shops with 4 m corridors between them (about 1,700 wall edges in the R-tree), the walk
// round and round the corridors with a 3° heading bias and 0.7 m steps. Goal: at most 1 s on one core.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "headway/mapmatching/particle_filter.hpp"

namespace {

using namespace headway;

std::vector<PlanOutline> mall() {
  std::vector<PlanOutline> out;
  const double shop = 8.0, corridor = 4.0, pitch = shop + corridor;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      const double x = corridor + i * pitch, y = corridor + j * pitch;
      PlanOutline o;
      o.points_m = {{x, y}, {x + shop, y}, {x + shop, y + shop}, {x, y + shop}, {x, y}};
      out.push_back(o);
    }
  PlanOutline floor;
  const double size = corridor + 20 * pitch;
  floor.points_m = {{0, 0}, {size, 0}, {size, size}, {0, size}, {0, 0}};
  out.push_back(floor);
  // Each shop as four separate edges as well, as a GeoJSON floor's many small shapes give.
  for (int i = 0; i < 20; ++i) {
    PlanOutline kiosk;
    const double x = corridor + i * pitch + 1.0;
    kiosk.points_m = {{x, 1.0}, {x + 0.5, 1.0}, {x + 0.5, 1.5}, {x, 1.5}, {x, 1.0}};
    out.push_back(kiosk);
  }
  return out;
}

// A rectangular loop along the corridors around 4 × 4 blocks (192 m), repeated to 6,500 steps.
void walk(std::vector<double>& length, std::vector<double>& heading, std::vector<bool>& integrated) {
  const double leg_m = 4 * 12.0;
  const int per_leg = static_cast<int>(leg_m / 0.7);
  const double headings[] = {0.0, 90.0, 180.0, 270.0};
  for (int k = 0; length.size() < 6500; ++k) {
    for (int s = 0; s < per_leg && length.size() < 6500; ++s) {
      length.push_back(0.7);
      heading.push_back(headings[k % 4] + 3.0);
      integrated.push_back(true);
    }
  }
}

void BM_MapMatchingOneHourWalk(benchmark::State& state) {
  const WallIndex walls(mall());
  std::vector<double> length, heading;
  std::vector<bool> integrated;
  walk(length, heading, integrated);
  MapMatchingOptions o;
  o.particle_count = static_cast<std::size_t>(state.range(0));
  o.heading_jitter_sd_deg = 1.0;
  o.smoother = state.range(1) != 0;  // the lineage smoother's history and its pruning
  std::size_t recovered = 0;
  for (auto _ : state) {
    const MapMatchingResult r = run_map_matching(walls, length, heading, integrated, 2.0, 2.0, o);
    recovered = r.recovered_steps + r.walls_ignored_steps;
    benchmark::DoNotOptimize(r.x_m.back());
  }
  state.counters["walls"] = static_cast<double>(walls.size());
  state.counters["steps"] = static_cast<double>(length.size());
  state.counters["recoveries"] = static_cast<double>(recovered);
}
BENCHMARK(BM_MapMatchingOneHourWalk)
    ->Args({1000, 1})
    ->Args({1000, 0})
    ->Args({300, 1})
    ->ArgNames({"particles", "smoother"})
    ->Unit(benchmark::kMillisecond);

void BM_WallCrossingTest(benchmark::State& state) {
  const WallIndex walls(mall());
  double x = 2.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(walls.crosses(x, 2.0, x + 0.5, 2.5));
    x = x > 240.0 ? 2.0 : x + 0.37;
  }
}
BENCHMARK(BM_WallCrossingTest);

}  // namespace

BENCHMARK_MAIN();
