// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A graph (a series over a sorted key: the headings over the steps) that draws, at the scale it is
// drawn at, a few points a column of device pixels (ColumnEnvelope: the first, lowest, highest and
// last of each column, which a line through every point draws the same), and its markers once
// where several fall within half a pixel (DistinctMarks, the last drawn of each place kept: it is
// the one on top). QCPGraph's own adaptive sampling does the like at every draw, but walks every
// point each time and joins the line across its gaps (NaN) within a column, or drops the column;
// here the reduction is made once per scale (a zoom, a resize, an export's size) and kept while
// the plot redraws at the same scale (a playback frame moves only the cursor). Its data stays
// whole (the legend, tests and hit tests see every point); zoomed in to four points a column or
// fewer, every point is drawn; PDF and SVG (vector, zoomed into) draw every point. The data is
// meant to be set once (setData); call data_changed() after changing it in place.
//
// On the screen, once it has drawn twice alike (the same scale, clip, styles and data: playback
// or the hover moving only the cursor; a drag or a zoom changes the scale each time and is drawn
// afresh), what it drew is kept as an image of the axis rect, and each redraw with nothing changed
// draws that image: one copy of the rect, however many lines and markers it holds (a ten-hour
// walk's thousands of turning-step markers cost as much as the hour's). Exports (pmNoCaching) draw
// afresh.
// Private to headway_widgets.
#include <qcustomplot.h>

namespace headway::widgets {

class DecimatedGraph : public QCPGraph {
 public:
  static constexpr double kMarkTolerancePx = 0.5;

  DecimatedGraph(QCPAxis* key_axis, QCPAxis* value_axis);
  /// The data changed other than by a new size: reduce anew at the next draw.
  void data_changed() { built_ = false; }
  /// How many points the last draw drew as the line, and as markers.
  int drawn_points() const { return line_->size(); }
  int drawn_marks() const { return marks_->size(); }
  /// How many times the line and markers were drawn afresh into the kept image.
  int cache_fills() const { return cache_fills_; }

 protected:
  void draw(QCPPainter* painter) override;

 private:
  void update_drawn(double device_px_per_px);
  void draw_reduced(QCPPainter* painter);
  // What the kept image was drawn for; any change draws it afresh.
  struct Look {
    double key0, key1, value0, value1;  // the axes' pixels of 0 and 1
    QRect clip;
    double device_pixel_ratio;
    int size;
    QPen pen;
    QBrush brush;
    LineStyle line;
    int scatter_shape;
    double scatter_size;
    QPen scatter_pen;
    QBrush scatter_brush;
    bool antialiased, antialiased_scatters;
    int plot_antialiased, plot_not_antialiased;
    bool operator==(const Look&) const = default;
  };
  Look look(QCPPainter* painter) const;

  bool built_ = false;
  int built_size_ = -1;
  bool built_marks_ = false, built_line_ = false;  // what was reduced: the markers, the line
  // The scale the reduction was made at: device pixels of key and value 0 and 1.
  double key0_ = 0.0, key1_ = 0.0, value0_ = 0.0, value1_ = 0.0;
  QSharedPointer<QCPGraphDataContainer> line_, marks_;
  QImage cache_;  // the axis rect as last drawn, premultiplied, transparent where nothing is
  Look cached_look_{}, last_look_{};  // the image's; the last draw's
  int cache_fills_ = 0;
};

}  // namespace headway::widgets
