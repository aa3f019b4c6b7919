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

qsizetype wrap_count(std::span<const double> y) {
  qsizetype gaps = 0;
  for (std::size_t i = 1; i < y.size(); ++i) gaps += std::abs(y[i] - y[i - 1]) > 180.0;
  return gaps;
}
}  // namespace

// A long, uniformly sampled series reduced to its min/max envelope in `buckets` buckets (each keeps
// its extremes in time order), so that a one-hour recording draws as fast as a minute and looks
// the same at any screen resolution. Short series pass unchanged; NaN gaps are kept.
void decimate(const QVector<double>& x, const QVector<double>& y, QVector<double>& xo, QVector<double>& yo,
              qsizetype buckets) {
  if (x.size() <= 2 * buckets) {
    xo = x;
    yo = y;
    return;
  }
  EnvelopeBuckets env((x.size() + buckets - 1) / buckets, xo, yo);
  for (qsizetype i = 0; i < x.size(); ++i) env.push(x[i], y[i]);
  env.flush();
}

void decimate_series(std::span<const double> t_s, double t0_s, std::span<const double> y, bool wrap_gaps,
                     QVector<double>& xo, QVector<double>& yo, qsizetype buckets) {
  const std::size_t n = std::min(t_s.size(), y.size());
  t_s = t_s.first(n);
  y = y.first(n);
  const qsizetype total = static_cast<qsizetype>(n) + (wrap_gaps ? wrap_count(y) : 0);
  if (total <= 2 * buckets) {  // short: every point (and gap) as it is
    xo.clear();
    yo.clear();
    xo.reserve(total);
    yo.reserve(total);
    for (std::size_t i = 0; i < n; ++i) {
      if (wrap_gaps && i > 0 && std::abs(y[i] - y[i - 1]) > 180.0) {
        xo.push_back(0.5 * ((t_s[i] - t0_s) + (t_s[i - 1] - t0_s)));
        yo.push_back(std::nan(""));
      }
      xo.push_back(t_s[i] - t0_s);
      yo.push_back(y[i]);
    }
    return;
  }
  EnvelopeBuckets env((total + buckets - 1) / buckets, xo, yo);
  for (std::size_t i = 0; i < n; ++i) {
    if (wrap_gaps && i > 0 && std::abs(y[i] - y[i - 1]) > 180.0)
      env.push(0.5 * ((t_s[i] - t0_s) + (t_s[i - 1] - t0_s)), std::nan(""));
    env.push(t_s[i] - t0_s, y[i]);
  }
  env.flush();
}

// A gap (NaN) wherever an angle series jumps by more than half a turn: it wrapped across north
// (or, for a banded series, folded back into its band).
void insert_wrap_gaps(const QVector<double>& x, const QVector<double>& y, QVector<double>& xs, QVector<double>& ys) {
  // Counted first, then written through raw pointers: a ten-hour signal has millions of samples,
  // and QList's append checks its capacity and sharing at each one.
  qsizetype gaps = 0;
  for (qsizetype i = 1; i < x.size(); ++i) gaps += std::abs(y[i] - y[i - 1]) > 180.0;
  xs.resize(x.size() + gaps);
  ys.resize(y.size() + gaps);
  double* xo = xs.data();
  double* yo = ys.data();
  const double* xi = x.constData();
  const double* yi = y.constData();
  for (qsizetype i = 0; i < x.size(); ++i) {
    if (i > 0 && std::abs(yi[i] - yi[i - 1]) > 180.0) {
      *xo++ = 0.5 * (xi[i] + xi[i - 1]);
      *yo++ = std::nan("");
    }
    *xo++ = xi[i];
    *yo++ = yi[i];
  }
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
