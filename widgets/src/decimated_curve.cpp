// SPDX-License-Identifier: GPL-3.0-or-later
// A curve drawn decimated to half a pixel at the scale it is drawn at (decimated_curve.hpp).
#include "decimated_curve.hpp"

#include <algorithm>
#include <cmath>

namespace headway::widgets {

namespace {

// Pixels per unit of a linear axis (0 when it is not laid out yet).
double pixels_per_unit(const QCPAxis& axis) {
  const QCPRange r = axis.range();
  const double s = std::abs(axis.coordToPixel(r.upper) - axis.coordToPixel(r.lower)) / r.size();
  return std::isfinite(s) && s > 0.0 ? s : 0.0;
}

}  // namespace

DecimatedCurve::DecimatedCurve(QCPAxis* key_axis, QCPAxis* value_axis)
    : QCPCurve(key_axis, value_axis), drawn_(new QCPCurveDataContainer), marks_(new QCPCurveDataContainer) {}

void DecimatedCurve::data_changed() {
  points_ = static_cast<std::size_t>(mDataContainer->size());
  has_tip_ = false;
  built_ = false;
}

// The data's t are 0, 1, 2, … (the point's index; the tip's is points_): removeAfter(points_ − 1)
// removes the tip alone.
void DecimatedCurve::truncate(std::size_t count) {
  if (count >= points_) return;
  mDataContainer->removeAfter(static_cast<double>(count) - 1.0);
  points_ = count;
  if (has_tip_) mDataContainer->add(QCPCurveData(static_cast<double>(points_), tip_x_, tip_y_));
  if (built_) {
    decimator_.rewind(count);
    drawn_settled_ = std::min(drawn_settled_, decimator_.settled().size());
    distinct_.rewind(count);
    marks_->removeAfter(static_cast<double>(count) - 1.0);
  }
}

void DecimatedCurve::append(double x, double y) {
  if (has_tip_) mDataContainer->removeAfter(static_cast<double>(points_) - 1.0);
  mDataContainer->add(QCPCurveData(static_cast<double>(points_), x, y));
  ++points_;
  if (has_tip_) mDataContainer->add(QCPCurveData(static_cast<double>(points_), tip_x_, tip_y_));
}

void DecimatedCurve::set_tip(double x, double y) {
  if (has_tip_) mDataContainer->removeAfter(static_cast<double>(points_) - 1.0);
  tip_x_ = x;
  tip_y_ = y;
  has_tip_ = true;
  mDataContainer->add(QCPCurveData(static_cast<double>(points_), x, y));
}

void DecimatedCurve::clear_tip() {
  if (!has_tip_) return;
  mDataContainer->removeAfter(static_cast<double>(points_) - 1.0);
  has_tip_ = false;
}

// Brings the decimation up to the data at the axes' scale (device pixels: a high-resolution
// screen or a PNG at 300 dpi has more of them a unit), and the points drawn up to it.
void DecimatedCurve::update_drawn(double device_px_per_px) {
  const QCPAxis* key = keyAxis();
  const QCPAxis* value = valueAxis();
  if (!key || !value) return;
  if (static_cast<std::size_t>(mDataContainer->size()) != points_ + (has_tip_ ? 1 : 0)) data_changed();  // setData
  const double sx = pixels_per_unit(*key) * device_px_per_px, sy = pixels_per_unit(*value) * device_px_per_px;
  if (!built_ || sx != scale_x_ || sy != scale_y_) {
    scale_x_ = sx;
    scale_y_ = sy;
    const double tolerance_px = sx > 0.0 && sy > 0.0 ? kTolerancePx : 0.0;  // not laid out: every point
    decimator_.clear(tolerance_px);
    drawn_->clear();
    drawn_settled_ = 0;
    distinct_.clear(tolerance_px);
    marks_->clear();
    built_ = true;
  }
  for (auto it = mDataContainer->constBegin() + static_cast<int>(decimator_.size()); decimator_.size() < points_; ++it) {
    decimator_.add(it->key * sx, it->value * sy);
  }
  const auto& settled = decimator_.settled();
  auto original = [&](std::size_t index) { return *(mDataContainer->constBegin() + static_cast<int>(index)); };
  if (drawn_settled_ > 0) drawn_->removeAfter(original(settled[drawn_settled_ - 1].index).t);
  else drawn_->clear();
  for (; drawn_settled_ < settled.size(); ++drawn_settled_) drawn_->add(original(settled[drawn_settled_].index));
  if (points_ > 0 && decimator_.last().index != settled.back().index) drawn_->add(original(decimator_.last().index));
  if (has_tip_) drawn_->add(*(mDataContainer->constEnd() - 1));
  if (mScatterStyle.isNone()) return;
  for (auto it = mDataContainer->constBegin() + static_cast<int>(distinct_.size()); distinct_.size() < points_; ++it) {
    if (distinct_.add(it->key * sx, it->value * sy)) marks_->add(*it);
  }
  marks_->removeAfter(static_cast<double>(points_) - 1.0);  // the tip's marker, drawn where it is now
  if (has_tip_) marks_->add(*(mDataContainer->constEnd() - 1));
}

// QCPCurve draws what its data container holds: for the drawing, the container is the line's
// decimated points, then (the line style off) the distinct markers'. Vector output (PDF, SVG,
// printing: zoomed into later) draws every point.
void DecimatedCurve::draw(QCPPainter* painter) {
  const QPaintEngine* engine = painter->paintEngine();
  const bool pixels = engine && (engine->type() == QPaintEngine::Raster || engine->type() == QPaintEngine::OpenGL2);
  if (!pixels || painter->modes().testFlag(QCPPainter::pmVectorized)) {
    QCPCurve::draw(painter);
    return;
  }
  const double world_scale = std::sqrt(std::abs(painter->transform().determinant()));
  update_drawn(painter->device()->devicePixelRatioF() * (world_scale > 0.0 ? world_scale : 1.0));
  struct Restore {  // the whole data and the styles back, whatever happens while drawing
    DecimatedCurve& c;
    QSharedPointer<QCPCurveDataContainer> data;
    QCPScatterStyle scatter;
    LineStyle line;
    ~Restore() {
      c.mDataContainer = data;
      c.mScatterStyle = scatter;
      c.mLineStyle = line;
    }
  } restore{*this, mDataContainer, mScatterStyle, mLineStyle};
  if (mLineStyle != lsNone) {
    mDataContainer = drawn_;
    mScatterStyle = QCPScatterStyle();
    QCPCurve::draw(painter);
  }
  if (!restore.scatter.isNone()) {
    mDataContainer = marks_;
    mScatterStyle = restore.scatter;
    mLineStyle = lsNone;
    QCPCurve::draw(painter);
  }
}
}  // namespace headway::widgets
