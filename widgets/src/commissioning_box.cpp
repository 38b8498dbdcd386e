// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/commissioning_box.hpp"

#include <QEvent>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "dualcrane/widgets/soft_modal.hpp"
#include "theme.hpp"
#include "widget_parts.hpp"

namespace dualcrane {
namespace {

constexpr std::size_t kShownChanges = 6;  // the newest; the record has them all

QString value_text(const std::optional<double>& v, const std::string& unit) {
  if (!v) return CommissioningBox::tr("off");
  const QString n = QString::number(*v, 'g', 6);
  return unit.empty() ? n : n + QLatin1Char(' ') + QString::fromStdString(unit);
}

}  // namespace

CommissioningBox::CommissioningBox(QWidget* parent) : QGroupBox(parent) {
  setObjectName(QStringLiteral("commissioningBox"));
  auto* lay = new QVBoxLayout(this);
  button_ = named<QPushButton>(this, QStringLiteral("commissioningButton"));
  button_->setCheckable(true);
  // Checked only through toggle(): entering is asked first.
  connect(button_, &QPushButton::clicked, this, [this] {
    button_->setChecked(active_);
    toggle();
  });
  state_ = wrapped_label(this, QStringLiteral("commissioningState"));
  list_ = wrapped_label(this, QStringLiteral("commissioningChanges"));
  list_->setStyleSheet(theme::text_style(theme::kMuted));
  lay->addWidget(button_);
  lay->addWidget(state_);
  lay->addWidget(list_);
  retranslate();
}

void CommissioningBox::setDrivesState(bool disconnected, bool operating) {
  disconnected_ = disconnected;
  operating_ = operating;
  refresh();
}

void CommissioningBox::toggle() {
  if (active_) {
    setActive(false);
    return;
  }
  if (operating_) return;
  const auto answer = ask_question(
      this, tr("Commissioning mode"),
      tr("Enter commissioning mode? The drive limits, the swing limits and the cranes' rated "
         "loads become editable while the drives are disconnected. Each change is recorded "
         "with its old and new value and the time, for the commissioning record."),
      QMessageBox::Yes | QMessageBox::Cancel, QMessageBox::Cancel);
  if (answer == QMessageBox::Yes && !operating_) setActive(true);
}

void CommissioningBox::setActive(bool on) {
  if (on == active_) return;
  active_ = on;
  emit logLine(on ? tr("Commissioning mode entered: limits and rated loads are editable.")
                  : tr("Commissioning mode left: limits and rated loads are locked (%n "
                       "change(s) recorded).",
                       nullptr, static_cast<int>(changes_.size())),
               false);
  refresh();
}

void CommissioningBox::note(const std::vector<SettingChange>& changes) {
  if (!active_ || changes.empty()) return;
  note_setting_changes(changes_, changes, setting_change_time_now());
  for (const SettingChange& c : changes)
    emit logLine(tr("Commissioning: %1 changed from %2 to %3.")
                     .arg(QString::fromStdString(c.field), value_text(c.old_value, c.unit),
                          value_text(c.new_value, c.unit)),
                 false);
  refresh();
}

QString CommissioningBox::changeLine(const SettingChange& c) const {
  // "16:40:03  drives[1].limits.travel_max_m  18 m → 16 m"
  return QStringLiteral("%1  %2  %3 → %4")
      .arg(QString::fromStdString(c.time.substr(11, 8)), QString::fromStdString(c.field),
           value_text(c.old_value, c.unit), value_text(c.new_value, c.unit));
}

void CommissioningBox::refresh() {
  button_->setChecked(active_);
  button_->setEnabled(active_ || !operating_);
  button_->setText(active_ ? tr("Leave commissioning mode") : tr("Enter commissioning mode…"));
  button_->setToolTip(active_ || !operating_ ? QString()
                                             : tr("Not while the drives are armed or moving."));
  state_->setStyleSheet(theme::text_style(active_ ? theme::kWarning : theme::kMuted, active_));
  state_->setText(!active_ ? tr("Limits locked: the drive limits, the swing limits and the "
                                "cranes' rated loads are changed only in commissioning mode.")
                  : disconnected_
                      ? tr("Commissioning mode: the limits and rated loads are editable; each "
                           "change is recorded for the commissioning record (Calibrate → Save "
                           "commissioning record…).")
                      : tr("Commissioning mode: disconnect the drives to edit the limits and "
                           "rated loads."));
  QStringList lines;
  const std::size_t from = changes_.size() > kShownChanges ? changes_.size() - kShownChanges : 0;
  for (std::size_t i = from; i < changes_.size(); ++i) lines << changeLine(changes_[i]);
  list_->setVisible(!changes_.empty());
  list_->setText(tr("%n change(s) recorded:", nullptr, static_cast<int>(changes_.size())) +
                 QStringLiteral("\n") + lines.join(QLatin1Char('\n')));
  if (editable() != editable_shown_) {
    editable_shown_ = editable();
    emit editableChanged(editable_shown_);
  }
}

void CommissioningBox::retranslate() {
  setTitle(tr("Commissioning"));
  refresh();
}

void CommissioningBox::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QGroupBox::changeEvent(e);
}

}  // namespace dualcrane
