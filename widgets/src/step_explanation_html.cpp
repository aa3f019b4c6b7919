// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/step_explanation_html.hpp"

#include <QCoreApplication>
#include <cmath>

#include "headway/base/angles.hpp"
#include "headway/heading/heading_error_model.hpp"
#include "headway/io/file_output.hpp"
#include "headway/widgets/method_style.hpp"

namespace headway::widgets {
namespace {

QString tr(const char* text) { return QCoreApplication::translate("StepExplanation", text); }
QString num(double v, int decimals = 2) {
  if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0.0;  // no "-0.000"
  return QString::number(v, 'f', decimals);
}
QString deg(double v, int decimals = 1) { return num(v, decimals) + QStringLiteral("°"); }
// An azimuth: rounded, then wrapped, so that it reads 0.0°, never 360.0°.
QString azimuth(double v, int decimals = 1) { return deg(azimuth_for_output(v, decimals), decimals); }
QString sci(double v) { return std::abs(v) >= 0.01 || v == 0.0 ? num(v, 3) : QString::number(v, 'e', 2); }

// Each section has an anchor (the panel's links jump to them): detection, length, turn, segment,
// kalman, correction, position, rkhd, mpf.
QString section(const QString& anchor, const QString& title, const QString& body) {
  return QStringLiteral("<a name=\"%1\"></a><h4 style=\"margin:10px 0 2px 0; color:#203050\">%2</h4>%3").arg(anchor, title, body);
}
QString formula(const QString& f) {
  return QStringLiteral("<p style=\"margin:2px 0 2px 14px; font-family:serif\"><i>%1</i></p>").arg(f);
}
QString para(const QString& t) { return QStringLiteral("<p style=\"margin:2px 0\">%1</p>").arg(t); }
QString verdict(bool good, const QString& t) {
  return QStringLiteral("<b style=\"color:%1\">%2</b>").arg(good ? QStringLiteral("#1b7a1b") : QStringLiteral("#b05000"), t);
}

constexpr const char* kCoefficientNames[5] = {"A", "B", "C", "D", "E"};

QString detection_html(const StepExplanation& e) {
  const StepDetectionExplained& d = e.detection;
  const double amplitude = d.a_max_mps2 - d.a_min_mps2;
  QString body = para(tr("A step is a peak between two valleys of the low-passed dynamic acceleration |a| − |g| "
                         "(plotted above): valley at %1 s, peak at %2 s, closing valley at %3 s.")
                          .arg(num(d.t_start_s), num(d.t_peak_s), num(d.t_end_s)));
  body += para(tr("a<sub>max</sub> = %1 m/s², a<sub>min</sub> = %2 m/s², a<sub>max</sub> − a<sub>min</sub> = %3 m/s².")
                   .arg(num(d.a_max_mps2), num(d.a_min_mps2), num(amplitude)));
  QString out = section(QStringLiteral("detection"), tr("1 · Step detection (section 3)"), body);
  QString length;
  if (d.stride() && d.step_length_model == StepLengthModel::weinberg) {
    length = formula(QStringLiteral("L<sub>k</sub> = K · ⁴√(a<sub>max</sub> − a<sub>min</sub>) = %1 · ⁴√%2 = <b>%3 m</b>")
                         .arg(num(d.step_k, 3), num(amplitude), num(d.model_length_m, 3)));
  } else if (d.hurried) {
    length = para(tr("No stride: %1 is below %2 s, the least period of a stride here (a fraction of the median period "
                     "of the strides around it). Walking puts the feet down at a steady cadence; feet hurried "
                     "like this are a turn on the spot or a shuffle at a mark. <b>L<sub>k</sub> = 0 m</b>.")
                      .arg(d.hurried_by_next ? tr("the next step's period, %1 s,").arg(num(d.hurried_period_s, 3))
                                             : tr("its period T = %1 s").arg(num(d.hurried_period_s, 3)),
                           num(d.hurried_least_s, 3)));
  } else if (d.stride()) {
    const double held = held_step_period_s(d.period_s);
    length = para(tr("The step's period T, valley to closing valley, is %1 s%2. Its vertical excursion scales as "
                     "(a<sub>max</sub> − a<sub>min</sub>) · T², so the fourth root is taken of both, relative to "
                     "T<sub>0</sub> = %3 s (Weinberg's formula when T = T<sub>0</sub>):")
                     .arg(num(d.period_s, 3),
                          held != d.period_s ? tr(" (taken as %1 s, the nearest period of a stride)").arg(num(held, 2)) : QString(),
                          num(kReferenceStepPeriodS, 1)));
    length += formula(QStringLiteral("L<sub>k</sub> = K · ⁴√((a<sub>max</sub> − a<sub>min</sub>) · (T / T<sub>0</sub>)²) = "
                                     "%1 · ⁴√(%2 · (%3 / %4)²) = <b>%5 m</b>")
                          .arg(num(d.step_k, 3), num(amplitude), num(held, 3), num(kReferenceStepPeriodS, 1),
                               num(d.model_length_m, 3)));
  } else {
    length = para(tr("No stride: a<sub>max</sub> − a<sub>min</sub> = %1 m/s² is below %2 m/s², the least amplitude of a "
                     "stride on this walk (a fraction of its median step amplitude): a shuffle on the spot or a "
                     "sway while standing. <b>L<sub>k</sub> = 0 m</b>.")
                      .arg(num(amplitude), num(d.least_stride_amplitude_mps2 - d.stride_ramp_mps2)));
  }
  if (d.stride() && d.stride_weight < 1.0) {
    length += para(tr("Perhaps a stride: the amplitude %1 m/s² lies within %2 m/s² of this walk's stride threshold "
                      "%3 m/s², where strides and shuffles overlap, so the step walks %4 % of that length: "
                      "<b>L<sub>k</sub> = %5 m</b>.")
                       .arg(num(amplitude), num(d.stride_ramp_mps2), num(d.least_stride_amplitude_mps2),
                            num(100.0 * d.stride_weight, 0), num(d.length_m, 3)));
  }
  out += section(QStringLiteral("length"), d.step_length_model == StepLengthModel::weinberg ? tr("2 · Step length (Weinberg)") : tr("2 · Step length (Weinberg on the step's excursion)"), length);
  return out;
}

QString turn_html(const TurnTestExplained& t) {
  QString body = formula(tr("turning when |SGyr<sub>k</sub>| &gt; T and SGyr<sub>k</sub> · SGyr<sub>k−1</sub> &gt; 0"));
  QString values = tr("SGyr<sub>k</sub> = %1 (the z-gyro summed over the step)").arg(deg(t.gyro_sum_deg));
  if (t.previous_gyro_sum_deg) values += tr(", SGyr<sub>k−1</sub> = %1").arg(deg(*t.previous_gyro_sum_deg));
  values += tr(", T = %1.").arg(deg(t.threshold_deg));
  body += para(values);
  QString why;
  if (!t.above_threshold) why = tr("|SGyr<sub>k</sub>| ≤ T: the step is <b>straight</b>.");
  else if (!t.same_sign) why = tr("|SGyr<sub>k</sub>| &gt; T, but the previous step turned the other way: <b>straight</b> (a sway, not a turn).");
  else why = tr("|SGyr<sub>k</sub>| &gt; T in the same sense as the previous step: <b>turning</b>; the segment ends here.");
  body += para(why);
  return section(QStringLiteral("turn"), tr("3 · Turning or straight (eq. 7)"), body);
}

QString segment_html(const StepExplanation& e) {
  const SegmentExplained& s = *e.segment;
  QString body = para(tr("Straight segment %1: steps %2 to %3. Its first N = %4 straight steps train the model%5.")
                          .arg(s.index + 1).arg(s.first_step + 1).arg(s.last_step + 1).arg(s.train_steps_wanted)
                          .arg(s.training_steps.empty() ? QString()
                                                        : tr(" (here steps %1 to %2)")
                                                              .arg(s.training_steps.front() + 1)
                                                              .arg(s.training_steps.back() + 1)));
  if (s.training_position) {
    body += para(tr("This step is training step <b>%1 of %2</b>.").arg(*s.training_position).arg(s.train_steps_wanted));
  }
  if (!s.trained) {
    body += para(verdict(false, tr("Fewer than N straight steps so far: no corridor is chosen, no correction yet.")));
  } else {
    body += para(tr("Mean heading of the training steps m = %1; nearest corridor direction d = %2; |d − m| = %3, gate G = %4.")
                     .arg(azimuth(*s.mean_heading_deg), azimuth(*s.direction_deg), deg(*s.mismatch_deg), deg(s.gate_deg)));
    body += para(s.fitted ? verdict(true, tr("|d − m| &lt; G: the segment follows that corridor; LHD and KHD are fitted to it."))
                          : verdict(false, tr("|d − m| ≥ G: no corridor is close enough; LHD and KHD keep the raw heading.")));
  }
  if (e.ghd_direction_deg) {
    body += para(tr("GHD (section 3.1): ξ = %1 snaps to the nearest corridor direction, <b>%2</b>.")
                     .arg(azimuth(e.raw_heading_deg), azimuth(*e.ghd_direction_deg)));
  }
  return section(QStringLiteral("segment"), tr("4 · Segment and corridor"), body);
}

QString vector_row(const QString& name, const Eigen::Matrix<double, 5, 1>& v) {
  QString row = QStringLiteral("<tr><td>%1</td>").arg(name);
  for (int j = 0; j < 5; ++j) row += QStringLiteral("<td align=\"right\">%1</td>").arg(sci(v(j)));
  return row + QStringLiteral("</tr>");
}

QString kalman_html(const KalmanTraceRow& u) {
  const ModelRow h = heading_model_row(u.xi_deg);
  QString body = formula(tr("X = [A, B, C, D, E]ᵀ (eq. 12),   X<sub>k+1</sub> = X<sub>k</sub> + W<sub>k</sub> (eq. 13)"));
  body += formula(tr("Z = FPH − OriH = d − ξ = %1 (eq. 14)").arg(deg(u.measurement_deg, 2)));
  body += formula(tr("h = [1, sin ξ, cos ξ, sin 2ξ, cos 2ξ] = [%1, %2, %3, %4, %5] (a row of eq. 15)")
                      .arg(num(h(0), 2), num(h(1), 3), num(h(2), 3), num(h(3), 3), num(h(4), 3)));
  body += formula(tr("ν = Z − h X = %1,   S = h P hᵀ + r = %2,   K = P hᵀ / S")
                      .arg(deg(u.innovation_deg, 3), sci(u.innovation_variance)));
  QString table = QStringLiteral("<table cellspacing=\"0\" cellpadding=\"2\" border=\"0\"><tr><th></th>");
  for (const char* n : kCoefficientNames) table += QStringLiteral("<th align=\"right\">%1</th>").arg(QLatin1String(n));
  table += QStringLiteral("</tr>");
  table += vector_row(tr("gain K"), u.gain);
  table += vector_row(tr("diag P before"), u.p_diagonal_before);
  table += vector_row(tr("diag P after"), u.p_diagonal);
  table += vector_row(tr("X before"), u.x_before.x);
  table += vector_row(tr("X after"), u.x.x);
  table += QStringLiteral("</table>");
  body += table;
  body += para(tr("Update %1 of the segment: P shrinks (Figure 6, the Kalman P tab) as the coefficients settle "
                  "(Figure 7, the Kalman A…E tab).").arg(u.update));
  return section(QStringLiteral("kalman"), tr("5 · Kalman update (KHD, section 3.3)"), body);
}

QString correction_html(const StepExplanation& e) {
  const auto& khd = e.methods[static_cast<std::size_t>(Method::khd)];
  const auto& lhd = e.methods[static_cast<std::size_t>(Method::lhd)];
  if (!khd) return {};
  QString body = formula(tr("δ = A + B sin ξ + C cos ξ + D sin 2ξ + E cos 2ξ (eq. 4)"));
  if (khd->delta_deg && e.segment) {
    const auto& x = e.segment->khd.x;
    body += para(tr("KHD's coefficients for this segment: A = %1, B = %2, C = %3, D = %4, E = %5.")
                     .arg(sci(x(0)), sci(x(1)), sci(x(2)), sci(x(3)), sci(x(4))));
    body += para(tr("At ξ = %1: δ = <b>%2</b>, so KHD's heading is ξ + δ = <b>%3</b>.")
                     .arg(azimuth(e.raw_heading_deg), deg(*khd->delta_deg, 2), azimuth(khd->heading_deg)));
    if (lhd && lhd->delta_deg) body += para(tr("LHD (least squares on the same steps): δ = %1.").arg(deg(*lhd->delta_deg, 2)));
  } else {
    body += para(tr("No correction at this step: it is turning, still training, or its segment matched no corridor. "
                    "KHD keeps the raw heading ξ = %1.").arg(azimuth(e.raw_heading_deg)));
  }
  return section(QStringLiteral("correction"), tr("6 · Heading correction"), body);
}

QString position_html(const StepExplanation& e) {
  QString body = formula(tr("X<sub>i+1</sub> = X<sub>i</sub> + SL<sub>i</sub> · sin α<sub>i</sub>,   "
                            "Y<sub>i+1</sub> = Y<sub>i</sub> + SL<sub>i</sub> · cos α<sub>i</sub> (eq. 5)"));
  QString table = QStringLiteral("<table cellspacing=\"0\" cellpadding=\"2\"><tr><th align=\"left\">%1</th><th align=\"right\">α</th>"
                                 "<th align=\"right\">δ</th><th align=\"right\">x (m)</th><th align=\"right\">y (m)</th></tr>")
                      .arg(tr("method"));
  for (Method m : kMethods) {
    const auto& at = e.methods[static_cast<std::size_t>(m)];
    if (!at) continue;
    table += QStringLiteral("<tr><td><span style=\"color:%1\">■</span> %2</td><td align=\"right\">%3</td>"
                            "<td align=\"right\">%4</td><td align=\"right\">%5</td><td align=\"right\">%6</td></tr>")
                 .arg(method_color(m).name(), method_label(m), azimuth(at->heading_deg),
                      at->delta_deg ? deg(*at->delta_deg, 2) : QStringLiteral("–"), num(at->x_m), num(at->y_m));
  }
  body += table + QStringLiteral("</table>");
  return section(QStringLiteral("position"), tr("7 · Position"), body);
}

QString robust_html(const RobustAtStep& r) {
  QString body = para(tr("Its own turn test (the gyro over a window of steps, with hysteresis) says: <b>%1</b>. "
                         "It is one Kalman filter of the heading, the compass's error model (A … E) and the gyro's bias: "
                         "the gyro carries the heading from the last step, the compass corrected by the model is a "
                         "measurement (not while turning: the phone's compass lags; down-weighted where implausible), "
                         "and so is a matched corridor.")
                          .arg(r.turning ? tr("turning") : tr("straight")));
  body += para(r.measured ? tr("The step took its corridor as a measurement (gate and normalised innovation passed).")
                          : tr("The step took no corridor: its heading is the gyro-carried compass, corrected by the model."));
  body += para(r.smoothed ? tr("Shown smoothed: forward through the walk, then back, so the corridors after this step count too.")
                          : tr("Shown in real time: from this step and the steps before it."));
  body += para(tr("√(h P hᵀ) = %1 at this heading: the sd of the model's correction here, small where the walk "
                     "taught the model, near its prior where it never went")
                      .arg(deg(r.predicted_sd_deg, 2)));
  return section(QStringLiteral("rkhd"), tr("RKHD (Headway's own method, not in the paper)"), body);
}

QString mpf_html(const MpfAtStep& m, const MpfOptions& o) {
  const MapMatchingStepInfo& s = m.info;
  QString body = para(tr("Each of its %1 particles is a walker hypothesis (a position, a heading offset, a step-length "
                         "scale). It walks the step along %2's heading and dies where its move touches a wall of the "
                         "plan. The map draws the cloud: the live particles, and the moves a wall stopped.")
                          .arg(m.particles)
                          .arg(QString::fromLatin1(to_string(o.heading_source)).toUpper()));
  body += para(tr("Entered the step: <b>%1</b>; died at a wall: <b>%2</b>; alive after it: <b>%3</b> of %4.")
                   .arg(s.alive_before).arg(s.died).arg(s.alive_after).arg(m.particles));
  if (const auto alt = mpf_alternative(o); alt && o.filter.alternative_share > 0.0) {
    body += para(tr("%1 % of the particles walk %2's heading instead, for where %3's correction is wrong; they now hold "
                    "<b>%4 %</b> of the weight.")
                     .arg(num(100.0 * o.filter.alternative_share, 0))
                     .arg(QString::fromLatin1(to_string(*alt)).toUpper())
                     .arg(QString::fromLatin1(to_string(o.heading_source)).toUpper())
                     .arg(num(100.0 * s.alternative_weight, 0)));
  }
  const double threshold = o.filter.resample_below * static_cast<double>(m.particles);
  body += formula(tr("ESS = 1 / Σ w<sub>i</sub>² = %1,   resampling below %2 × %3 = %4")
                      .arg(num(s.ess, 1), num(o.filter.resample_below), QString::number(m.particles), num(threshold, 0)));
  body += para(s.resampled ? verdict(false, tr("ESS &lt; %1: the cloud was resampled (systematically): the heavy particles "
                                               "are copied, the dead and light ones dropped.").arg(num(threshold, 0)))
                           : verdict(true, tr("ESS ≥ %1: no resampling; the weights carry on.").arg(num(threshold, 0))));
  if (s.recovery >= 1 && s.recovery <= 3) {
    body += para(verdict(false, tr("Every particle died at a wall. Recovery attempt %1 of 3 saved the cloud: it was drawn "
                                   "again around the previous step's survivors (or, after repeated recoveries, only the "
                                   "noise widened ×%2) and the step tried again.")
                                    .arg(s.recovery)
                                    .arg(1 << s.recovery)));
  } else if (s.recovery > 3) {
    body += para(verdict(false, tr("Every particle died at a wall, at every attempt: the survivors moved <b>ignoring the "
                                   "walls</b> (the plan lacks a door here, or the walk left it).")));
  }
  body += para(tr("The live particles form %1 (cells of %2 m); their spread around the estimate is %3 m.%4")
                   .arg(s.clusters == 1 ? tr("one cluster") : tr("%1 separate clusters").arg(s.clusters))
                   .arg(num(o.filter.cluster_cell_m, 1))
                   .arg(num(s.spread_m))
                   .arg(s.clusters > 1 ? tr(" The estimate is the heaviest cluster's weighted mean.")
                                       : tr(" The estimate is their weighted mean.")));
  return section(QStringLiteral("mpf"), tr("MPF (Headway's map-matched particle filter, not in the paper)"), body);
}

}  // namespace

QString step_explanation_html(const StepExplanation& e, const MpfOptions* mpf) {
  QString html = QStringLiteral("<h3 style=\"margin:0\">%1</h3>")
                     .arg(tr("Step %1 of %2 · raw heading ξ = %3").arg(e.step + 1).arg(e.step_count).arg(azimuth(e.raw_heading_deg)));
  QString links = QStringLiteral("<a href=\"#detection\">%1</a> · <a href=\"#turn\">%2</a> · <a href=\"#segment\">%3</a> · "
                                 "<a href=\"#kalman\">%4</a> · <a href=\"#correction\">%5</a> · <a href=\"#position\">%6</a>")
                      .arg(tr("step"), tr("turn"), tr("corridor"), tr("Kalman"), tr("δ"), tr("position"));
  if (e.robust) links += QStringLiteral(" · <a href=\"#rkhd\">RKHD</a>");  // Headway's own, after the paper's chain
  if (e.mpf) links += QStringLiteral(" · <a href=\"#mpf\">MPF</a>");
  html += QStringLiteral("<p style=\"margin:2px 0\">%1</p>").arg(links);
  html += detection_html(e);
  if (!e.turn) {
    html += para(verdict(false, tr("No corridor directions: draw corridors or type directions to run the heading methods.")));
    return html + position_html(e);
  }
  html += turn_html(*e.turn);
  if (e.segment) html += segment_html(e);
  if (e.kalman_update) html += kalman_html(*e.kalman_update);
  html += correction_html(e);
  html += position_html(e);
  if (e.robust) html += robust_html(*e.robust);
  if (e.mpf) html += mpf_html(*e.mpf, mpf ? *mpf : MpfOptions{});
  return html;
}

}  // namespace headway::widgets
