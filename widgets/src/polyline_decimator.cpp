// SPDX-License-Identifier: GPL-3.0-or-later
// A polyline reduced to the vertices a screen can tell apart (polyline_decimator.hpp).
#include "headway/widgets/polyline_decimator.hpp"

#include <algorithm>
#include <cmath>

namespace headway::widgets {

namespace {

double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }  // > 0: b anticlockwise of a
bool finite(const PolylineDecimator::Vertex& v) { return std::isfinite(v.x) && std::isfinite(v.y); }

}  // namespace

PolylineDecimator::PolylineDecimator(double tolerance) { clear(tolerance); }

void PolylineDecimator::clear(double tolerance) {
  tolerance_ = tolerance;
  sideways_ = 0.8 * tolerance;
  short_ = 0.6 * tolerance;
  size_ = 0;
  settled_.clear();
  last_ = Vertex{};
  restart_ = false;
  narrowed_ = false;
  farthest_ = 0.0;
}

void PolylineDecimator::start_run_at(const Vertex& v) {
  last_ = v;
  restart_ = !finite(v);
  narrowed_ = false;
  farthest_ = 0.0;
}

void PolylineDecimator::add(double x, double y) {
  const Vertex p{size_++, x, y};
  if (p.index == 0 || tolerance_ <= 0.0 || restart_) {
    settled_.push_back(p);
    start_run_at(p);
    return;
  }
  if (!finite(p)) {  // a gap: the run ends at the point before it, and the gap is kept
    if (last_.index != settled_.back().index) settled_.push_back(last_);
    settled_.push_back(p);
    start_run_at(p);
    return;
  }
  if (!fits(p.x, p.y)) {  // the previous point ends the run and anchors the next one
    settled_.push_back(last_);
    start_run_at(last_);
  }
  narrow(p.x, p.y);
  last_ = p;
}

// A segment from the anchor to (x, y) passes within the tolerance of every point of the run.
bool PolylineDecimator::fits(double x, double y) const {
  const Vertex& a = settled_.back();
  const double dx = x - a.x, dy = y - a.y, d = std::hypot(dx, dy);
  if (farthest_ - d > short_) return false;
  if (!narrowed_) return true;
  if (!(d > 0.0)) return false;
  const double ux = dx / d, uy = dy / d;
  return cross(lo_x_, lo_y_, ux, uy) >= 0.0 && cross(ux, uy, hi_x_, hi_y_) >= 0.0;
}

// The point, as one of the run, bounds the directions a later segment may take.
void PolylineDecimator::narrow(double x, double y) {
  const Vertex& a = settled_.back();
  const double dx = x - a.x, dy = y - a.y, d = std::hypot(dx, dy);
  if (!(d > tolerance_)) return;  // within the tolerance of the anchor, so of any segment from it
  farthest_ = std::max(farthest_, d);
  const double s = sideways_ / d, c = std::sqrt(1.0 - s * s);  // the half-angle's sine and cosine
  const double ux = dx / d, uy = dy / d;
  const double lo_x = ux * c + uy * s, lo_y = uy * c - ux * s;  // u turned clockwise
  const double hi_x = ux * c - uy * s, hi_y = uy * c + ux * s;  // and anticlockwise
  if (!narrowed_) {
    lo_x_ = lo_x, lo_y_ = lo_y, hi_x_ = hi_x, hi_y_ = hi_y;
    narrowed_ = true;
    return;
  }
  if (cross(lo_x_, lo_y_, lo_x, lo_y) > 0.0) lo_x_ = lo_x, lo_y_ = lo_y;
  if (cross(hi_x, hi_y, hi_x_, hi_y_) > 0.0) hi_x_ = hi_x, hi_y_ = hi_y;
}

// A vertex settles when its own point or the next one is added: those before count − 1 stay.
std::size_t PolylineDecimator::rewind(std::size_t count) {
  if (count >= size_) return size_;
  while (!settled_.empty() && settled_.back().index + 1 >= count) settled_.pop_back();
  if (settled_.empty()) {
    clear(tolerance_);
    return 0;
  }
  start_run_at(settled_.back());
  size_ = settled_.back().index + 1;
  return size_;
}

std::vector<std::size_t> decimate_polyline(std::span<const double> x, std::span<const double> y, double tolerance) {
  PolylineDecimator d(tolerance);
  const std::size_t n = std::min(x.size(), y.size());
  for (std::size_t i = 0; i < n; ++i) d.add(x[i], y[i]);
  std::vector<std::size_t> kept;
  kept.reserve(d.settled().size() + 1);
  for (const auto& v : d.settled()) kept.push_back(v.index);
  if (n > 0 && kept.back() != d.last().index) kept.push_back(d.last().index);
  return kept;
}

}  // namespace headway::widgets
