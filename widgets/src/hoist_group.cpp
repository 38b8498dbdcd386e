// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/hoist_group.hpp"

#include <QComboBox>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <array>

#include "display_names.hpp"
#include "dualcrane/widgets/field_editor.hpp"
#include "theme.hpp"
#include "widget_parts.hpp"

namespace dualcrane {

namespace {

const QString kHoistPrefix = QStringLiteral("move.hoist.");

constexpr std::array<RopeScheduleMode, 3> kSchedules{
    RopeScheduleMode::Phase, RopeScheduleMode::Warp, RopeScheduleMode::Fixed};

}  // namespace

QString HoistGroup::scheduleName(RopeScheduleMode m) {
  switch (m) {
    case RopeScheduleMode::Phase:
      return tr("Phase, trimmed");
    case RopeScheduleMode::Warp:
      return tr("Phase only");
    case RopeScheduleMode::Fixed:
      return tr("Fixed times");
  }
  return QString::fromLatin1(to_string(m));
}

HoistGroup::HoistGroup(QWidget* parent) : QGroupBox(parent) {
  setObjectName(QStringLiteral("move.hoist"));
  setCheckable(true);
  setChecked(false);
  form_ = new QFormLayout(this);
  form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  form_->setContentsMargins(6, 4, 6, 4);

  profile_ = named<QComboBox>(this, QStringLiteral("move.hoist.profile"));
  profile_->addItem(QString(), false);
  profile_->addItem(QString(), true);
  profile_label_ = wrapped_label(this);
  profile_label_->setBuddy(profile_);
  form_->addRow(profile_label_, profile_);
  buildEditors();
  schedule_ = named<QComboBox>(this, QStringLiteral("shaper.rope_schedule"));
  for (RopeScheduleMode m : kSchedules) schedule_->addItem(QString(), static_cast<int>(m));
  schedule_label_ = wrapped_label(this);
  schedule_label_->setBuddy(schedule_);
  form_->addRow(schedule_label_, schedule_);
  issue_ = message_label(this, theme::kError);
  form_->addRow(issue_);
  form_->setRowVisible(issue_, false);

  connect(this, &QGroupBox::toggled, this, [this] { emit edited(); });
  connect(profile_, &QComboBox::currentIndexChanged, this, [this] {
    spec_.scurve = profile_->currentData().toBool();
    updateRows();
    emit edited();
  });
  connect(schedule_, &QComboBox::currentIndexChanged, this, [this] {
    schedule_mode_ = static_cast<RopeScheduleMode>(schedule_->currentData().toInt());
    emit edited();
  });
  retranslate();
  updateRows();
}

// One editor per row of the core's hoist table: its label, unit, range and decimals.
void HoistGroup::buildEditors() {
  for (const ParamInfo& info : hoist_param_table()) {
    auto* e = new FieldEditor(field_spec_from(info, kHoistPrefix), this);
    connect(e, &FieldEditor::edited, this, [this](const QString& key, double v) {
      if (double* slot = slotFor(key)) *slot = v;
      emit edited();
    });
    // The table's labels are long ("Rope length after hoisting (crane 1)"): wrapped, they do
    // not widen the case dock.
    e->label()->setWordWrap(true);
    form_->addRow(e->label(), e);
    editors_.append(e);
  }
}

double* HoistGroup::slotFor(const QString& key) {
  const QString k = key.mid(kHoistPrefix.size());
  if (k == QLatin1String("rope_lengths_to.0")) return &spec_.rope_lengths_to[0];
  if (k == QLatin1String("rope_lengths_to.1")) return &spec_.rope_lengths_to[1];
  if (k == QLatin1String("speed")) return &spec_.speed;
  if (k == QLatin1String("acceleration")) return &spec_.acceleration;
  if (k == QLatin1String("jerk")) return &spec_.jerk;
  if (k == QLatin1String("start")) return &spec_.start;
  return nullptr;
}

FieldEditor* HoistGroup::editor(const QString& dotted_key) const {
  for (FieldEditor* e : editors_) {
    if (e->key() == dotted_key) return e;
  }
  return nullptr;
}

void HoistGroup::setConfig(const Config& c) {
  const QSignalBlocker b0(this), b1(profile_), b2(schedule_);
  // Without a hoist the last one edited here stays, for checking the box again.
  if (c.move.hoist) spec_ = *c.move.hoist;
  setChecked(c.move.hoist.has_value());
  schedule_mode_ = c.shaper.rope_schedule;
  profile_->setCurrentIndex(spec_.scurve ? 1 : 0);
  schedule_->setCurrentIndex(std::max(0, schedule_->findData(static_cast<int>(schedule_mode_))));
  for (FieldEditor* e : editors_) {
    if (double* slot = slotFor(e->key())) e->setValue(*slot);
  }
  updateRows();
}

void HoistGroup::applyTo(Config& c) const {
  if (isChecked()) {
    c.move.hoist = spec_;
  } else {
    c.move.hoist.reset();
  }
  c.shaper.rope_schedule = schedule_mode_;
}

void HoistGroup::updateRows() {
  if (FieldEditor* jerk = editor(kHoistPrefix + QStringLiteral("jerk")))
    form_->setRowVisible(jerk, spec_.scurve);
}

void HoistGroup::clearIssues() {
  for (FieldEditor* e : editors_) e->setIssue({});
  issue_->clear();
  form_->setRowVisible(issue_, false);
}

bool HoistGroup::showIssue(const QString& field, const QString& message) {
  if (FieldEditor* e = editor(field)) {
    e->setIssue(message);
    // The jerk of a trapezoid is hidden; the core does not check it then either.
    if (spec_.scurve || !field.endsWith(QLatin1String("jerk"))) return true;
  }
  if (field.startsWith(kHoistPrefix.chopped(1)) || field == QLatin1String("shaper.rope_schedule")) {
    issue_->setText(QStringLiteral("⚠ ") + message);
    form_->setRowVisible(issue_, true);
    return true;
  }
  return false;
}

QString HoistGroup::issueText() const {
  return issue_->text();
}

void HoistGroup::retranslate() {
  setTitle(tr("Hoist during the move"));
  setToolTip(
      tr("Both ropes change their length during the move (move.hoist); the shaper "
         "follows the swing's period as it changes."));
  profile_label_->setText(tr("Hoist profile"));
  profile_->setItemText(0, move_profile_display_name(MoveProfile::Trapezoid));
  profile_->setItemText(1, move_profile_display_name(MoveProfile::SCurve));
  schedule_label_->setText(tr("Shaper while hoisting"));
  for (int i = 0; i < schedule_->count(); ++i)
    schedule_->setItemText(i, scheduleName(kSchedules[static_cast<std::size_t>(i)]));
  schedule_->setToolTip(
      tr("How the shaper's impulses follow the ropes (shaper.rope_schedule). Phase, trimmed: "
         "spaced in the swing's phase as its period changes, then trimmed on the model of the "
         "move (the default). Phase only: not trimmed. Fixed times: the shaper for the "
         "starting ropes."));
}

void HoistGroup::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QGroupBox::changeEvent(e);
}

}  // namespace dualcrane
