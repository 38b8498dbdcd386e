// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/move_panel.hpp"

#include <QComboBox>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <array>

#include "display_names.hpp"
#include "dualcrane/widgets/field_editor.hpp"
#include "dualcrane/widgets/hoist_group.hpp"
#include "theme.hpp"
#include "widget_parts.hpp"

namespace dualcrane {

namespace {

constexpr std::array<MoveProfile, 3> kProfiles{MoveProfile::Exponential, MoveProfile::Trapezoid,
                                               MoveProfile::SCurve};

struct MoveField {
  const char* key;
  const char* label;
  const char* symbol;
  const char* unit;
  int decimals;
  const char* description;
};

// Limits on these live in the trajectory generators; the editors show their verdict.
constexpr std::array<MoveField, 8> kFields{{
    {"move.alpha", QT_TRANSLATE_NOOP("dualcrane::MovePanel", "Travel"), "α", "m", 2,
     QT_TRANSLATE_NOOP("dualcrane::MovePanel", "End position of x(t) = α(1 − e^(−βt²)).")},
    {"move.beta", QT_TRANSLATE_NOOP("dualcrane::MovePanel", "Rate"), "β", "1/s²", 3,
     QT_TRANSLATE_NOOP("dualcrane::MovePanel", "How quickly x(t) = α(1 − e^(−βt²)) rises.")},
    {"move.distance", QT_TRANSLATE_NOOP("dualcrane::MovePanel", "Distance"), "s", "m", 2,
     QT_TRANSLATE_NOOP("dualcrane::MovePanel", "Travel of both trolleys.")},
    {"move.max_velocity", QT_TRANSLATE_NOOP("dualcrane::MovePanel", "Max velocity"), "v", "m/s", 2,
     QT_TRANSLATE_NOOP("dualcrane::MovePanel", "Cruise speed; a short move may not reach it.")},
    {"move.max_acceleration", QT_TRANSLATE_NOOP("dualcrane::MovePanel", "Max acceleration"), "a",
     "m/s²", 2, QT_TRANSLATE_NOOP("dualcrane::MovePanel", "Acceleration and deceleration limit.")},
    {"move.max_jerk", QT_TRANSLATE_NOOP("dualcrane::MovePanel", "Max jerk"), "j", "m/s³", 2,
     QT_TRANSLATE_NOOP("dualcrane::MovePanel", "Rate of change of acceleration (S-curve).")},
    {"simulation.duration", QT_TRANSLATE_NOOP("dualcrane::MovePanel", "Simulated time"), "", "s", 1,
     QT_TRANSLATE_NOOP("dualcrane::MovePanel",
                       "Length of the simulation; long enough to see the residual swing.")},
    {"simulation.output_step", QT_TRANSLATE_NOOP("dualcrane::MovePanel", "Output step"), "", "s", 3,
     QT_TRANSLATE_NOOP("dualcrane::MovePanel",
                       "Spacing of the plotted samples (the integrator picks its own steps).")},
}};

bool used_by(MoveProfile p, const QString& key) {
  if (key.startsWith(QLatin1String("simulation."))) return true;
  if (key == QLatin1String("move.alpha") || key == QLatin1String("move.beta")) {
    return p == MoveProfile::Exponential;
  }
  if (key == QLatin1String("move.max_jerk")) return p == MoveProfile::SCurve;
  return p != MoveProfile::Exponential;
}

}  // namespace

MovePanel::MovePanel(QWidget* parent) : CasePanel(parent) {
  form_ = new QFormLayout(this);
  form_->setContentsMargins(0, 0, 0, 0);
  form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);

  profile_ = named<QComboBox>(this, QStringLiteral("move.profile"));
  for (MoveProfile p : kProfiles) profile_->addItem(QString(), static_cast<int>(p));
  profile_label_ = new QLabel(this);
  profile_label_->setBuddy(profile_);
  form_->addRow(profile_label_, profile_);
  formula_ = new QLabel(this);
  formula_->setEnabled(false);
  formula_->setWordWrap(true);
  form_->addRow(formula_);
  profile_issue_ = new QLabel(this);
  profile_issue_->setWordWrap(true);
  QPalette ep = profile_issue_->palette();
  ep.setColor(QPalette::WindowText, theme::kError);
  profile_issue_->setPalette(ep);
  form_->addRow(profile_issue_);
  form_->setRowVisible(profile_issue_, false);

  for (const MoveField& f : kFields) {
    FieldSpec s;
    s.key = QString::fromLatin1(f.key);
    s.label = f.label;
    s.context = "dualcrane::MovePanel";
    s.symbol = QString::fromUtf8(f.symbol);
    s.unit = QString::fromUtf8(f.unit);
    s.decimals = f.decimals;
    s.description = f.description;
    auto* e = new FieldEditor(s, this);
    connect(e, &FieldEditor::edited, this, [this](const QString& key, double v) {
      if (double* slot = slotFor(key)) *slot = v;
      emit edited();
    });
    form_->addRow(e->label(), e);
    editors_.append(e);
  }

  hoist_ = new HoistGroup(this);
  form_->addRow(hoist_);
  connect(hoist_, &HoistGroup::edited, this, &MovePanel::edited);

  connect(profile_, &QComboBox::currentIndexChanged, this, [this] {
    move_.profile = profile();
    updateRows();
    emit edited();
  });
  setConfig(Config{});
  retranslate();
}

double* MovePanel::slotFor(const QString& key) {
  if (key == QLatin1String("move.alpha")) return &move_.alpha;
  if (key == QLatin1String("move.beta")) return &move_.beta;
  if (key == QLatin1String("move.distance")) return &move_.distance;
  if (key == QLatin1String("move.max_velocity")) return &move_.max_velocity;
  if (key == QLatin1String("move.max_acceleration")) return &move_.max_acceleration;
  if (key == QLatin1String("move.max_jerk")) return &move_.max_jerk;
  if (key == QLatin1String("simulation.duration")) return &sim_.duration;
  if (key == QLatin1String("simulation.output_step")) return &sim_.output_step;
  return nullptr;
}

MoveProfile MovePanel::profile() const {
  return static_cast<MoveProfile>(profile_->currentData().toInt());
}

FieldEditor* MovePanel::editor(const QString& dotted_key) const {
  for (FieldEditor* e : editors_) {
    if (e->key() == dotted_key) return e;
  }
  return hoist_->editor(dotted_key);
}

void MovePanel::setConfig(const Config& c) {
  move_ = c.move;
  sim_ = c.simulation;
  {
    const QSignalBlocker block(profile_);
    profile_->setCurrentIndex(std::max(0, profile_->findData(static_cast<int>(move_.profile))));
  }
  for (FieldEditor* e : editors_) {
    if (double* slot = slotFor(e->key())) e->setValue(*slot);
  }
  hoist_->setConfig(c);
  updateRows();
}

void MovePanel::applyTo(Config& c) const {
  c.move = move_;
  // Only the values the user sees here: tolerance and sample recording are the preview's.
  c.simulation.duration = sim_.duration;
  c.simulation.output_step = sim_.output_step;
  hoist_->applyTo(c);
}

void MovePanel::updateRows() {
  const MoveProfile p = profile();
  for (FieldEditor* e : editors_) form_->setRowVisible(e, used_by(p, e->key()));
  switch (p) {
    case MoveProfile::Exponential:
      formula_->setText(QStringLiteral("x(t) = α (1 − e<sup>−βt²</sup>)"));
      break;
    case MoveProfile::Trapezoid:
      formula_->setText(tr("Constant acceleration, cruise, constant deceleration."));
      break;
    case MoveProfile::SCurve:
      formula_->setText(tr("Seven segments with limited jerk."));
      break;
  }
}

void MovePanel::clearIssues() {
  for (FieldEditor* e : editors_) e->setIssue({});
  hoist_->clearIssues();
  profile_issue_->clear();
  form_->setRowVisible(profile_issue_, false);
}

bool MovePanel::showIssue(const QString& field, const QString& message) {
  if (hoist_->showIssue(field, message)) return true;
  if (FieldEditor* e = editor(field)) {
    e->setIssue(message);
    // An issue on a field the profile hides would be invisible: say it on the profile instead.
    if (used_by(profile(), field)) return true;
  }
  if (field.startsWith(QLatin1String("move.")) || field.startsWith(QLatin1String("simulation."))) {
    profile_issue_->setText(QStringLiteral("⚠ ") + message);
    form_->setRowVisible(profile_issue_, true);
    return true;
  }
  return false;
}

void MovePanel::retranslate() {
  profile_label_->setText(tr("&Profile"));
  for (int i = 0; i < profile_->count(); ++i) {
    profile_->setItemText(i, move_profile_display_name(kProfiles[static_cast<std::size_t>(i)]));
  }
  profile_->setToolTip(tr("Reference trajectory of both trolleys, before shaping."));
  updateRows();
}

}  // namespace dualcrane
