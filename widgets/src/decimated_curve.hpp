// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A curve that draws its polyline decimated to half a pixel at the scale it is drawn at
// (PolylineDecimator), and its markers, if it has any, once where several fall within half a pixel
// (DistinctMarks): a ten-hour trajectory draws with the points the screen can tell apart, and
// looks the same. Its data stays whole (the legend's placement, tests and hit tests see every
// point); only the drawing reads the decimated copies. Growing or cutting the polyline through
// append(), truncate() and set_tip() costs the same whatever its length (a tip is drawn exactly
// and moves freely: the walker at the end of a trail); a new scale (zoom, resize, an export's size)
// decimates anew in one pass at the next draw. Half a pixel is the device's: a high-resolution
// screen or a PNG at 300 dpi keeps more points; PDF and SVG (vector, zoomed into) keep every one.
// Private to headway_widgets.
#include <cstddef>

#include <qcustomplot.h>

#include "headway/widgets/distinct_marks.hpp"
#include "headway/widgets/polyline_decimator.hpp"

namespace headway::widgets {

class DecimatedCurve : public QCPCurve {
 public:
  static constexpr double kTolerancePx = 0.5;

  DecimatedCurve(QCPAxis* key_axis, QCPAxis* value_axis);
  /// The data was set or changed other than by the calls below (setData: a new size is noticed
  /// without this call): decimate anew at the next draw, with no tip.
  void data_changed();
  /// The polyline's points (the tip not counted).
  std::size_t points() const { return points_; }
  /// Keeps the first `count` points (and the tip).
  void truncate(std::size_t count);
  /// A point after the last (before the tip).
  void append(double x, double y);
  /// A last point drawn exactly after the polyline; replaced by the next call.
  void set_tip(double x, double y);
  void clear_tip();
  /// How many points the last draw drew as the line, and as markers.
  int drawn_points() const { return drawn_->size(); }
  int drawn_marks() const { return marks_->size(); }

 protected:
  void draw(QCPPainter* painter) override;

 private:
  void update_drawn(double device_px_per_px);

  std::size_t points_ = 0;
  bool has_tip_ = false;
  double tip_x_ = 0.0, tip_y_ = 0.0;
  bool built_ = false;  // the decimator follows the data at scale_x_, scale_y_
  double scale_x_ = 0.0, scale_y_ = 0.0;  // pixels per unit of the key and value axes
  PolylineDecimator decimator_;
  QSharedPointer<QCPCurveDataContainer> drawn_;
  std::size_t drawn_settled_ = 0;  // settled vertices already in drawn_
  DistinctMarks distinct_;  // the markers, followed only while there is a scatter style
  QSharedPointer<QCPCurveDataContainer> marks_;
};

}  // namespace headway::widgets
