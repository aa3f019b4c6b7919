// Drawing helpers shared by the analysis plots (plot_drawing.hpp).
#include "plot_drawing.hpp"

#include <algorithm>
#include <cmath>

namespace headway::widgets {

QVector<double> qvec(const std::vector<double>& v) {
  QVector<double> q(static_cast<qsizetype>(v.size()));  // sized once and copied: signals of millions of samples
  std::copy(v.begin(), v.end(), q.begin());
  return q;
}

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
  xo.clear();
  yo.clear();
  const qsizetype per = (x.size() + buckets - 1) / buckets;
  for (qsizetype b = 0; b < x.size(); b += per) {
    const qsizetype e = std::min(x.size(), b + per);
    qsizetype lo = b, hi = b;
    bool gap = false;
    for (qsizetype i = b; i < e; ++i) {
      if (std::isnan(y[i])) {
        gap = true;
        continue;
      }
      if (std::isnan(y[lo]) || y[i] < y[lo]) lo = i;
      if (std::isnan(y[hi]) || y[i] > y[hi]) hi = i;
    }
    const qsizetype first = std::min(lo, hi), second = std::max(lo, hi);
    xo.push_back(x[first]);
    yo.push_back(y[first]);
    if (gap) {
      xo.push_back(x[first]);
      yo.push_back(std::nan(""));
    }
    if (second != first) {
      xo.push_back(x[second]);
      yo.push_back(y[second]);
    }
  }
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

// Azimuths plotted in [0, 360) with a gap where the series wraps across north.
void add_azimuth_graph(QCustomPlot* plot, const QVector<double>& x, const QVector<double>& y, const QPen& pen,
                       const QString& name, QCPAxis* key, QCPAxis* value) {
  QVector<double> xs, ys;
  insert_wrap_gaps(x, y, xs, ys);
  QVector<double> xd, yd;
  decimate(xs, ys, xd, yd);
  QCPGraph* g = plot->addGraph(key, value);
  g->setData(xd, yd, true);
  g->setPen(pen);
  g->setName(name);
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
