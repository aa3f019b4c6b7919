// SPDX-License-Identifier: GPL-3.0-or-later
#include "headway/widgets/parameter_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>
#include <QVBoxLayout>
#include <climits>
#include <cmath>

#include "headway/metrics/walker_calibration.hpp"

namespace headway::widgets {
namespace {
QString qs(std::string_view s) { return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size())); }

// A unit as the panel shows it: degrees as °, powers as superscripts.
QString unit_suffix(std::string_view unit) {
  if (unit.empty()) return {};
  QString u = qs(unit);
  u.replace(QStringLiteral("deg^2"), QStringLiteral("deg²")).replace(QStringLiteral("^2"), QStringLiteral("²"));
  u.replace(QStringLiteral("^(1/2)"), QStringLiteral("^½")).replace(QStringLiteral("^(1/4)"), QStringLiteral("^¼"));
  if (u == QStringLiteral("deg")) return QStringLiteral(" °");
  u.replace(QStringLiteral("deg/"), QStringLiteral("°/"));
  return QLatin1Char(' ') + u;
}

QString tooltip(const ParameterRow& row) {
  return qs(row.help) + QStringLiteral("\n\n%1 (project and summary.json: %2)\n%3; default %4")
                            .arg(QStringLiteral("--") + QString::fromStdString(flag_name(row)), qs(row.key),
                                 QString::fromStdString(range_text(row)), QString::fromStdString(default_text(row)));
}

QDoubleSpinBox* number_editor(const ParameterRow& row) {
  auto* s = new QDoubleSpinBox;
  const double step = std::pow(10.0, -row.decimals);
  s->setDecimals(row.decimals);
  s->setRange(row.min + (row.min_open ? step : 0.0), row.max - (row.max_open ? step : 0.0));
  // One arrow click moves by the power of ten under a tenth of the default (0.38: 0.01; 1000: 100).
  const double def = std::abs(std::get<double>(row.get(Parameters{})));
  s->setSingleStep(std::max(step, def > 0.0 ? std::pow(10.0, std::floor(std::log10(def / 10.0))) : 10.0 * step));
  s->setSuffix(unit_suffix(row.unit));
  s->setKeyboardTracking(false);
  return s;
}

QSpinBox* integer_editor(const ParameterRow& row) {
  auto* s = new QSpinBox;
  s->setRange(static_cast<int>(std::max(row.min, static_cast<double>(INT_MIN))),
              static_cast<int>(std::min(row.max, static_cast<double>(INT_MAX))));
  s->setSuffix(unit_suffix(row.unit));
  s->setKeyboardTracking(false);
  return s;
}

QComboBox* choice_editor(const ParameterRow& row) {
  auto* c = new QComboBox;
  if (row.optional) c->addItem(QStringLiteral("auto"), QString());
  for (std::string_view name : row.choices) c->addItem(qs(name), qs(name));
  return c;
}
}  // namespace

ParameterPanel::ParameterPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  show_advanced_ = new QCheckBox(tr("Show the advanced parameters"));
  show_advanced_->setToolTip(tr("Every option of `headway-cli run --help-all`; the others are the ones most often tuned."));
  layout->addWidget(show_advanced_);
  QFormLayout* form = nullptr;
  std::string_view group;
  for (const ParameterRow& row : parameter_table()) {
    if (row.group != group) {
      group = row.group;
      auto* title = new QLabel(QStringLiteral("<b>%1</b>").arg(qs(group).toHtmlEscaped()));
      layout->addWidget(title);
      form = new QFormLayout;
      layout->addLayout(form);
      if (row.group == kGroupPaper) form->addRow(tr("Directions"), directions_row());
    }
    QWidget* e = make_editor(row);
    auto* label = new QLabel(qs(row.label));
    label->setToolTip(e->toolTip());
    form->addRow(label, e);
    rows_.push_back({&row, e, label});
  }
  layout->addWidget(buttons());
  layout->addStretch();
  set_parameters({}, std::nullopt);
  connect(show_advanced_, &QCheckBox::toggled, this, &ParameterPanel::update_visibility);
}

QWidget* ParameterPanel::make_editor(const ParameterRow& row) {
  QWidget* e = nullptr;
  if (row.kind == ParameterKind::toggle) {
    auto* c = new QCheckBox;
    connect(c, &QCheckBox::toggled, this, &ParameterPanel::emit_edited);
    e = c;
  } else if (row.kind == ParameterKind::choice) {
    auto* c = choice_editor(row);
    connect(c, &QComboBox::currentIndexChanged, this, &ParameterPanel::emit_edited);
    e = c;
  } else if (row.optional) {
    auto* l = new QLineEdit;
    l->setPlaceholderText(tr("auto"));
    connect(l, &QLineEdit::editingFinished, this, &ParameterPanel::emit_edited);
    e = l;
  } else if (row.kind == ParameterKind::integer) {
    auto* s = integer_editor(row);
    connect(s, &QSpinBox::valueChanged, this, &ParameterPanel::emit_edited);
    e = s;
  } else {
    auto* s = number_editor(row);
    connect(s, &QDoubleSpinBox::valueChanged, this, &ParameterPanel::emit_edited);
    e = s;
  }
  e->setToolTip(tooltip(row));
  e->setObjectName(qs(row.key));
  return e;
}

QWidget* ParameterPanel::directions_row() {
  directions_ = new QLineEdit;
  directions_->setPlaceholderText(tr("from the plan's corridors"));
  directions_->setToolTip(tr("Corridor directions in degrees, e.g. 125, 90, 0, 270; used instead of the plan's. "
                             "Or \"walk\": the dominant axes of the walk itself (no plan needed)."));
  use_walk_axes_ = new QPushButton(tr("Use the walk's axes"));
  use_walk_axes_->setToolTip(tr("No plan and no directions: take the dominant axes of the walk itself (\"walk\")."));
  use_walk_axes_->setVisible(false);
  connect(use_walk_axes_, &QPushButton::clicked, this, [this] {
    directions_->setText(QStringLiteral("walk"));
    emit_edited();
  });
  connect(directions_, &QLineEdit::editingFinished, this, &ParameterPanel::emit_edited);
  auto* row = new QWidget;
  auto* layout = new QHBoxLayout(row);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(directions_, 1);
  layout->addWidget(use_walk_axes_);
  return row;
}

QWidget* ParameterPanel::buttons() {
  auto* box = new QWidget;
  auto* layout = new QVBoxLayout(box);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* profile = new QPushButton(tr("Load a walker profile…"));
  profile->setToolTip(tr("A profile from `headway-cli calibrate`: the walker's K and heading offset."));
  auto* reset = new QPushButton(tr("Reset to the defaults"));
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
  connect(reset, &QPushButton::clicked, this, [this] {
    set_parameters({}, std::nullopt);
    Q_EMIT optionsEdited();
  });
  return box;
}

QWidget* ParameterPanel::editor(std::string_view key) const {
  for (const Row& r : rows_) {
    if (r.row->key == key) return r.editor;
  }
  return nullptr;
}

void ParameterPanel::show_value(const Row& r, const ParameterValue& v) {
  if (auto* check = qobject_cast<QCheckBox*>(r.editor)) {
    check->setChecked(std::get<bool>(v));
  } else if (auto* combo = qobject_cast<QComboBox*>(r.editor)) {
    const QString name = std::holds_alternative<std::string>(v) ? QString::fromStdString(std::get<std::string>(v)) : QString();
    combo->setCurrentIndex(std::max(0, combo->findData(name)));
  } else if (auto* line = qobject_cast<QLineEdit*>(r.editor)) {
    line->setText(std::holds_alternative<double>(v) ? QString::number(std::get<double>(v), 'g', 17) : QString());
  } else if (auto* whole = qobject_cast<QSpinBox*>(r.editor)) {
    whole->setValue(static_cast<int>(std::get<double>(v)));
  } else if (auto* real = qobject_cast<QDoubleSpinBox*>(r.editor)) {
    real->setValue(std::get<double>(v));
  }
}

ParameterValue ParameterPanel::value_of(const Row& r) const {
  const ParameterValue shown = r.row->get(shown_);
  if (auto* check = qobject_cast<QCheckBox*>(r.editor)) return check->isChecked();
  if (auto* combo = qobject_cast<QComboBox*>(r.editor)) {
    const QString name = combo->currentData().toString();
    return name.isEmpty() ? ParameterValue() : ParameterValue(name.toStdString());
  }
  if (auto* l = qobject_cast<QLineEdit*>(r.editor)) {
    if (l->text().trimmed().isEmpty()) return {};
    try {
      return parse_parameter(*r.row, l->text().trimmed().toStdString());
    } catch (const ParameterError&) {
      return shown;  // shown in red by emit_edited; the value last set is kept
    }
  }
  if (auto* whole = qobject_cast<QSpinBox*>(r.editor)) {
    // A value beyond what the box can show (a seed over 2^31) is kept while the box is not edited.
    const double v = std::get<double>(shown);
    return whole->value() == static_cast<int>(std::clamp(v, static_cast<double>(whole->minimum()), static_cast<double>(whole->maximum())))
               ? shown
               : ParameterValue(static_cast<double>(whole->value()));
  }
  const auto* s = qobject_cast<QDoubleSpinBox*>(r.editor);
  // The box rounds to its decimals: the exact value set stays until the user changes it.
  const double v = std::get<double>(shown);
  const double rounded = std::clamp(QString::number(v, 'f', s->decimals()).toDouble(), s->minimum(), s->maximum());
  return s->value() == rounded ? shown : ParameterValue(s->value());
}

void ParameterPanel::set_parameters(const Parameters& p, const std::optional<std::vector<double>>& typed, bool from_walk) {
  filling_ = true;
  shown_ = p;
  for (const Row& r : rows_) show_value(r, r.row->get(p));
  QStringList d;
  if (typed) {
    for (double v : *typed) d << QString::number(v);
  }
  directions_->setText(from_walk && !typed ? QStringLiteral("walk") : d.join(QStringLiteral(", ")));
  update_visibility();
  filling_ = false;
}

Parameters ParameterPanel::parameters() const {
  Parameters p = shown_;
  for (const Row& r : rows_) r.row->set(p, value_of(r));
  return p;
}

void ParameterPanel::update_visibility() {
  const bool mpf_on = qobject_cast<QCheckBox*>(editor("mpf.enabled"))->isChecked();
  for (const Row& r : rows_) {
    const bool visible = !r.row->advanced || show_advanced_->isChecked();
    r.editor->setVisible(visible);
    r.label->setVisible(visible);
    if (r.row->group == kGroupMpf && r.row->key != "mpf.enabled") r.editor->setEnabled(mpf_on);
  }
}

void ParameterPanel::apply_walker_profile(const std::string& path) {
  const WalkerProfile profile = read_profile(path);
  Parameters p = parameters();
  p.pdr.step_length_model = profile.step_length_model;
  p.pdr.step_k = profile.step_k;
  // Replace the previous profile's offset, keep the rest of the declination.
  p.pdr.declination_deg = p.pdr.declination_deg - profile_offset_deg_ + profile.heading_offset_deg;
  profile_offset_deg_ = profile.heading_offset_deg;
  set_parameters(p, typed_directions(), directions_from_walk());
  Q_EMIT optionsEdited();
}

void ParameterPanel::emit_edited() {
  if (filling_) return;
  for (const Row& r : rows_) {  // an optional number that does not parse is shown in red
    if (auto* l = qobject_cast<QLineEdit*>(r.editor)) {
      bool ok = l->text().trimmed().isEmpty();
      try {
        if (!ok) ok = (parse_parameter(*r.row, l->text().trimmed().toStdString()), true);
      } catch (const ParameterError&) {
      }
      l->setStyleSheet(ok ? QString() : QStringLiteral("color: #b00020"));
    }
  }
  update_visibility();
  Q_EMIT optionsEdited();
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
