// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/pipeline/mpf_walls.hpp"

#include <filesystem>
#include <list>
#include <mutex>

#include "headway/mapmatching/grid_walls.hpp"
#include "headway/pipeline/project.hpp"
#include "headway/plan/wall_mask.hpp"

namespace headway {
namespace fs = std::filesystem;

namespace {

// Walls from one image, placed and extracted one way, from the file as it was then.
struct ImageWalls {
  FloorImage image;
  WallImageOptions options;
  std::string mask;
  fs::file_time_type written;
  MpfWalls walls;
};

fs::file_time_type written_at(const std::string& path) {
  std::error_code ec;
  const fs::file_time_type t = fs::last_write_time(path, ec);
  return ec ? fs::file_time_type{} : t;
}

MpfWalls image_walls_uncached(const FloorImage& im, const WallImageOptions& o, const std::string& mask) {
  MpfWalls w;
  try {
    WallGridResult r = mask.empty() ? extract_walls(im, o) : read_wall_mask(mask, im, o.max_cells);
    w.source = mask.empty() ? "image" : "mask";
    w.file = mask.empty() ? im.path : mask;
    w.warnings = std::move(r.warnings);
    w.index = std::make_shared<const WallIndex>(grid_wall_segments(r.grid));
    w.grid = std::make_shared<const WallGrid>(std::move(r.grid));
  } catch (const InputError& e) {
    w.why_not = e.diagnostic().message + ": MPF did not run";
    w.why_not_file = e.diagnostic().file;
  }
  return w;
}

// The last few floors' walls (a set of walks visits a handful of floors, a sweep a few variants of each).
MpfWalls image_walls(const FloorImage& im, const WallImageOptions& o) {
  const std::string mask = wall_mask_path(im);
  const fs::file_time_type written = written_at(mask.empty() ? im.path : mask);
  static std::mutex mutex;
  static std::list<ImageWalls> cache;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    for (auto it = cache.begin(); it != cache.end(); ++it) {
      if (!(it->image == im && it->options == o && it->mask == mask && it->written == written)) continue;
      cache.splice(cache.begin(), cache, it);
      return cache.front().walls;
    }
  }
  MpfWalls w = image_walls_uncached(im, o, mask);
  const std::lock_guard<std::mutex> lock(mutex);
  cache.push_front({im, o, mask, written, w});
  if (cache.size() > 24) cache.pop_back();
  return w;
}

}  // namespace

MpfWalls mpf_walls(const Plan& plan, const MpfOptions& o, const std::string& plan_file) {
  const bool outlines = o.walls == WallSource::outlines || (o.walls == WallSource::automatic && !plan.outlines.empty());
  if (outlines) {
    MpfWalls w;
    w.source = "outlines";
    w.index = std::make_shared<const WallIndex>(plan.outlines);
    if (w.index->empty()) {
      w.index.reset();
      w.why_not = "the plan has no walls (outlines, e.g. from a GeoJSON floor): MPF did not run";
    }
    return w;
  }
  if (!plan.image || plan.image->path.empty()) {
    MpfWalls w;
    w.why_not = std::string("the plan has no floor image to take walls from (mpf.walls ") + to_string(o.walls) +
                "): MPF did not run";
    return w;
  }
  FloorImage im = *plan.image;
  auto resolve = [&](const std::string& stored) {
    return plan_file.empty() ? fs::absolute(stored).lexically_normal().string() : resolve_project_path(plan_file, stored);
  };
  im.path = resolve(im.path);
  if (!im.walls_mask.empty()) im.walls_mask = resolve(im.walls_mask);
  return image_walls(im, o.image_walls);
}

}  // namespace headway
