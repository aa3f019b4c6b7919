// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A polyline reduced to the vertices a screen can tell apart: every point dropped lies within a
// tolerance (half a pixel on the map) of the segment drawn in its place, so the drawing looks the
// same with far fewer points. It takes one point at a time at a constant cost, so a growing
// polyline (a trail during playback) costs the same per point however long it is, and it can be
// rewound to a shorter length by re-reading only the last run. Qt-free; the caller's units
// (pixels: scale metres first).
//
// How: from the last kept vertex (the anchor), a candidate end is accepted while the segment to it
// passes within the tolerance of every point since the anchor. Each such point outside the
// tolerance's disc narrows a wedge of directions from the anchor (a sideways budget of 0.8 of the
// tolerance) and asks that the end lies no more than 0.6 of it nearer to the anchor than the point
// (0.8² + 0.6² = 1: the point is then within the tolerance of the segment even when the segment
// stops short of it). The first point that is not a valid end makes the previous point a vertex.
// Non-finite points (gaps) are kept, and the next point starts afresh.
#include <cstddef>
#include <span>
#include <vector>

namespace headway::widgets {

class PolylineDecimator {
 public:
  struct Vertex {
    std::size_t index = 0;  ///< of the point in the polyline
    double x = 0.0, y = 0.0;
  };

  /// A tolerance of 0 or less keeps every point.
  explicit PolylineDecimator(double tolerance = 0.5);

  /// The polyline's next point (its index is size() before the call).
  void add(double x, double y);
  /// Forgets the points from `count` on: the vertices kept for them are dropped and the decimator
  /// stands on the anchor of the run in which the polyline now ends. Returns the index of the
  /// first point the caller must add again (up to count − 1) for the state to be as if the
  /// polyline had been `count` points long all along.
  std::size_t rewind(std::size_t count);
  /// Forgets everything; a new tolerance.
  void clear(double tolerance);

  /// Points added so far.
  std::size_t size() const { return size_; }
  double tolerance() const { return tolerance_; }
  /// The vertices settled for good, first point first: later points never change them. The
  /// polyline as drawn is these, then the last point added (when it is not the last of these).
  const std::vector<Vertex>& settled() const { return settled_; }
  /// The last point added (valid when size() > 0).
  const Vertex& last() const { return last_; }

 private:
  bool fits(double x, double y) const;
  void narrow(double x, double y);
  void start_run_at(const Vertex& v);

  double tolerance_ = 0.5, sideways_ = 0.4, short_ = 0.3;  // the tolerance, its sideways and short parts
  std::size_t size_ = 0;
  std::vector<Vertex> settled_;
  Vertex last_;
  bool restart_ = false;  // the anchor is a gap: the next point is a vertex
  // The run since the anchor (settled_.back()): the wedge of directions a segment may take.
  bool narrowed_ = false;
  double lo_x_ = 0.0, lo_y_ = 0.0, hi_x_ = 0.0, hi_y_ = 0.0;  // unit vectors, lo clockwise of hi
  double farthest_ = 0.0;  // the run's farthest point from the anchor outside the tolerance's disc
};

/// The indices of the points a whole polyline keeps at `tolerance` (first and last included).
std::vector<std::size_t> decimate_polyline(std::span<const double> x, std::span<const double> y, double tolerance);

}  // namespace headway::widgets
