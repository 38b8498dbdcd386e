// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/design_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>
#include <array>

#include "display_names.hpp"
#include "dualcrane/shaper.hpp"
#include "dualcrane/widgets/field_editor.hpp"
#include "dualcrane/widgets/parameter_panel.hpp"
#include "dualcrane/widgets/period_display.hpp"
#include "theme.hpp"
#include "widget_parts.hpp"

namespace dualcrane {

namespace {

constexpr std::array<PeriodModel, 3> kModels{PeriodModel::Linearized, PeriodModel::Formula16,
                                             PeriodModel::SinglePendulum};

std::vector<ShaperType> combo_types() {
  std::vector<ShaperType> v = all_shaper_types();
  v.push_back(ShaperType::Unshaped);
  // A sequence of impulses of one's own: from a file (e.g. one dualcrane design wrote) or
  // edited in the impulse table, starting from the shaper shown when it is chosen.
  v.push_back(ShaperType::Custom);
  return v;
}

FieldSpec damping_spec() {
  FieldSpec s;
  s.key = QStringLiteral("shaper.damping");
  s.label = QT_TRANSLATE_NOOP("dualcrane::DesignPanel", "Damping ratio");
  s.context = "dualcrane::DesignPanel";
  s.symbol = QStringLiteral("ζ");
  s.min = 0;
  s.max = kMaxShaperDamping;  // core's range (dualcrane/shaper.hpp)
  s.has_range = true;
  s.decimals = 3;
  s.description = QT_TRANSLATE_NOOP("dualcrane::DesignPanel",
                                    "Damping of the swing the shaper is designed for; 0 for "
                                    "ropes in air.");
  return s;
}

FieldSpec vtol_spec() {
  FieldSpec s;
  s.key = QStringLiteral("shaper.vtol");
  s.label = QT_TRANSLATE_NOOP("dualcrane::DesignPanel", "Tolerable vibration");
  s.context = "dualcrane::DesignPanel";
  s.symbol = QStringLiteral("Vtol");
  s.unit = QStringLiteral("%");
  s.min = 0;
  s.max = 1;
  s.min_exclusive = true;
  s.has_range = true;
  s.decimals = 1;
  s.display_scale = 100;
  s.description = QT_TRANSLATE_NOOP(
      "dualcrane::DesignPanel",
      "Residual vibration the EI family accepts at the design frequency, in exchange for a "
      "wider insensitive band (the paper uses 10 %).");
  return s;
}

}  // namespace

DesignPanel::DesignPanel(QWidget* parent) : CasePanel(parent) {
  QFormLayout* form = buildForm();  // first: Tab visits the fields in the order they are made
  combo_issue_ = message_label(this, theme::kError);

  periods_label_ = new QLabel(this);
  periods_ = new PeriodDisplay(this);
  differs_ = new QCheckBox(this);
  design_params_ = new ParameterPanel(QStringLiteral("design."), this);
  design_params_->setVisible(false);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(form);
  layout->addWidget(combo_issue_);
  layout->addWidget(periods_label_);
  layout->addWidget(periods_);
  layout->addWidget(differs_);
  layout->addWidget(design_params_);

  connectFields();
  setConfig(Config{});
  retranslate();
}

// The shaper's type, damping, Vtol and period model, one row each.
QFormLayout* DesignPanel::buildForm() {
  auto* form = new QFormLayout;
  form->setContentsMargins(0, 0, 0, 0);
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);

  type_ = named<QComboBox>(this, QStringLiteral("shaper.type"));
  for (ShaperType t : combo_types()) type_->addItem(QString(), static_cast<int>(t));
  type_label_ = new QLabel(this);
  type_label_->setBuddy(type_);
  form->addRow(type_label_, type_);

  damping_ = new FieldEditor(damping_spec(), this);
  vtol_ = new FieldEditor(vtol_spec(), this);
  form->addRow(damping_->label(), damping_);
  form->addRow(vtol_->label(), vtol_);

  model_ = named<QComboBox>(this, QStringLiteral("shaper.period_model"));
  for (PeriodModel m : kModels) model_->addItem(QString(), static_cast<int>(m));
  model_label_ = new QLabel(this);
  model_label_->setBuddy(model_);
  form->addRow(model_label_, model_);
  return form;
}

// Each field's edit into spec_ (a custom shaper starts from the impulses shown), then edited().
void DesignPanel::connectFields() {
  connect(type_, &QComboBox::currentIndexChanged, this, [this] {
    spec_.type = shaperType();
    if (spec_.type == ShaperType::Custom && spec_.times.empty() && spec_.amplitudes.empty()) {
      set_impulses(spec_, shown_);
    }
    updateEnabled();
    emit edited();
  });
  connect(model_, &QComboBox::currentIndexChanged, this, [this] {
    spec_.period_model = periodModel();
    periods_->setSelected(spec_.period_model);
    emit edited();
  });
  connect(damping_, &FieldEditor::edited, this, [this](const QString&, double v) {
    spec_.damping = v;
    emit edited();
  });
  connect(vtol_, &FieldEditor::edited, this, [this](const QString&, double v) {
    spec_.vtol = v;
    emit edited();
  });
  connect(differs_, &QCheckBox::toggled, this, [this](bool on) {
    if (on && !design_initialised_) {
      design_params_->setParams(plant_);
      design_initialised_ = true;
    }
    design_params_->setVisible(on);
    emit edited();
  });
  connect(design_params_, &ParameterPanel::edited, this, &DesignPanel::edited);
}

ShaperType DesignPanel::shaperType() const {
  return static_cast<ShaperType>(type_->currentData().toInt());
}

PeriodModel DesignPanel::periodModel() const {
  return static_cast<PeriodModel>(model_->currentData().toInt());
}

bool DesignPanel::designDiffers() const {
  return differs_->isChecked();
}

void DesignPanel::setShaperType(ShaperType t) {
  const int i = type_->findData(static_cast<int>(t));
  if (i >= 0) type_->setCurrentIndex(i);
}

void DesignPanel::setConfig(const Config& c) {
  const QSignalBlocker b1(type_), b2(model_), b3(differs_);
  spec_ = c.shaper;
  plant_ = c.crane;
  type_->setCurrentIndex(std::max(0, type_->findData(static_cast<int>(spec_.type))));
  model_->setCurrentIndex(std::max(0, model_->findData(static_cast<int>(spec_.period_model))));
  damping_->setValue(spec_.damping);
  vtol_->setValue(spec_.vtol);
  differs_->setChecked(c.design.has_value());
  design_initialised_ = c.design.has_value();
  design_params_->setParams(c.design ? *c.design : c.crane);
  design_params_->setVisible(c.design.has_value());
  periods_->setSelected(spec_.period_model);
  updateEnabled();
}

void DesignPanel::applyTo(Config& c) const {
  c.shaper = spec_;
  if (differs_->isChecked()) {
    c.design = design_params_->params();
  } else {
    c.design.reset();
  }
}

void DesignPanel::setPeriods(const Periods& plant, const std::optional<Periods>& design) {
  periods_->setPeriods(plant, design);
}

void DesignPanel::setCustomImpulses(const std::vector<double>& times,
                                    const std::vector<double>& amplitudes) {
  spec_.times = times;
  spec_.amplitudes = amplitudes;
  emit edited();
}

void DesignPanel::clearPeriods() {
  periods_->clear();
}

void DesignPanel::updateEnabled() {
  const ShaperType t = shaperType();
  damping_->setEnabled(shaper_uses_damping(t));
  vtol_->setEnabled(shaper_uses_vtol(t));
  model_->setEnabled(t != ShaperType::Unshaped);
}

void DesignPanel::clearIssues() {
  damping_->setIssue({});
  vtol_->setIssue({});
  combo_issue_->clear();
  combo_issue_->setVisible(false);
  design_params_->clearIssues();
}

bool DesignPanel::showIssue(const QString& field, const QString& message) {
  if (field == damping_->key()) {
    damping_->setIssue(message);
    return true;
  }
  if (field == vtol_->key()) {
    vtol_->setIssue(message);
    return true;
  }
  if (field == QLatin1String("shaper.type") || field == QLatin1String("shaper.period_model") ||
      field == QLatin1String("shaper.period")) {
    combo_issue_->setText(QStringLiteral("⚠ ") + message);
    combo_issue_->setVisible(true);
    return true;
  }
  return design_params_->showIssue(field, message);
}

void DesignPanel::retranslate() {
  type_label_->setText(tr("&Shaper"));
  model_label_->setText(tr("&Period model"));
  periods_label_->setText(tr("Oscillation period (plant):"));
  const auto types = combo_types();
  for (int i = 0; i < type_->count(); ++i) {
    const ShaperType t = types[static_cast<std::size_t>(i)];
    type_->setItemText(i, shaper_display_name(t));
    type_->setItemData(i, shaper_tooltip(t), Qt::ToolTipRole);
  }
  for (int i = 0; i < model_->count(); ++i) {
    model_->setItemText(i, period_model_display_name(kModels[static_cast<std::size_t>(i)]));
  }
  type_->setToolTip(tr("Input shaper applied to both trolleys' reference trajectory."));
  model_->setToolTip(tr("Which period the shaper is designed for."));
  differs_->setText(tr("&Design for nominal values that differ from the plant"));
  differs_->setToolTip(
      tr("Design the shaper for these crane values while simulating the plant above, to see "
         "how robust the shaper is to parameter errors (the paper's Table 2)."));
}

}  // namespace dualcrane
