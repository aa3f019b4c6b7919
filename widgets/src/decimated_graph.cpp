// SPDX-License-Identifier: GPL-3.0-or-later
// A graph drawn with a few points a column of device pixels (decimated_graph.hpp).
#include "decimated_graph.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "headway/widgets/column_envelope.hpp"
#include "headway/widgets/distinct_marks.hpp"

namespace headway::widgets {

DecimatedGraph::DecimatedGraph(QCPAxis* key_axis, QCPAxis* value_axis)
    : QCPGraph(key_axis, value_axis), line_(new QCPGraphDataContainer), marks_(new QCPGraphDataContainer) {}

// Brings the reduced copies up to the data at the axes' present scale, in device pixels (a
// high-resolution screen or a PNG at 300 dpi has more of them). Only the line's columns depend on
// the key's scale; the markers' places on both axes'.
void DecimatedGraph::update_drawn(double device_px_per_px) {
  const QCPAxis* key = keyAxis();
  const QCPAxis* value = valueAxis();
  const double k0 = key->coordToPixel(0.0) * device_px_per_px, k1 = key->coordToPixel(1.0) * device_px_per_px;
  const double v0 = value->coordToPixel(0.0) * device_px_per_px, v1 = value->coordToPixel(1.0) * device_px_per_px;
  const bool want_marks = !mScatterStyle.isNone();
  const bool want_line = mLineStyle != lsNone;
  const bool same_key = built_ && built_size_ == mDataContainer->size() && built_line_ == want_line && k0 == key0_ && k1 == key1_;
  const bool same_marks = !want_marks || (built_marks_ && v0 == value0_ && v1 == value1_);
  if (same_key && same_marks) return;
  const double per_key = k1 - k0, per_value = v1 - v0;
  const bool laid_out = std::isfinite(per_key) && per_key != 0.0 && std::isfinite(per_value) && per_value != 0.0;
  auto begin = mDataContainer->constBegin();
  const auto n = static_cast<std::size_t>(mDataContainer->size());
  if (!same_key) {
    line_->clear();
    if (want_line) {
      QVector<QCPGraphData> kept;
      if (!laid_out) {  // not laid out yet: every point
        kept = QVector<QCPGraphData>(begin, mDataContainer->constEnd());
      } else {
        ColumnEnvelope envelope;
        // the key's device pixel: its column on the screen
        for (auto it = begin; it != mDataContainer->constEnd(); ++it) envelope.add(k0 + per_key * it->key, it->value);
        envelope.finish();
        kept.reserve(static_cast<qsizetype>(envelope.kept().size()));
        for (std::size_t i : envelope.kept()) kept.push_back(*(begin + static_cast<int>(i)));
      }
      line_->set(kept, true);
    }
  }
  marks_->clear();
  if (want_marks) {
    // The last marker drawn at a place is on top: read from the end, keep the first of each place.
    DistinctMarks distinct(laid_out ? kMarkTolerancePx : 0.0);
    std::vector<std::size_t> kept;
    for (std::size_t r = n; r-- > 0;) {
      const QCPGraphData& d = *(begin + static_cast<int>(r));
      if (distinct.add(per_key * d.key, per_value * d.value)) kept.push_back(r);
    }
    QVector<QCPGraphData> marks;
    marks.reserve(static_cast<qsizetype>(kept.size()));
    for (auto it = kept.rbegin(); it != kept.rend(); ++it) marks.push_back(*(begin + static_cast<int>(*it)));
    marks_->set(marks, true);
  }
  built_ = true;
  built_size_ = mDataContainer->size();
  built_marks_ = want_marks;
  built_line_ = want_line;
  key0_ = k0, key1_ = k1, value0_ = v0, value1_ = v1;
}

// QCPGraph draws what its data container holds: for the drawing, the container is the reduced
// line, then (the line style off) the distinct markers, with QCPGraph's own sampling off (the
// points are already those a column needs).
void DecimatedGraph::draw_reduced(QCPPainter* painter) {
  struct Restore {  // the whole data and the styles back, whatever happens while drawing
    DecimatedGraph& g;
    QSharedPointer<QCPGraphDataContainer> data;
    QCPScatterStyle scatter;
    LineStyle line;
    bool adaptive;
    ~Restore() {
      g.mDataContainer = data;
      g.mScatterStyle = scatter;
      g.mLineStyle = line;
      g.mAdaptiveSampling = adaptive;
    }
  } restore{*this, mDataContainer, mScatterStyle, mLineStyle, mAdaptiveSampling};
  mAdaptiveSampling = false;
  if (mLineStyle != lsNone) {
    mDataContainer = line_;
    mScatterStyle = QCPScatterStyle();
    QCPGraph::draw(painter);
  }
  if (!restore.scatter.isNone()) {
    mDataContainer = marks_;
    mScatterStyle = restore.scatter;
    mLineStyle = lsNone;
    QCPGraph::draw(painter);
  }
}

DecimatedGraph::Look DecimatedGraph::look(QCPPainter* painter) const {
  return Look{keyAxis()->coordToPixel(0.0), keyAxis()->coordToPixel(1.0), valueAxis()->coordToPixel(0.0),
              valueAxis()->coordToPixel(1.0), clipRect(), painter->device()->devicePixelRatioF(),
              mDataContainer->size(), mPen, mBrush, mLineStyle, static_cast<int>(mScatterStyle.shape()),
              mScatterStyle.size(), mScatterStyle.pen(), mScatterStyle.brush(), mAntialiased,
              mAntialiasedScatters, static_cast<int>(mParentPlot->antialiasedElements()),
              static_cast<int>(mParentPlot->notAntialiasedElements())};
}

// Vector output draws every point. On the screen, a redraw with the same look draws the image
// kept from the last; exports, a selection, a fill, a transformed painter or a pixmap marker draw
// afresh.
void DecimatedGraph::draw(QCPPainter* painter) {
  const QPaintEngine* engine = painter->paintEngine();
  const bool pixels = engine && (engine->type() == QPaintEngine::Raster || engine->type() == QPaintEngine::OpenGL2);
  const bool linear = keyAxis() && valueAxis() && keyAxis()->scaleType() == QCPAxis::stLinear &&
                      valueAxis()->scaleType() == QCPAxis::stLinear;
  if (!pixels || painter->modes().testFlag(QCPPainter::pmVectorized) || !linear) {
    QCPGraph::draw(painter);
    return;
  }
  const QTransform transform = painter->transform();
  const double world_scale = std::sqrt(std::abs(transform.determinant()));
  update_drawn(painter->device()->devicePixelRatioF() * (world_scale > 0.0 ? world_scale : 1.0));
  // The painter stands at the buffer's origin, or half a pixel off it when the hint before this
  // draw turned antialiasing on (QCPPainter's shift); anything else draws afresh.
  const double shift = painter->antialiasing() ? 0.5 : 0.0;
  const bool plain_transform = transform.type() <= QTransform::TxTranslate && transform.dx() == shift && transform.dy() == shift;
  const bool keepable = plain_transform && !painter->modes().testFlag(QCPPainter::pmNoCaching) && mSelection.isEmpty() &&
                        mBrush.style() == Qt::NoBrush && mScatterStyle.shape() != QCPScatterStyle::ssPixmap &&
                        mScatterStyle.shape() != QCPScatterStyle::ssCustom;
  if (!keepable) {
    cache_ = QImage();
    draw_reduced(painter);
    return;
  }
  const Look now = look(painter);
  // The layer clips each child to its clip rect one pixel up (QCPLayer::draw): the image covers that.
  const QRect area = now.clip.translated(0, -1);
  const bool kept = !cache_.isNull() && now == cached_look_;
  if (!kept && !(now == last_look_)) {  // a new look (a drag, a zoom step): drawn afresh, not kept yet
    cache_ = QImage();
    last_look_ = now;
    draw_reduced(painter);
    return;
  }
  if (!kept) {  // drawn a second time alike: likely again (playback, hover), so kept
    const double ratio = now.device_pixel_ratio;
    cache_ = QImage(QSize(static_cast<int>(std::ceil(area.width() * ratio)), static_cast<int>(std::ceil(area.height() * ratio))),
                    QImage::Format_ARGB32_Premultiplied);
    cache_.setDevicePixelRatio(ratio);
    cache_.fill(Qt::transparent);
    QCPPainter image_painter(&cache_);
    image_painter.setMode(QCPPainter::pmNonCosmetic, painter->modes().testFlag(QCPPainter::pmNonCosmetic));
    image_painter.translate(-area.left(), -area.top());
    image_painter.setClipRect(area);
    draw_reduced(&image_painter);  // its own hints shift it as they shift the screen's painter
    image_painter.end();
    cached_look_ = now;
    ++cache_fills_;
  }
  painter->save();
  painter->translate(-shift, -shift);  // the image lies on the buffer's pixels
  painter->drawImage(QPointF(area.topLeft()), cache_);
  painter->restore();
}

}  // namespace headway::widgets
