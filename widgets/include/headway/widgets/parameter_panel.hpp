// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Every parameter of an analysis, a row each, made from the parameter table (core's
// parameter_table.hpp): grouped as the table groups them, the advanced ones folded, each with its
// unit, range and default in its tooltip; the corridor directions; a walker profile; a reset.
#include <QWidget>
#include <map>
#include <string>
#include <string_view>

#include "headway/pipeline/parameter_table.hpp"

class QCheckBox;
class QLineEdit;
class QPushButton;

namespace headway::widgets {

class ParameterPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ParameterPanel(QWidget* parent = nullptr);
  /// Shows `p` and the directions (not emitting optionsEdited).
  void set_parameters(const Parameters& p, const std::optional<std::vector<double>>& typed_directions,
                      bool directions_from_walk = false);
  /// The parameters as the rows show them (a row whose text is not a valid value keeps the value
  /// last set).
  Parameters parameters() const;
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
  /// The editor of a parameter by its key ("mpf.particles"): a QDoubleSpinBox (number), QSpinBox
  /// (integer), QComboBox (choice; item data the choice's name, "" for auto), QCheckBox (toggle) or
  /// QLineEdit (an optional number: empty for auto). nullptr for an unknown key.
  QWidget* editor(std::string_view key) const;
  template <class W>
  W* editor(std::string_view key) const {
    return qobject_cast<W*>(editor(key));
  }
  /// Shows the advanced rows (folded by default).
  QCheckBox* show_advanced() const { return show_advanced_; }
  /// A walker profile (from `headway-cli calibrate`): its K, and its heading offset added to the
  /// declination; emits optionsEdited. Throws InputError for a bad file.
  void apply_walker_profile(const std::string& path);

 Q_SIGNALS:
  void optionsEdited();  ///< the user changed a value (not emitted by set_parameters)

 private:
  struct Row {
    const ParameterRow* row = nullptr;
    QWidget* editor = nullptr;
    QWidget* label = nullptr;
  };
  QWidget* make_editor(const ParameterRow& row);
  void show_value(const Row& r, const ParameterValue& v);
  ParameterValue value_of(const Row& r) const;
  void update_visibility();
  void emit_edited();
  QWidget* directions_row();
  QWidget* buttons();

  std::vector<Row> rows_;
  Parameters shown_;                 ///< the values last set (a row with invalid text keeps its own)
  double profile_offset_deg_ = 0.0;  ///< the offset of the profile last applied
  bool filling_ = false;
  QLineEdit* directions_ = nullptr;
  QPushButton* use_walk_axes_ = nullptr;
  QCheckBox* show_advanced_ = nullptr;
};

}  // namespace headway::widgets
