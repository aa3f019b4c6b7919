#include "headway/widgets/analysis_plots.hpp"

#include <QMouseEvent>
#include <QToolTip>
#include <algorithm>
#include <cmath>

#include "headway/base/angles.hpp"
#include "headway/widgets/method_style.hpp"

namespace headway::widgets {
namespace {

QVector<double> qvec(const std::vector<double>& v) { return QVector<double>(v.begin(), v.end()); }

// A long, uniformly sampled series reduced to its min/max envelope in `buckets` buckets (each keeps
// its extremes in time order), so that a one-hour recording draws as fast as a minute and looks
// the same at any screen resolution. Short series pass unchanged; NaN gaps are kept.
void decimate(const QVector<double>& x, const QVector<double>& y, QVector<double>& xo, QVector<double>& yo,
              qsizetype buckets = 4000) {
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
  xs.clear();
  ys.clear();
  xs.reserve(x.size() + 16);
  ys.reserve(y.size() + 16);
  for (qsizetype i = 0; i < x.size(); ++i) {
    if (i > 0 && std::abs(y[i] - y[i - 1]) > 180.0) {
      xs.push_back(0.5 * (x[i] + x[i - 1]));
      ys.push_back(std::nan(""));
    }
    xs.push_back(x[i]);
    ys.push_back(y[i]);
  }
}

// Azimuths plotted in [0, 360) with a gap where the series wraps across north.
void add_azimuth_graph(QCustomPlot* plot, const QVector<double>& x, const QVector<double>& y, const QPen& pen,
                       const QString& name, QCPAxis* key = nullptr, QCPAxis* value = nullptr) {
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
  auto* c = new QCPCurve(plot->xAxis, plot->yAxis);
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

// Tick labels of an unwrapped heading axis, folded back into [0, 360).
class AzimuthTicker : public QCPAxisTickerFixed {
 protected:
  QString getTickLabel(double tick, const QLocale&, QChar, int) override {
    return QString::number(wrap360(std::round(tick)), 'f', 0);
  }
};

// The raw heading made continuous through north, within one band: it is unwrapped, and folded
// back into [0, 360) (with a gap) only when it leaves [−180°, 540°), so a corridor at 0° is not cut
// in two and a walk of many loops keeps a readable axis. Other series are placed on the same
// band, each value the turn nearest to the raw heading of its step.
constexpr double kBandLow = -180.0, kBandHigh = 540.0;
QVector<double> unwrap(const QVector<double>& azimuth) {
  QVector<double> u(azimuth.size());
  for (qsizetype i = 0; i < u.size(); ++i) {
    u[i] = i == 0 ? azimuth[0] : u[i - 1] + angle_diff(azimuth[i], azimuth[i - 1]);
    if (u[i] < kBandLow || u[i] >= kBandHigh) u[i] = wrap360(u[i]);
  }
  return u;
}
QVector<double> unwrap_near(const QVector<double>& azimuth, const QVector<double>& raw, const QVector<double>& raw_unwrapped) {
  QVector<double> u(azimuth.size());
  for (qsizetype i = 0; i < u.size(); ++i) u[i] = raw_unwrapped[i] + angle_diff(azimuth[i], raw[i]);
  return u;
}
// A gap (NaN) wherever a banded series folds back.
void set_banded_data(QCPGraph* g, const QVector<double>& x, const QVector<double>& y) {
  QVector<double> xs, ys;
  insert_wrap_gaps(x, y, xs, ys);
  g->setData(xs, ys, true);
}

// Pens wider than 1 px go through Qt's general stroker, which is slow on thousands of spiky
// segments; at 1 px Qt uses its fast cosmetic stroker. Long series get the thin pen.
QPen line_pen(const QColor& c, double width, qsizetype points) { return QPen(c, points > 1500 ? 1.0 : width); }

// An x range shaded across the whole value range, behind the grid and the lines. The colour is
// opaque on purpose: Qt's raster engine blends translucent fills slowly (a hundred translucent
// windows took 40 ms to draw on a one-hour walk, opaque ones 1 ms), and on the white background
// a pale opaque colour looks the same. Rectangles stay vector in PDF and SVG.
void add_window(QCustomPlot* plot, double x0, double x1, double lo, double hi, const QColor& colour) {
  auto* r = new QCPItemRect(plot);
  r->topLeft->setCoords(x0, hi);
  r->bottomRight->setCoords(x1, lo);
  r->setPen(Qt::NoPen);
  r->setBrush(colour);
  r->setLayer(QStringLiteral("background"));
  r->setSelectable(false);
}

// Step indices to x values of a per-step series.
QVector<double> step_axis(std::size_t n) {
  QVector<double> x(static_cast<qsizetype>(n));
  for (qsizetype i = 0; i < x.size(); ++i) x[i] = static_cast<double>(i);
  return x;
}

}  // namespace

AnalysisPlot::AnalysisPlot(QWidget* parent) : QCustomPlot(parent) {
  plotLayout()->insertRow(0);
  QFont f = font();
  f.setPointSizeF(f.pointSizeF() + 1.5);
  f.setBold(true);
  title_ = new QCPTextElement(this, QString(), f);
  plotLayout()->addElement(0, 0, title_);
  QFont lf = font();
  lf.setPointSizeF(std::max(6.0, lf.pointSizeF() - 1.0));
  legend->setFont(lf);
  legend->setBrush(QColor(255, 255, 255, 220));
  legend->setVisible(true);
  setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  setNoAntialiasingOnDrag(true);
  // Spiky polylines of thousands of points (signals, filter traces) stroke slowly as one path.
  setPlottingHint(QCP::phFastPolylines, true);
  style_axis_rect(axisRect());
}

void AnalysisPlot::reset(const QString& title) {
  clearPlottables();
  clearItems();
  cursor_line_ = nullptr;
  x_to_step_.clear();
  step_times_.clear();
  step_axis_ = false;
  title_->setText(title);
  yAxis->setScaleType(QCPAxis::stLinear);
  yAxis->setTicker(QSharedPointer<QCPAxisTicker>(new QCPAxisTicker));
}

void AnalysisPlot::set_cursor_step(int step) {
  cursor_step_ = step;
  if (!step_axis_ && step_times_.empty()) return;
  double x = static_cast<double>(step);
  if (!step_times_.empty()) {
    x = step >= 0 && step < static_cast<int>(step_times_.size()) ? step_times_[static_cast<std::size_t>(step)] : std::nan("");
  } else if (!x_to_step_.empty()) {  // the first x (update) of that step
    const auto it = std::find(x_to_step_.begin(), x_to_step_.end(), step);
    x = it == x_to_step_.end() ? std::nan("") : static_cast<double>(it - x_to_step_.begin() + 1);
  }
  if (!cursor_line_) {
    cursor_line_ = new QCPItemStraightLine(this);
    cursor_line_->setPen(QPen(QColor(0, 0, 0, 140), 1.0));
  }
  cursor_line_->setVisible(step >= 0 && !std::isnan(x));
  cursor_line_->point1->setCoords(x, 0.0);
  cursor_line_->point2->setCoords(x, 1.0);
  replot(QCustomPlot::rpQueuedReplot);
}

QString AnalysisPlot::readout(double x, double y) const {
  return QStringLiteral("%1: %2\n%3: %4")
      .arg(xAxis->label().isEmpty() ? QStringLiteral("x") : xAxis->label())
      .arg(x, 0, 'f', 2)
      .arg(yAxis->label().isEmpty() ? QStringLiteral("y") : yAxis->label())
      .arg(y, 0, 'g', 5);
}

void AnalysisPlot::mouseMoveEvent(QMouseEvent* e) {
  QCustomPlot::mouseMoveEvent(e);
  if (e->buttons() != Qt::NoButton) return;
  const double x = xAxis->pixelToCoord(e->position().x());
  if (axisRect()->rect().contains(e->position().toPoint())) {  // the hover read-out
    QToolTip::showText(e->globalPosition().toPoint(), readout(x, yAxis->pixelToCoord(e->position().y())), this);
  }
  if (!step_times_.empty()) {
    const auto it = std::lower_bound(step_times_.begin(), step_times_.end(), x);
    const int step = it == step_times_.end() ? -1 : static_cast<int>(it - step_times_.begin());
    if (step != cursor_step_) Q_EMIT stepHovered(step);
    return;
  }
  if (!step_axis_) return;
  int step = static_cast<int>(std::lround(x));
  if (!x_to_step_.empty()) {
    const long k = std::lround(x) - 1;
    step = k >= 0 && k < static_cast<long>(x_to_step_.size()) ? x_to_step_[static_cast<std::size_t>(k)] : -1;
  }
  if (step != cursor_step_) Q_EMIT stepHovered(step);
}

void AnalysisPlot::set_axis_titles(const QString& x, const QString& y) {
  xAxis->setLabel(x);
  yAxis->setLabel(y);
}

// --- trajectories --------------------------------------------------------------------------
void TrajectoryPlot::show_analysis(const Analysis& a, const PlotContext& ctx) {
  reset(ctx.title + QStringLiteral(": trajectories"));
  set_axis_titles(QStringLiteral("x (m, east or plan right)"), QStringLiteral("y (m, north or plan up)"));
  if (ctx.plan && ctx.plan->image && !ctx.floor_image.isNull()) {
    const FloorImage& im = *ctx.plan->image;
    auto* pix = new QCPItemPixmap(this);
    pix->setPixmap(QPixmap::fromImage(ctx.floor_image));
    pix->setScaled(true, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
    pix->topLeft->setCoords(-im.origin_x_px * im.metres_per_pixel, im.origin_y_px * im.metres_per_pixel);
    pix->bottomRight->setCoords((ctx.floor_image.width() - im.origin_x_px) * im.metres_per_pixel,
                                (im.origin_y_px - ctx.floor_image.height()) * im.metres_per_pixel);
    pix->setLayer(QStringLiteral("background"));
    pix->setClipToAxisRect(true);
  }
  if (ctx.plan && !ctx.plan->outlines.empty()) {  // a vector plan's shapes, as one curve with gaps
    QVector<double> x, y;
    for (const PlanOutline& o : ctx.plan->outlines) {
      for (const auto& [px, py] : o.points_m) {
        x.push_back(px);
        y.push_back(py);
      }
      x.push_back(std::nan(""));
      y.push_back(std::nan(""));
    }
    add_curve(this, x, y, QPen(QColor(120, 120, 120), 1.0), QStringLiteral("plan outlines"));
  }
  if (ctx.plan) {
    bool first = true;
    for (const Corridor& c : ctx.plan->corridors) {
      QCPCurve* cc = add_curve(this, {c.x0_m, c.x1_m}, {c.y0_m, c.y1_m}, QPen(kCorridorColor, 1.2, Qt::DashLine),
                               QStringLiteral("corridor centre lines"));
      if (!first) cc->removeFromLegend();
      first = false;
    }
  }
  if (!a.recording().truth.empty()) {
    QVector<double> x, y;
    for (const TruthPoint& p : a.recording().truth) {
      x.push_back(p.x_m);
      y.push_back(p.y_m);
    }
    QCPCurve* t = add_curve(this, x, y, QPen(kTruthColor, 1.5), QStringLiteral("truth (reference points)"));
    t->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, kTruthColor, Qt::white, 6));
  }
  auto track_curve = [&](const Track& tr, const QPen& pen, const QString& name) {
    QVector<double> x{a.pdr().start_x_m}, y{a.pdr().start_y_m};
    for (std::size_t i = 0; i < a.pdr().steps.size(); ++i) {
      if (!a.pdr().steps[i].integrated) continue;
      x.push_back(tr.x_m[i]);
      y.push_back(tr.y_m[i]);
    }
    add_curve(this, x, y, line_pen(pen.color(), pen.widthF(), x.size()), name);
  };
  if (a.methods) {
    for (Method m : kMethods) {
      if (ctx.visible_method(m)) track_curve(a.result(m).track, QPen(method_color(m), 1.8), method_label(m));
    }
  } else {
    track_curve(a.raw_track, QPen(method_color(Method::ohd), 1.8), QStringLiteral("raw heading"));
  }
  QCPCurve* start = add_curve(this, {a.pdr().start_x_m}, {a.pdr().start_y_m}, QPen(Qt::black), QStringLiteral("start"));
  start->setLineStyle(QCPCurve::lsNone);
  start->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssStar, QPen(Qt::black, 2), QBrush(Qt::yellow), 14));
  legend->setVisible(true);
  axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignLeft);
  prepare_for_size(width(), height());
}

void TrajectoryPlot::prepare_for_size(int width, int height) {
  rescaleAxes();
  // A margin, then metres square: widen whichever axis is too short for the plot's shape.
  const double pad_x = 0.05 * xAxis->range().size() + 1.0, pad_y = 0.05 * yAxis->range().size() + 1.0;
  xAxis->setRange(xAxis->range().lower - pad_x, xAxis->range().upper + pad_x);
  yAxis->setRange(yAxis->range().lower - pad_y, yAxis->range().upper + pad_y);
  if (width > 0 && height > 0) {
    setViewport(QRect(0, 0, width, height));
    plotLayout()->setOuterRect(QRect(0, 0, width, height));
    plotLayout()->update(QCPLayoutElement::upPreparation);
    plotLayout()->update(QCPLayoutElement::upMargins);
    plotLayout()->update(QCPLayoutElement::upLayout);
  }
  const QRect r = axisRect()->rect();
  if (r.width() <= 0 || r.height() <= 0) return;
  const double mx = xAxis->range().size() / r.width(), my = yAxis->range().size() / r.height();
  if (mx > my) yAxis->setRange(yAxis->range().center(), mx * r.height(), Qt::AlignCenter);
  else xAxis->setRange(xAxis->range().center(), my * r.width(), Qt::AlignCenter);
}

// --- headings --------------------------------------------------------------------------------
void HeadingPlot::show_analysis(const Analysis& a, const PlotContext& ctx) {
  reset(ctx.title + QStringLiteral(": headings"));
  step_axis_ = true;
  set_axis_titles(QStringLiteral("step"), QStringLiteral("heading (°, clockwise from north or plan up)"));
  const QVector<double> x = step_axis(a.pdr().steps.size());
  // Headings are drawn unwrapped (continuous through north); the labels read as azimuths.
  QVector<double> raw;
  for (const Step& s : a.pdr().steps) raw.push_back(s.heading_raw_deg);
  const QVector<double> raw_u = unwrap(raw);
  QCPGraph* rg = addGraph();
  set_banded_data(rg, x, raw_u);
  rg->setPen(line_pen(kRawColor, 2.5, x.size()));
  rg->setName(QStringLiteral("raw ξ (= OHD)"));
  if (a.methods) {
    for (Method m : kMethods) {
      if (m == Method::ohd || !ctx.visible_method(m)) continue;
      QCPGraph* g = addGraph();
      set_banded_data(g, x, unwrap_near(qvec(a.result(m).heading_deg), raw, raw_u));
      g->setPen(line_pen(method_color(m), 1.3, x.size()));
      g->setName(method_label(m));
    }
    QVector<double> tx, ty;
    for (std::size_t i = 0; i < a.pdr().steps.size(); ++i) {
      if (!a.methods->turning[i]) continue;
      tx.push_back(static_cast<double>(i));
      ty.push_back(raw_u[static_cast<qsizetype>(i)]);
    }
    QCPGraph* t = addGraph();
    t->setData(tx, ty, true);
    t->setLineStyle(QCPGraph::lsNone);
    t->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssTriangle, QPen(Qt::black), QBrush(Qt::white), 7));
    t->setName(QStringLiteral("turning step (eq. 7)"));
  }
  xAxis->setRange(-1.0, std::max<double>(1.0, static_cast<double>(a.pdr().steps.size())));
  double lo = 0.0, hi = 360.0;
  if (!raw_u.isEmpty()) {
    lo = *std::min_element(raw_u.begin(), raw_u.end()) - 30.0;
    hi = *std::max_element(raw_u.begin(), raw_u.end()) + 30.0;
  }
  yAxis->setRange(lo, hi);
  for (double d : a.directions_deg) {  // every turn of each corridor direction in view
    for (double v = d + 360.0 * std::floor((lo - d) / 360.0); v <= hi; v += 360.0) {
      if (v < lo) continue;
      auto* l = new QCPItemStraightLine(this);
      l->point1->setCoords(0.0, v);
      l->point2->setCoords(1.0, v);
      l->setPen(QPen(kCorridorColor, 1.0, Qt::DashLine));
    }
  }
  if (a.methods) {  // the training windows: yellow fitted, grey rejected by the gate
    for (const StraightSegment& seg : a.methods->segments) {
      if (!seg.mean_heading_deg) continue;
      add_window(this, static_cast<double>(seg.training_steps.front()) - 0.5,
                 static_cast<double>(seg.training_steps.back()) + 0.5, lo, hi,
                 seg.fitted ? QColor(255, 238, 196) : QColor(234, 234, 234));
    }
  }
  QSharedPointer<AzimuthTicker> ticker(new AzimuthTicker);
  ticker->setTickStep(hi - lo > 600.0 ? 90.0 : 45.0);
  yAxis->setTicker(ticker);
  axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
}

// --- Kalman covariance and coefficients ---------------------------------------------------------
namespace {
constexpr std::size_t kMaxMarkedUpdates = 300;  // beyond this, markers and segment lines are clutter

void mark_segments(QCustomPlot* plot, const HeadingMethodsResult& r) {
  if (r.kf_trace.size() > kMaxMarkedUpdates) return;
  for (std::size_t k = 1; k < r.kf_trace.size(); ++k) {
    if (r.kf_trace[k].segment == r.kf_trace[k - 1].segment) continue;
    auto* l = new QCPItemStraightLine(plot);
    l->point1->setCoords(static_cast<double>(k) + 0.5, 0.0);
    l->point2->setCoords(static_cast<double>(k) + 0.5, 1.0);
    l->setPen(QPen(QColor(150, 150, 150), 1.0, Qt::DotLine));
  }
}
const QColor kCoefficientColors[5] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40}, {148, 103, 189}};
const char* const kCoefficientNames[5] = {"A", "B", "C", "D", "E"};
}  // namespace

// One graph per coefficient over the Kalman updates; `value(row, j)` picks what is drawn.
// Fills the update → step map of the shared cursor.
template <class Value>
void AnalysisPlot::add_kalman_graphs(const HeadingMethodsResult& r, const Value& value, const QString& name_pattern) {
  const auto& tr = r.kf_trace;
  step_axis_ = true;
  for (const KalmanTraceRow& row : tr) x_to_step_.push_back(static_cast<int>(row.step));
  for (int j = 0; j < 5; ++j) {
    QVector<double> x, y;
    for (std::size_t k = 0; k < tr.size(); ++k) {
      x.push_back(static_cast<double>(k + 1));
      y.push_back(value(tr[k], j));
    }
    QCPGraph* g = addGraph();
    g->setData(x, y, true);
    g->setPen(line_pen(kCoefficientColors[j], 1.5, tr.size() > kMaxMarkedUpdates ? 100000 : 0));
    if (tr.size() <= kMaxMarkedUpdates) g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 4));
    g->setName(name_pattern.arg(QString::fromLatin1(kCoefficientNames[j])));
  }
  mark_segments(this, r);
  rescaleAxes();
  xAxis->setRange(0.5, static_cast<double>(tr.size()) + 0.5);
}

void CovariancePlot::show_analysis(const Analysis& a, const PlotContext& ctx) {
  reset(ctx.title + QStringLiteral(": Kalman covariance (paper Fig. 6)"));
  set_axis_titles(QStringLiteral("Kalman update (training steps of the fitted segments in order)"),
                  QStringLiteral("diagonal of P (deg²), log scale"));
  yAxis->setScaleType(QCPAxis::stLogarithmic);
  yAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
  yAxis->setNumberFormat(QStringLiteral("eb"));
  yAxis->setNumberPrecision(0);
  if (!a.methods || a.methods->kf_trace.empty()) return;
  add_kalman_graphs(*a.methods, [](const KalmanTraceRow& row, int j) { return std::max(1e-12, row.p_diagonal(j)); },
                    QStringLiteral("P[%1,%1]"));
  yAxis->setRange(yAxis->range().lower / 2.0, yAxis->range().upper * 2.0);  // a margin in log scale
  axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignLeft);
}

void CoefficientPlot::show_analysis(const Analysis& a, const PlotContext& ctx) {
  reset(ctx.title + QStringLiteral(": Kalman state A…E (paper Fig. 7)"));
  set_axis_titles(QStringLiteral("Kalman update (training steps of the fitted segments in order)"),
                  QStringLiteral("coefficient (°)"));
  if (!a.methods || a.methods->kf_trace.empty()) return;
  add_kalman_graphs(*a.methods, [](const KalmanTraceRow& row, int j) { return row.x.x(j); }, QStringLiteral("%1"));
}

// --- corrections -------------------------------------------------------------------------------
void CorrectionPlot::show_analysis(const Analysis& a, const PlotContext& ctx) {
  reset(ctx.title + QStringLiteral(": heading corrections δ"));
  step_axis_ = true;
  set_axis_titles(QStringLiteral("step"), QStringLiteral("correction δ (°)"));
  if (!a.methods) return;
  for (Method m : {Method::lhd, Method::khd, Method::rkhd}) {
    if (!ctx.visible_method(m)) continue;
    const auto& d = m == Method::lhd ? a.methods->lhd_delta_deg
                    : m == Method::khd ? a.methods->khd_delta_deg
                                       : a.robust->delta_deg;
    QVector<double> x, y;
    for (std::size_t i = 0; i < d.size(); ++i) {
      x.push_back(static_cast<double>(i));
      y.push_back(d[i] ? *d[i] : std::nan(""));
    }
    QCPGraph* g = addGraph();
    g->setData(x, y, true);
    g->setPen(line_pen(method_color(m), 1.3, x.size()));
    if (x.size() <= 1500) g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 3));
    g->setName(method_label(m));
  }
  rescaleAxes();
  xAxis->setRange(-1.0, std::max<double>(1.0, static_cast<double>(a.pdr().steps.size())));
  if (yAxis->range().size() < 2.0) yAxis->setRange(yAxis->range().center(), 2.0);
}

// --- position error ----------------------------------------------------------------------------
void PositionErrorPlot::show_analysis(const Analysis& a, const PlotContext& ctx) {
  reset(ctx.title + QStringLiteral(": position error at the reference points"));
  set_axis_titles(QStringLiteral("time since the start (s)"), QStringLiteral("position error (m)"));
  if (!a.methods || a.recording().truth.empty()) return;
  QVector<double> t;
  for (const TruthPoint& p : a.recording().truth) {
    if (p.t_s >= a.pdr().start_time_s) t.push_back(p.t_s - a.pdr().start_time_s);
  }
  for (const Step& st : a.pdr().steps) step_times_.push_back(st.t_s - a.pdr().start_time_s);
  for (Method m : kMethods) {
    if (!ctx.visible_method(m)) continue;
    const auto& e = a.result(m).position_errors_m;
    QCPGraph* g = addGraph();
    g->setData(t.mid(0, static_cast<qsizetype>(e.size())), qvec(e), true);
    g->setPen(QPen(method_color(m), 1.6));
    g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 5));
    g->setName(method_label(m));
  }
  rescaleAxes();
  yAxis->setRangeLower(0.0);
  axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignLeft);
}

// --- raw signals -------------------------------------------------------------------------------
void SignalsPlot::show_analysis(const Analysis& a, const PlotContext& ctx) {
  if (!gyro_rect_) {
    gyro_rect_ = new QCPAxisRect(this);
    heading_rect_ = new QCPAxisRect(this);
    plotLayout()->addElement(2, 0, gyro_rect_);
    plotLayout()->addElement(3, 0, heading_rect_);
    auto* group = new QCPMarginGroup(this);
    for (QCPAxisRect* r : {axisRect(), gyro_rect_, heading_rect_}) {
      r->setMarginGroup(QCP::msLeft | QCP::msRight, group);
      style_axis_rect(r);
    }
    // One time axis: zooming or panning the acceleration moves the other two.
    for (QCPAxisRect* r : {gyro_rect_, heading_rect_}) {
      connect(xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), r->axis(QCPAxis::atBottom),
              qOverload<const QCPRange&>(&QCPAxis::setRange));
    }
  }
  reset(ctx.title + QStringLiteral(": signals and detected steps"));
  const PdrSignals& s = a.pdr().series;
  const double t0 = s.t_s.empty() ? 0.0 : s.t_s.front();
  for (const Step& st : a.pdr().steps) step_times_.push_back(st.t_s - t0);
  QVector<double> t;
  for (double v : s.t_s) t.push_back(v - t0);
  xAxis->setLabel(QString());
  yAxis->setLabel(QStringLiteral("|a| − g (m/s²)"));
  QVector<double> dx, dy;
  decimate(t, qvec(s.acc_dynamic_mps2), dx, dy);
  QCPGraph* raw = addGraph();
  raw->setData(dx, dy, true);
  raw->setPen(QPen(QColor(190, 190, 190), 0.8));
  raw->setName(QStringLiteral("|a| − g"));
  decimate(t, qvec(s.acc_filtered_mps2), dx, dy);
  QCPGraph* filt = addGraph();
  filt->setData(dx, dy, true);
  filt->setPen(line_pen(QColor(31, 119, 180), 1.3, dx.size()));
  filt->setName(QStringLiteral("FIR low-pass"));
  QVector<double> vx, vy, px, py;
  auto value_at = [&](double time) {
    const auto i = static_cast<qsizetype>(std::llround((time - t0) * s.rate_hz));
    return s.acc_filtered_mps2[static_cast<std::size_t>(std::clamp<qsizetype>(i, 0, t.size() - 1))];
  };
  for (const Step& st : a.pdr().steps) {
    vx.push_back(st.t_start_s - t0);
    vy.push_back(value_at(st.t_start_s));
    px.push_back(st.t_peak_s - t0);
    py.push_back(value_at(st.t_peak_s));
  }
  if (!a.pdr().steps.empty()) {
    vx.push_back(a.pdr().steps.back().t_s - t0);
    vy.push_back(value_at(a.pdr().steps.back().t_s));
  }
  if (a.pdr().steps.size() > 2000) {  // markers of thousands of steps are a smear: the count stays in the legend
    vx.clear();
    vy.clear();
    px.clear();
    py.clear();
  }
  QCPGraph* valleys = addGraph();
  valleys->setData(vx, vy, true);
  valleys->setLineStyle(QCPGraph::lsNone);
  valleys->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssTriangleInverted, QColor(214, 39, 40), 6));
  valleys->setName(QStringLiteral("valleys"));
  QCPGraph* peaks = addGraph();
  peaks->setData(px, py, true);
  peaks->setLineStyle(QCPGraph::lsNone);
  peaks->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssTriangle, QColor(44, 160, 44), 6));
  peaks->setName(QStringLiteral("peaks (%1 steps)").arg(a.pdr().steps.size()));
  rescaleAxes();

  QCPAxis* gx = gyro_rect_->axis(QCPAxis::atBottom);
  QCPAxis* gy = gyro_rect_->axis(QCPAxis::atLeft);
  gy->setLabel(QStringLiteral("yaw rate (°/s, clockwise)"));
  decimate(t, qvec(s.yaw_rate_cw_dps), dx, dy);
  QCPGraph* gyro = addGraph(gx, gy);
  gyro->setData(dx, dy, true);
  gyro->setPen(QPen(QColor(255, 127, 14), 1.0));
  gyro->removeFromLegend();
  gyro->rescaleAxes();

  QCPAxis* hx = heading_rect_->axis(QCPAxis::atBottom);
  QCPAxis* hy = heading_rect_->axis(QCPAxis::atLeft);
  hx->setLabel(QStringLiteral("time since the log's first sample (s)"));
  hy->setLabel(QStringLiteral("heading (°) [%1]").arg(QString::fromLatin1(to_string(a.pdr().heading_source))));
  add_azimuth_graph(this, t, qvec(s.heading_deg), QPen(QColor(148, 103, 189), 1.0), QString(), hx, hy);
  graph(graphCount() - 1)->removeFromLegend();
  hx->setRange(xAxis->range());
  gx->setRange(xAxis->range());
  hy->setRange(0.0, 360.0);
  QSharedPointer<QCPAxisTickerFixed> ticker(new QCPAxisTickerFixed);
  ticker->setTickStep(90.0);
  hy->setTicker(ticker);
}

std::vector<std::unique_ptr<AnalysisPlot>> make_all_plots() {
  std::vector<std::unique_ptr<AnalysisPlot>> plots;
  plots.push_back(std::make_unique<TrajectoryPlot>());
  plots.push_back(std::make_unique<HeadingPlot>());
  plots.push_back(std::make_unique<CovariancePlot>());
  plots.push_back(std::make_unique<CoefficientPlot>());
  plots.push_back(std::make_unique<CorrectionPlot>());
  plots.push_back(std::make_unique<PositionErrorPlot>());
  plots.push_back(std::make_unique<SignalsPlot>());
  return plots;
}

}  // namespace headway::widgets
