// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/mapmatching/wall_index.hpp"

#include <algorithm>
#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <cmath>
#include <cstdint>
#include <utility>

namespace headway {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

namespace {
using Point = bg::model::point<double, 2, bg::cs::cartesian>;
using Box = bg::model::box<Point>;
using Entry = std::pair<Box, std::uint32_t>;

double orient(double ax, double ay, double bx, double by, double cx, double cy) {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

bool within_box(double ax, double ay, double bx, double by, double px, double py) {
  return px >= std::min(ax, bx) && px <= std::max(ax, bx) && py >= std::min(ay, by) && py <= std::max(ay, by);
}
}  // namespace

bool segments_intersect(double ax, double ay, double bx, double by, double cx, double cy, double dx, double dy) {
  const double o1 = orient(ax, ay, bx, by, cx, cy), o2 = orient(ax, ay, bx, by, dx, dy);
  const double o3 = orient(cx, cy, dx, dy, ax, ay), o4 = orient(cx, cy, dx, dy, bx, by);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return true;
  // Touching: an end lies on the other segment.
  return (o1 == 0 && within_box(ax, ay, bx, by, cx, cy)) || (o2 == 0 && within_box(ax, ay, bx, by, dx, dy)) ||
         (o3 == 0 && within_box(cx, cy, dx, dy, ax, ay)) || (o4 == 0 && within_box(cx, cy, dx, dy, bx, by));
}

struct WallIndex::Tree {
  std::vector<std::array<double, 4>> segments;
  bgi::rtree<Entry, bgi::rstar<16>> rtree;
};

namespace {
std::unique_ptr<WallIndex::Tree> build(std::vector<std::array<double, 4>> segments) {
  segments.erase(std::remove_if(segments.begin(), segments.end(),
                                [](const std::array<double, 4>& s) {
                                  return !(std::isfinite(s[0]) && std::isfinite(s[1]) && std::isfinite(s[2]) &&
                                           std::isfinite(s[3])) ||
                                         (s[0] == s[2] && s[1] == s[3]);
                                }),
                 segments.end());
  std::vector<Entry> entries;
  entries.reserve(segments.size());
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const auto& s = segments[i];
    entries.emplace_back(Box(Point(std::min(s[0], s[2]), std::min(s[1], s[3])), Point(std::max(s[0], s[2]), std::max(s[1], s[3]))),
                         static_cast<std::uint32_t>(i));
  }
  auto t = std::make_unique<WallIndex::Tree>();
  t->segments = std::move(segments);
  t->rtree = bgi::rtree<Entry, bgi::rstar<16>>(entries.begin(), entries.end());  // packed (bulk loading)
  return t;
}

std::vector<std::array<double, 4>> outline_segments(const std::vector<PlanOutline>& outlines) {
  std::vector<std::array<double, 4>> out;
  for (const PlanOutline& o : outlines) {
    for (std::size_t i = 1; i < o.points_m.size(); ++i) {
      out.push_back({o.points_m[i - 1].first, o.points_m[i - 1].second, o.points_m[i].first, o.points_m[i].second});
    }
  }
  return out;
}
}  // namespace

WallIndex::WallIndex(const std::vector<PlanOutline>& outlines) : tree_(build(outline_segments(outlines))) {}
WallIndex::WallIndex(const std::vector<std::array<double, 4>>& segments) : tree_(build(segments)) {}
WallIndex::~WallIndex() = default;
WallIndex::WallIndex(WallIndex&&) noexcept = default;
WallIndex& WallIndex::operator=(WallIndex&&) noexcept = default;

std::size_t WallIndex::size() const { return tree_->segments.size(); }

void WallIndex::edges_near(double lo_x, double lo_y, double hi_x, double hi_y, std::vector<std::array<double, 4>>& out) const {
  const Box box(Point(lo_x, lo_y), Point(hi_x, hi_y));
  for (auto it = tree_->rtree.qbegin(bgi::intersects(box)); it != tree_->rtree.qend(); ++it) {
    out.push_back(tree_->segments[it->second]);
  }
}

bool WallIndex::crosses(double x0, double y0, double x1, double y1) const {
  const Box step(Point(std::min(x0, x1), std::min(y0, y1)), Point(std::max(x0, x1), std::max(y0, y1)));
  const auto& segs = tree_->segments;
  for (auto it = tree_->rtree.qbegin(bgi::intersects(step)); it != tree_->rtree.qend(); ++it) {
    const auto& s = segs[it->second];
    if (segments_intersect(x0, y0, x1, y1, s[0], s[1], s[2], s[3])) return true;
  }
  return false;
}

}  // namespace headway
