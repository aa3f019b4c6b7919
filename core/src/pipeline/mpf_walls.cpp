// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/pipeline/mpf_walls.hpp"

#include <array>
#include <filesystem>
#include <fstream>
#include <list>
#include <mutex>

#include "headway/mapmatching/grid_walls.hpp"
#include "headway/pipeline/project.hpp"
#include "headway/plan/plan_beside.hpp"
#include "headway/plan/wall_mask.hpp"

namespace headway {
namespace fs = std::filesystem;

namespace {

// A file's bytes, told apart by their length and FNV-1a hash: a file written again is another
// file even where its modification time is not (a second save within the file system's resolution).
struct FileContent {
  std::uint64_t bytes = 0, hash = 0;
  bool operator==(const FileContent&) const = default;
};

FileContent content_of(const std::string& path) {
  FileContent c;
  std::ifstream in(path, std::ios::binary);
  if (!in) return c;
  c.hash = 14695981039346656037ull;
  std::array<char, 1 << 16> buffer{};
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto n = static_cast<std::size_t>(in.gcount());
    for (std::size_t i = 0; i < n; ++i) c.hash = (c.hash ^ static_cast<unsigned char>(buffer[i])) * 1099511628211ull;
    c.bytes += n;
  }
  return c;
}

// Walls from one image, placed and extracted one way, from the file's bytes as they were then.
struct ImageWalls {
  FloorImage image;
  WallImageOptions options;
  std::string mask;
  FileContent content;
  MpfWalls walls;
};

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
  const FileContent content = content_of(mask.empty() ? im.path : mask);
  static std::mutex mutex;
  static std::list<ImageWalls> cache;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    for (auto it = cache.begin(); it != cache.end(); ++it) {
      if (!(it->image == im && it->options == o && it->mask == mask && it->content == content)) continue;
      cache.splice(cache.begin(), cache, it);
      return cache.front().walls;
    }
  }
  MpfWalls w = image_walls_uncached(im, o, mask);
  const std::lock_guard<std::mutex> lock(mutex);
  cache.push_front({im, o, mask, content, w});
  if (cache.size() > 24) cache.pop_back();
  return w;
}

// Walls painted over the image, placed as the image is; the last ones built are kept (an edit of
// anything but the walls runs MPF again in the same walls).
MpfWalls painted_walls(const std::shared_ptr<const PaintedWalls>& painted, const FloorImage& im) {
  static std::mutex mutex;
  static std::weak_ptr<const PaintedWalls> last_painted;
  static FloorImage last_placement;
  static MpfWalls last;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (last_painted.lock() == painted && last_placement == im) return last;
  }
  MpfWalls w;
  w.source = "painted";
  w.file = im.path;
  int width_px = im.width_px, height_px = im.height_px;
  if ((width_px <= 0 || height_px <= 0) && !im.path.empty()) {
    if (const auto size = png_size(im.path)) std::tie(width_px, height_px) = *size;
  }
  const WallGrid& g = painted->geometry();
  if (width_px > 0 && height_px > 0 && (g.image_width_px != width_px || g.image_height_px != height_px)) {
    w.why_not = "the walls painted are for an image of " + std::to_string(g.image_width_px) + " x " +
                std::to_string(g.image_height_px) + " px, the floor image is " + std::to_string(width_px) + " x " +
                std::to_string(height_px) + " px: MPF did not run";
    w.why_not_file = im.path;
    return w;
  }
  WallGrid grid = painted->placed(im).grid();
  w.index = std::make_shared<const WallIndex>(grid_wall_segments(grid));
  w.grid = std::make_shared<const WallGrid>(std::move(grid));
  const std::lock_guard<std::mutex> lock(mutex);
  last_painted = painted;
  last_placement = im;
  last = w;
  return w;
}

}  // namespace

MpfWalls mpf_walls(const Plan& plan, const MpfOptions& o, const std::string& plan_file,
                   const std::shared_ptr<const PaintedWalls>& painted) {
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
  if (painted) return painted_walls(painted, im);
  return image_walls(im, o.image_walls);
}

}  // namespace headway
