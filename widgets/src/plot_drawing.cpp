// SPDX-License-Identifier: GPL-3.0-or-later
// Drawing helpers shared by the analysis plots (plot_drawing.hpp).
#include "plot_drawing.hpp"

#include <algorithm>
#include <cmath>
#include <span>

namespace headway::widgets {

QVector<double> qvec(const std::vector<double>& v) {
  QVector<double> q(static_cast<qsizetype>(v.size()));  // sized once and copied: signals of millions of samples
  std::copy(v.begin(), v.end(), q.begin());
  return q;
}

namespace {
// The min/max envelope of a series streamed point by point into buckets of `per` points (each
// bucket keeps its lowest and highest point in time order, and a NaN after the first where it held
// a gap), so a series of millions of samples is reduced in one pass without a copy of it.
class EnvelopeBuckets {
 public:
  EnvelopeBuckets(qsizetype per, QVector<double>& xo, QVector<double>& yo) : per_(per), xo_(xo), yo_(yo) {
    xo_.clear();
    yo_.clear();
  }
  void push(double x, double y) {
    if (n_ == 0) {
      lo_ = hi_ = {x, y, 0};
      gap_ = false;
    }
    if (std::isnan(y)) {
      gap_ = true;
    } else {
      if (std::isnan(lo_.y) || y < lo_.y) lo_ = {x, y, n_};
      if (std::isnan(hi_.y) || y > hi_.y) hi_ = {x, y, n_};
    }
    if (++n_ == per_) flush();
  }
  void flush() {
    if (n_ == 0) return;
    const Point& first = lo_.i <= hi_.i ? lo_ : hi_;
    const Point& second = lo_.i <= hi_.i ? hi_ : lo_;
    xo_.push_back(first.x);
    yo_.push_back(first.y);
    if (gap_) {
      xo_.push_back(first.x);
      yo_.push_back(std::nan(""));
    }
    if (second.i != first.i) {
      xo_.push_back(second.x);
      yo_.push_back(second.y);
    }
    n_ = 0;
  }

 private:
  struct Point {
    double x, y;
    qsizetype i;  // within the bucket
  };
  qsizetype per_, n_ = 0;
  Point lo_{}, hi_{};
  bool gap_ = false;
  QVector<double>& xo_;
  QVector<double>& yo_;
};

// An angle series wraps between two samples where it jumps by more than half a turn: it crossed
// north (or, for a banded series, folded back into its band).
bool wraps(double before, double after) { return std::abs(after - before) > 180.0; }

// Calls out(x, y) for each of the n points of a series (x(i), y[i]), and, with cut_wraps, for a
// gap (halfway in x, NaN) before each point where the series wraps.
template <class X, class Emit>
void each_point(std::size_t n, X&& x, const double* y, bool cut_wraps, Emit&& out) {
  for (std::size_t i = 0; i < n; ++i) {
    if (cut_wraps && i > 0 && wraps(y[i - 1], y[i])) out(0.5 * (x(i) + x(i - 1)), std::nan(""));
    out(x(i), y[i]);
  }
}

qsizetype wrap_count(std::size_t n, const double* y) {
  qsizetype gaps = 0;
  for (std::size_t i = 1; i < n; ++i) gaps += wraps(y[i - 1], y[i]);
  return gaps;
}
}  // namespace

// The series' min/max envelope in `buckets` buckets (each keeps its extremes in time order), so
// that a ten-hour recording draws as fast as a minute and looks the same at any screen resolution;
// a series of up to 2 × buckets points (gaps included) passes whole.
void decimate_series(std::span<const double> t_s, double t0_s, std::span<const double> y, bool wrap_gaps,
                     QVector<double>& xo, QVector<double>& yo, qsizetype buckets) {
  const std::size_t n = std::min(t_s.size(), y.size());
  const auto x = [&t_s, t0_s](std::size_t i) { return t_s[i] - t0_s; };
  const qsizetype total = static_cast<qsizetype>(n) + (wrap_gaps ? wrap_count(n, y.data()) : 0);
  if (total <= 2 * buckets) {  // short: every point (and gap) as it is
    xo.clear();
    yo.clear();
    xo.reserve(total);
    yo.reserve(total);
    each_point(n, x, y.data(), wrap_gaps, [&](double px, double py) {
      xo.push_back(px);
      yo.push_back(py);
    });
    return;
  }
  EnvelopeBuckets env((total + buckets - 1) / buckets, xo, yo);
  each_point(n, x, y.data(), wrap_gaps, [&env](double px, double py) { env.push(px, py); });
  env.flush();
}

void insert_wrap_gaps(const QVector<double>& x, const QVector<double>& y, QVector<double>& xs, QVector<double>& ys) {
  // Counted first, then written through raw pointers: QList's append checks its capacity and
  // sharing at each point.
  const auto n = static_cast<std::size_t>(x.size());
  const qsizetype gaps = wrap_count(n, y.constData());
  xs.resize(x.size() + gaps);
  ys.resize(y.size() + gaps);
  double* xw = xs.data();
  double* yw = ys.data();
  each_point(n, [xi = x.constData()](std::size_t i) { return xi[i]; }, y.constData(), true, [&](double px, double py) {
    *xw++ = px;
    *yw++ = py;
  });
}

QCPCurve* add_curve(QCustomPlot* plot, const QVector<double>& x, const QVector<double>& y, const QPen& pen,
                    const QString& name) {
  return fill_curve(new QCPCurve(plot->xAxis, plot->yAxis), x, y, pen, name);
}

QCPCurve* fill_curve(QCPCurve* c, const QVector<double>& x, const QVector<double>& y, const QPen& pen,
                     const QString& name) {
  QVector<double> t(x.size());
  for (qsizetype i = 0; i < t.size(); ++i) t[i] = static_cast<double>(i);
  c->setData(t, x, y, true);
  c->setPen(pen);
  c->setName(name);
  return c;
}

void style_axis_rect(QCPAxisRect* r) {
  for (QCPAxis* ax : r->axes()) {
    ax->grid()->setSubGridVisible(false);
    ax->grid()->setPen(QPen(QColor(220, 220, 220), 0, Qt::DotLine));
  }
}

// Pens wider than 1 px go through Qt's general stroker, which is slow on thousands of spiky
// segments; at 1 px Qt uses its fast cosmetic stroker. Long series get the thin pen.
QPen line_pen(const QColor& c, double width, qsizetype points) { return QPen(c, points > 1500 ? 1.0 : width); }

// Step indices to x values of a per-step series.
QVector<double> step_axis(std::size_t n) {
  QVector<double> x(static_cast<qsizetype>(n));
  for (qsizetype i = 0; i < x.size(); ++i) x[i] = static_cast<double>(i);
  return x;
}

}  // namespace headway::widgets
