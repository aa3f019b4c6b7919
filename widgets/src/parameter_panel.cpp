// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/parameter_panel.hpp"

#include "headway/metrics/walker_calibration.hpp"
#include "headway/widgets/method_style.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QMessageBox>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>
#include <QVBoxLayout>

namespace headway::widgets {
namespace {
QDoubleSpinBox* spin(double lo, double hi, int decimals, double step, const QString& suffix, const QString& tip) {
  auto* s = new QDoubleSpinBox;
  s->setRange(lo, hi);
  s->setDecimals(decimals);
  s->setSingleStep(step);
  s->setSuffix(suffix);
  s->setToolTip(tip);
  s->setKeyboardTracking(false);
  return s;
}
QSpinBox* int_spin(int lo, int hi, const QString& tip) {
  auto* s = new QSpinBox;
  s->setRange(lo, hi);
  s->setToolTip(tip);
  s->setKeyboardTracking(false);
  return s;
}
}  // namespace

ParameterPanel::ParameterPanel(QWidget* parent) : QWidget(parent) {
  auto* form = new QFormLayout;
  heading_source_ = new QComboBox;
  heading_source_->addItem(tr("automatic (device where the log has it)"), QString());
  heading_source_->addItem(tr("device orientation"), QStringLiteral("device"));
  heading_source_->addItem(tr("tilt-compensated compass"), QStringLiteral("compass"));
  heading_source_->addItem(tr("fused (eq. 6)"), QStringLiteral("fused"));
  step_length_model_ = new QComboBox;
  step_length_model_->addItem(tr("excursion: K·((amax − amin)·(T/T₀)²)^¼"), QStringLiteral("excursion"));
  step_length_model_->addItem(tr("Weinberg (paper): K·(amax − amin)^¼"), QStringLiteral("weinberg"));
  step_length_model_->setToolTip(tr("How a stride's length follows from its acceleration amplitude and its period T "
                                    "(valley to valley; T₀ = 0.5 s). Excursion, the default: the fourth root of the "
                                    "step's vertical excursion, amplitude × period², so a slower cadence with the "
                                    "same bounce walks further. Weinberg: the amplitude alone, as the paper."));
  step_k_ = spin(0.05, 2.0, 3, 0.01, tr(" m/(m/s²)^¼"),
                 tr("K of the step length model: the length of a stride of 1 m/s² amplitude and half a second. Default 0.38."));
  min_stride_ = spin(0, 0.95, 2, 0.05, QString(),
                     tr("A step below this fraction of the walk's median amplitude is no stride (a shuffle on the "
                        "spot, a sway while standing): it walks no distance. 0: every step. Default 0.6."));
  stride_ramp_ = spin(0, 0.5, 2, 0.05, QString(),
                      tr("A step within this much of the threshold above (fractions of the median amplitude) walks "
                         "part of its length: none at the threshold less it, all at the threshold plus it, so the "
                         "distance does not jump where strides and shuffles overlap. 0: a hard threshold (the default)."));
  min_stride_period_ = spin(0, 0.95, 2, 0.05, QString(),
                           tr("A step whose period, or the next step's, is below this fraction of the median period "
                              "of the strides around it (30 on either side) is no stride: feet hurried while turning "
                              "on the spot or shuffling at a mark. 0: off. Default %1.")
                               .arg(headway::kDefaultMinStridePeriodRatio));
  declination_ = spin(-180, 180, 2, 0.5, tr(" °"), tr("Magnetic declination, east positive. Default 0."));
  fusion_weight_ = spin(0, 1, 3, 0.005, QString(), tr("W of eq. 6, per IMU sample. Default 0.02."));
  directions_ = new QLineEdit;
  directions_->setPlaceholderText(tr("from the plan's corridors"));
  directions_->setToolTip(tr("Corridor directions in degrees, e.g. 125, 90, 0, 270; used instead of the plan's. "
                             "Or \"walk\": the dominant axes of the walk itself (no plan needed)."));
  turn_threshold_ = spin(0, 180, 1, 1, tr(" °"), tr("T of eq. 7: a step turns when |SGyr| > T. Paper: 10°."));
  train_steps_ = new QSpinBox;
  train_steps_->setRange(1, 200);
  train_steps_->setToolTip(tr("N training steps per straight segment. Paper: 10."));
  train_steps_->setKeyboardTracking(false);
  gate_ = spin(0.1, 90, 1, 1, tr(" °"), tr("G: a segment is fitted when |corridor − mean heading| < G. Default 15°."));
  p0_ = spin(1e-6, 1e9, 4, 100, tr(" deg²"), tr("Initial covariance diagonal p0. Paper: 1000."));
  q_ = spin(0, 1e6, 6, 1e-4, tr(" deg²"), tr("Process noise q. Paper: 1e-4."));
  r_ = spin(1e-9, 1e6, 6, 1e-4, tr(" deg²"), tr("Measurement noise r. Paper: 1e-4."));
  form->addRow(tr("Heading source"), heading_source_);
  form->addRow(tr("Step length model"), step_length_model_);
  form->addRow(tr("Step length K"), step_k_);
  form->addRow(tr("Least stride amplitude"), min_stride_);
  form->addRow(tr("Stride ramp"), stride_ramp_);
  form->addRow(tr("Least stride period"), min_stride_period_);
  form->addRow(tr("Declination"), declination_);
  form->addRow(tr("Fusion weight W"), fusion_weight_);
  use_walk_axes_ = new QPushButton(tr("Use the walk's axes"));
  use_walk_axes_->setToolTip(tr("No plan and no directions: take the dominant axes of the walk itself (\"walk\")."));
  use_walk_axes_->setVisible(false);
  connect(use_walk_axes_, &QPushButton::clicked, this, [this] {
    directions_->setText(QStringLiteral("walk"));
    emit_edited();
  });
  auto* directions_row = new QWidget;
  auto* directions_layout = new QHBoxLayout(directions_row);
  directions_layout->setContentsMargins(0, 0, 0, 0);
  directions_layout->addWidget(directions_, 1);
  directions_layout->addWidget(use_walk_axes_);
  form->addRow(tr("Directions"), directions_row);
  form->addRow(tr("Turn threshold T"), turn_threshold_);
  form->addRow(tr("Training steps N"), train_steps_);
  form->addRow(tr("Gate G"), gate_);
  form->addRow(tr("Kalman p0"), p0_);
  form->addRow(tr("Kalman q"), q_);
  form->addRow(tr("Kalman r"), r_);
  rkhd_gyro_ = new QCheckBox(tr("carry the heading by the gyro"));
  rkhd_gyro_->setToolTip(tr("RKHD (Headway's own method): the gyro carries the heading from step to step; "
                            "off: the corrected compass alone. Default on."));
  rkhd_gate_ = spin(0.1, 90, 1, 1, tr(" °"), tr("RKHD's gate: a step is matched to a corridor within it. Default 25°."));
  rkhd_corridor_sd_ = spin(0.1, 45, 1, 0.5, tr(" °"),
                           tr("RKHD: how far walkers stray from a corridor's axis (the corridor's weight). Default 2°."));
  rkhd_model_ = new QComboBox;
  rkhd_model_->addItem(tr("one filter (heading, compass model, gyro bias)"), QString::fromLatin1(to_string(RkhdModel::filter)));
  rkhd_model_->addItem(tr("rules (issue 8's)"), QString::fromLatin1(to_string(RkhdModel::rules)));
  rkhd_model_->setToolTip(tr("RKHD's model: one Kalman filter whose state holds the heading, the compass's error "
                             "model and the gyro's bias (the default), or the earlier rule-based RKHD."));
  rkhd_smoother_ = new QCheckBox(tr("smooth over the whole walk"));
  rkhd_smoother_->setToolTip(tr("The filter run forward and backward (Rauch–Tung–Striebel), with the corridors "
                                "assigned leg by leg: a corridor seen after a turn corrects the steps before it. "
                                "Off: real time, each step from the steps before it only, as on a phone. Default on."));
  form->addRow(tr("RKHD model"), rkhd_model_);
  form->addRow(tr("RKHD smoother"), rkhd_smoother_);
  form->addRow(tr("RKHD"), rkhd_gyro_);
  form->addRow(tr("RKHD gate"), rkhd_gate_);
  form->addRow(tr("RKHD corridor sd"), rkhd_corridor_sd_);
  rkhd_gyro_bias_sd_ = spin(0, 10, 2, 0.1, tr(" °/s"),
                            tr("RKHD's filter estimates the z-gyro's bias as a state: its prior sd. 0: no bias state. "
                               "Default 0.5 °/s."));
  form->addRow(tr("RKHD gyro bias sd"), rkhd_gyro_bias_sd_);
  rkhd_pause_after_ = spin(0.1, 60, 1, 0.5, tr(" s"),
                           tr("RKHD's filter: a step interval longer than this is a pause (the walker stood, the phone "
                              "may have turned in the hand). Default 3 s."));
  rkhd_pause_sd_ = spin(0, 30, 1, 0.5, tr(" °/√s"),
                        tr("RKHD's filter: the heading's sd added per square-root second of a pause beyond the "
                           "interval above (0: a pause changes nothing). Default 3 °/√s."));
  form->addRow(tr("RKHD pause after"), rkhd_pause_after_);
  form->addRow(tr("RKHD pause sd"), rkhd_pause_sd_);
  mpf_enabled_ = new QCheckBox(tr("run where the plan has walls"));
  mpf_enabled_->setToolTip(tr("MPF (Headway's map-matched particle filter): particles walk the steps and die at the "
                              "plan's walls (outlines). Default on."));
  mpf_particles_ = int_spin(10, 100000, tr("MPF: how many walker hypotheses. Default 1000; the cost grows with it."));
  mpf_particles_->setSingleStep(100);
  const auto add_mpf_heading_sources = [](QComboBox* c) {  // every method but MPF itself
    for (Method m : kMethods) {
      if (m != Method::mpf) c->addItem(method_label(m), QString::fromLatin1(to_string(m)));
    }
  };
  mpf_heading_ = new QComboBox;
  mpf_heading_->setToolTip(tr("MPF: the method whose heading the particles walk. Default RKHD."));
  add_mpf_heading_sources(mpf_heading_);
  mpf_seed_ = int_spin(0, 2147483647, tr("MPF: the random seed; the same seed, the same run. Default 1."));
  mpf_offset_sd_ = spin(0, 45, 1, 0.5, tr(" °"), tr("MPF: prior sd of a particle's heading offset. Default 5°."));
  mpf_drift_sd_ = spin(0, 10, 2, 0.05, tr(" °"), tr("MPF: random walk of the heading offset per step. Default 0.5°."));
  mpf_scale_sd_ = spin(0, 1, 3, 0.01, QString(), tr("MPF: prior sd of the step-length scale, what the step-length model "
                                                    "gets wrong for one walker, which the walls may adjust. Default 0.01."));
  mpf_scale_mean_ = spin(0.3, 2, 3, 0.01, QString(), tr("MPF: centre of the step-length scale's prior, a factor on the "
                                                        "steps' length. Default 1."));
  mpf_alternative_ = new QComboBox;
  mpf_alternative_->setToolTip(tr("MPF: the heading a share of the particles walk instead, for where the MPF heading's "
                                  "correction is wrong; the walls choose. Default OHD, the raw compass."));
  mpf_alternative_->addItem(tr("none"), QStringLiteral("none"));
  add_mpf_heading_sources(mpf_alternative_);
  mpf_alternative_share_ = spin(0, 1, 2, 0.05, QString(), tr("MPF: the share of the particles that walk the alternative heading. "
                                                             "Default 0.1."));
  mpf_track_ = new QComboBox;
  mpf_track_->setToolTip(tr("MPF: the track it reports. Mean (default): each step's posterior mean given the whole walk; "
                            "lineage: one surviving particle's path; filtered: the real-time estimate."));
  mpf_track_->addItem(tr("mean (smoothed)"), QStringLiteral("mean"));
  mpf_track_->addItem(tr("one lineage"), QStringLiteral("lineage"));
  mpf_track_->addItem(tr("filtered (real time)"), QStringLiteral("filtered"));
  form->addRow(tr("MPF"), mpf_enabled_);
  form->addRow(tr("MPF particles"), mpf_particles_);
  form->addRow(tr("MPF heading"), mpf_heading_);
  form->addRow(tr("MPF seed"), mpf_seed_);
  form->addRow(tr("MPF offset sd"), mpf_offset_sd_);
  form->addRow(tr("MPF drift sd"), mpf_drift_sd_);
  form->addRow(tr("MPF scale sd"), mpf_scale_sd_);
  form->addRow(tr("MPF scale centre"), mpf_scale_mean_);
  form->addRow(tr("MPF alternative heading"), mpf_alternative_);
  form->addRow(tr("MPF alternative share"), mpf_alternative_share_);
  form->addRow(tr("MPF track"), mpf_track_);
  auto* profile = new QPushButton(tr("Load a walker profile…"));
  profile->setToolTip(tr("A profile from `headway-cli calibrate`: the walker's K and heading offset."));
  auto* reset = new QPushButton(tr("Reset to the paper's defaults"));
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(profile);
  layout->addWidget(reset);
  connect(profile, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Load a walker profile"), QString(), tr("Walker profiles (*.json)"));
    if (path.isEmpty()) return;
    try {
      apply_walker_profile(path.toStdString());
    } catch (const std::exception& e) {
      QMessageBox::warning(this, tr("Not a walker profile"), QString::fromStdString(e.what()));
    }
  });
  layout->addStretch();
  set_options({}, {}, {}, {}, std::nullopt);

  for (QDoubleSpinBox* s : {step_k_, min_stride_, stride_ramp_, min_stride_period_, declination_, fusion_weight_, turn_threshold_, gate_, p0_, q_, r_, rkhd_gate_,
                            rkhd_corridor_sd_, rkhd_gyro_bias_sd_, rkhd_pause_after_, rkhd_pause_sd_, mpf_offset_sd_, mpf_drift_sd_, mpf_scale_sd_, mpf_scale_mean_, mpf_alternative_share_}) {
    connect(s, &QDoubleSpinBox::valueChanged, this, &ParameterPanel::emit_edited);
  }
  for (QSpinBox* s : {train_steps_, mpf_particles_, mpf_seed_}) connect(s, &QSpinBox::valueChanged, this, &ParameterPanel::emit_edited);
  for (QCheckBox* c : {rkhd_gyro_, rkhd_smoother_, mpf_enabled_}) connect(c, &QCheckBox::toggled, this, &ParameterPanel::emit_edited);
  for (QComboBox* c : {heading_source_, step_length_model_, rkhd_model_, mpf_heading_, mpf_track_, mpf_alternative_}) {
    connect(c, &QComboBox::currentIndexChanged, this, &ParameterPanel::emit_edited);
  }
  connect(directions_, &QLineEdit::editingFinished, this, &ParameterPanel::emit_edited);
  connect(reset, &QPushButton::clicked, this, [this] {
    set_options({}, {}, {}, {}, std::nullopt);
    Q_EMIT optionsEdited();
  });
}

void ParameterPanel::apply_walker_profile(const std::string& path) {
  const WalkerProfile p = read_profile(path);
  filling_ = true;
  step_length_model_->setCurrentIndex(step_length_model_->findData(QString::fromLatin1(to_string(p.step_length_model))));
  step_k_->setValue(p.step_k);
  // Replace the previous profile's offset, keep the rest of the declination.
  declination_->setValue(declination_->value() - profile_offset_deg_ + p.heading_offset_deg);
  profile_offset_deg_ = p.heading_offset_deg;
  filling_ = false;
  Q_EMIT optionsEdited();
}

void ParameterPanel::emit_edited() {
  if (!filling_) Q_EMIT optionsEdited();
}

void ParameterPanel::set_options(const PdrOptions& pdr, const HeadingMethodOptions& m, const RobustHeadingOptions& rk,
                                 const MpfOptions& mpf, const std::optional<std::vector<double>>& typed, bool from_walk) {
  filling_ = true;
  heading_source_->setCurrentIndex(
      pdr.heading_source ? heading_source_->findData(QString::fromLatin1(to_string(*pdr.heading_source))) : 0);
  step_length_model_->setCurrentIndex(step_length_model_->findData(QString::fromLatin1(to_string(pdr.step_length_model))));
  step_k_->setValue(pdr.step_k);
  min_stride_->setValue(pdr.min_stride_amplitude_ratio);
  stride_ramp_->setValue(pdr.stride_ramp);
  min_stride_period_->setValue(pdr.min_stride_period_ratio);
  declination_->setValue(pdr.declination_deg);
  fusion_weight_->setValue(pdr.fusion_weight);
  QStringList d;
  if (typed) {
    for (double v : *typed) d << QString::number(v);
  }
  directions_->setText(from_walk && !typed ? QStringLiteral("walk") : d.join(QStringLiteral(", ")));
  turn_threshold_->setValue(m.turn_threshold_deg);
  train_steps_->setValue(static_cast<int>(m.train_steps));
  gate_->setValue(m.gate_deg);
  p0_->setValue(m.kf_p0);
  q_->setValue(m.kf_q);
  r_->setValue(m.kf_r);
  rkhd_model_->setCurrentIndex(rkhd_model_->findData(QString::fromLatin1(to_string(rk.model))));
  rkhd_smoother_->setChecked(rk.smoother);
  rkhd_gyro_->setChecked(rk.gyro_propagation);
  rkhd_gate_->setValue(rk.gate_deg);
  rkhd_corridor_sd_->setValue(rk.corridor_sd_deg);
  rkhd_gyro_bias_sd_->setValue(rk.gyro_bias_prior_sd_dps);
  rkhd_pause_after_->setValue(rk.pause_after_s);
  rkhd_pause_sd_->setValue(rk.pause_sd_deg);
  mpf_enabled_->setChecked(mpf.enabled);
  mpf_particles_->setValue(static_cast<int>(mpf.filter.particle_count));
  mpf_heading_->setCurrentIndex(std::max(0, mpf_heading_->findData(QString::fromLatin1(to_string(mpf.heading_source)))));
  mpf_seed_->setValue(static_cast<int>(std::min<std::uint64_t>(mpf.filter.seed, 2147483647u)));
  mpf_offset_sd_->setValue(mpf.filter.heading_offset_sd_deg);
  mpf_drift_sd_->setValue(mpf.filter.heading_drift_sd_deg);
  mpf_scale_sd_->setValue(mpf.filter.length_scale_sd);
  mpf_scale_mean_->setValue(mpf.filter.length_scale_mean);
  mpf_track_->setCurrentIndex(std::max(0, mpf_track_->findData(QString::fromLatin1(track_name(mpf.filter)))));
  mpf_alternative_->setCurrentIndex(std::max(0, mpf_alternative_->findData(QString::fromLatin1(alternative_name(mpf)))));
  mpf_alternative_share_->setValue(mpf.filter.alternative_share);
  for (QWidget* w : std::initializer_list<QWidget*>{mpf_particles_, mpf_heading_, mpf_seed_, mpf_offset_sd_, mpf_drift_sd_,
                                                     mpf_scale_sd_, mpf_scale_mean_, mpf_track_, mpf_alternative_,
                                                     mpf_alternative_share_}) {
    w->setEnabled(mpf.enabled);
  }
  filling_ = false;
}

MpfOptions ParameterPanel::mpf_options() const {
  MpfOptions o;
  o.enabled = mpf_enabled_->isChecked();
  o.heading_source = parse_method(mpf_heading_->currentData().toString().toStdString()).value_or(Method::rkhd);
  o.filter.particle_count = static_cast<std::size_t>(mpf_particles_->value());
  o.filter.seed = static_cast<std::uint64_t>(mpf_seed_->value());
  o.filter.heading_offset_sd_deg = mpf_offset_sd_->value();
  o.filter.heading_drift_sd_deg = mpf_drift_sd_->value();
  o.filter.length_scale_sd = mpf_scale_sd_->value();
  o.filter.length_scale_mean = mpf_scale_mean_->value();
  set_track(o.filter, mpf_track_->currentData().toString().toStdString());
  set_alternative(o, mpf_alternative_->currentData().toString().toStdString());
  o.filter.alternative_share = mpf_alternative_share_->value();
  return o;
}

RobustHeadingOptions ParameterPanel::robust_options() const {
  RobustHeadingOptions o;
  o.model = parse_rkhd_model(rkhd_model_->currentData().toString().toStdString()).value_or(RkhdModel::filter);
  o.smoother = rkhd_smoother_->isChecked();
  o.gyro_propagation = rkhd_gyro_->isChecked();
  o.gate_deg = rkhd_gate_->value();
  o.corridor_sd_deg = rkhd_corridor_sd_->value();
  o.gyro_bias_prior_sd_dps = rkhd_gyro_bias_sd_->value();
  o.pause_after_s = rkhd_pause_after_->value();
  o.pause_sd_deg = rkhd_pause_sd_->value();
  return o;
}

PdrOptions ParameterPanel::pdr_options() const {
  PdrOptions o;
  const QString src = heading_source_->currentData().toString();
  if (!src.isEmpty()) o.heading_source = parse_heading_source(src.toStdString());
  o.step_length_model = parse_step_length_model(step_length_model_->currentData().toString().toStdString())
                            .value_or(StepLengthModel::excursion);
  o.step_k = step_k_->value();
  o.min_stride_amplitude_ratio = min_stride_->value();
  o.stride_ramp = stride_ramp_->value();
  o.min_stride_period_ratio = min_stride_period_->value();
  o.declination_deg = declination_->value();
  o.fusion_weight = fusion_weight_->value();
  return o;
}

HeadingMethodOptions ParameterPanel::method_options() const {
  HeadingMethodOptions o;
  o.turn_threshold_deg = turn_threshold_->value();
  o.train_steps = static_cast<std::size_t>(train_steps_->value());
  o.gate_deg = gate_->value();
  o.kf_p0 = p0_->value();
  o.kf_q = q_->value();
  o.kf_r = r_->value();
  return o;
}

void ParameterPanel::propose_walk_axes(const std::vector<double>& d) {
  QStringList text;
  for (double v : d) text << QString::number(v, 'f', 1);
  directions_->setPlaceholderText(d.empty() ? tr("from the plan's corridors")
                                            : tr("proposed: the walk's own axes %1").arg(text.join(QStringLiteral(", "))));
  use_walk_axes_->setVisible(!d.empty());
}

bool ParameterPanel::directions_from_walk() const {
  return directions_->text().trimmed().compare(QStringLiteral("walk"), Qt::CaseInsensitive) == 0;
}

std::optional<std::vector<double>> ParameterPanel::typed_directions() const {
  const QString text = directions_->text().trimmed();
  if (text.isEmpty() || directions_from_walk()) {
    directions_->setStyleSheet(QString());
    return std::nullopt;
  }
  std::vector<double> d;
  for (const QString& part : text.split(QRegularExpression(QStringLiteral("[,;\\\\s]+")), Qt::SkipEmptyParts)) {
    bool ok = false;
    const double v = part.toDouble(&ok);
    if (!ok || v < 0.0 || v >= 360.0) {
      directions_->setStyleSheet(QStringLiteral("color: #b00020"));
      directions_->setToolTip(tr("'%1' is not a direction in [0, 360)").arg(part));
      return std::nullopt;
    }
    d.push_back(v);
  }
  directions_->setStyleSheet(QString());
  return d;
}

}  // namespace headway::widgets
