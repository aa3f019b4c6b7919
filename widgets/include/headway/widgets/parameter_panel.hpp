// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Every option of `headway-cli run`, with its unit and the paper's default, and a reset.
#include <QWidget>

#include "headway/pipeline/analysis.hpp"

class QCheckBox;
class QDoubleSpinBox;
class QSpinBox;
class QComboBox;
class QLineEdit;
class QPushButton;

namespace headway::widgets {

class ParameterPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ParameterPanel(QWidget* parent = nullptr);
  void set_options(const PdrOptions& pdr, const HeadingMethodOptions& methods, const RobustHeadingOptions& robust,
                   const MpfOptions& mpf, const std::optional<std::vector<double>>& typed_directions,
                   bool directions_from_walk = false);
  PdrOptions pdr_options() const;
  HeadingMethodOptions method_options() const;
  /// RKHD's options: the panel's (gyro, gate, corridor deviation), the rest at their defaults.
  RobustHeadingOptions robust_options() const;
  /// MPF's options: the panel's (on/off, particles, heading source, seed, heading offset and drift
  /// sd, step-length scale sd), the rest at their defaults.
  MpfOptions mpf_options() const;
  /// The directions typed without a plan; nullopt when the field is empty. Throws nothing:
  /// invalid text is shown in red and ignored.
  std::optional<std::vector<double>> typed_directions() const;
  /// "walk" typed as the directions: the walk's own dominant axes.
  bool directions_from_walk() const;
  QLineEdit* directions() const { return directions_; }
  /// Without a plan or directions: the walk's own axes shown in the Directions field (as its
  /// placeholder) and a button beside it that applies them ("walk") in one click. Empty: hidden.
  void propose_walk_axes(const std::vector<double>& directions_deg);
  QPushButton* use_walk_axes() const { return use_walk_axes_; }

  // The editors, for tests and teaching.
  QDoubleSpinBox* turn_threshold() const { return turn_threshold_; }
  QDoubleSpinBox* step_k() const { return step_k_; }
  QComboBox* step_length_model() const { return step_length_model_; }
  QDoubleSpinBox* min_stride() const { return min_stride_; }
  QDoubleSpinBox* stride_ramp() const { return stride_ramp_; }
  QDoubleSpinBox* min_stride_period() const { return min_stride_period_; }
  QDoubleSpinBox* gate() const { return gate_; }
  QCheckBox* rkhd_gyro() const { return rkhd_gyro_; }
  QComboBox* rkhd_model() const { return rkhd_model_; }
  QCheckBox* rkhd_smoother() const { return rkhd_smoother_; }
  QDoubleSpinBox* rkhd_gyro_bias_sd() const { return rkhd_gyro_bias_sd_; }
  QDoubleSpinBox* rkhd_pause_after() const { return rkhd_pause_after_; }
  QDoubleSpinBox* rkhd_pause_sd() const { return rkhd_pause_sd_; }
  QCheckBox* mpf_enabled() const { return mpf_enabled_; }
  QSpinBox* mpf_particles() const { return mpf_particles_; }
  QComboBox* mpf_heading() const { return mpf_heading_; }
  QSpinBox* mpf_seed() const { return mpf_seed_; }
  QDoubleSpinBox* mpf_offset_sd() const { return mpf_offset_sd_; }
  QDoubleSpinBox* mpf_drift_sd() const { return mpf_drift_sd_; }
  QDoubleSpinBox* mpf_scale_sd() const { return mpf_scale_sd_; }
  QDoubleSpinBox* mpf_scale_mean() const { return mpf_scale_mean_; }
  QComboBox* mpf_track() const { return mpf_track_; }
  QComboBox* mpf_alternative() const { return mpf_alternative_; }
  QDoubleSpinBox* mpf_alternative_share() const { return mpf_alternative_share_; }
  /// A walker profile (from `headway-cli calibrate`): its K, and its heading offset added to the
  /// declination; emits optionsEdited. Throws InputError for a bad file.
  void apply_walker_profile(const std::string& path);

 Q_SIGNALS:
  void optionsEdited();  ///< the user changed a value (not emitted by set_options)

 private:
  void emit_edited();
  double profile_offset_deg_ = 0.0;  ///< the offset of the profile last applied
  bool filling_ = false;
  QDoubleSpinBox *step_k_, *min_stride_, *stride_ramp_, *min_stride_period_, *declination_, *fusion_weight_, *turn_threshold_, *gate_, *p0_, *q_, *r_;
  QSpinBox* train_steps_;
  QCheckBox *rkhd_gyro_, *rkhd_smoother_;
  QDoubleSpinBox *rkhd_gate_, *rkhd_corridor_sd_, *rkhd_gyro_bias_sd_, *rkhd_pause_after_, *rkhd_pause_sd_;
  QCheckBox* mpf_enabled_;
  QSpinBox *mpf_particles_, *mpf_seed_;
  QComboBox *mpf_heading_, *mpf_track_, *mpf_alternative_;
  QDoubleSpinBox *mpf_offset_sd_, *mpf_drift_sd_, *mpf_scale_sd_, *mpf_scale_mean_, *mpf_alternative_share_;
  QComboBox *heading_source_, *step_length_model_, *rkhd_model_;
  QLineEdit* directions_;
  QPushButton* use_walk_axes_;
};

}  // namespace headway::widgets
