// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QGroupBox>
#include <QList>

#include "dualcrane/config.hpp"

class QComboBox;
class QFormLayout;
class QLabel;

namespace dualcrane {

class FieldEditor;

// "Hoist during the move": the ropes' targets and profile (move.hoist, editors from
// hoist_param_table()) and how the shaper follows them (shaper.rope_schedule). Unchecked, the
// config has no move.hoist; the values stay here, so checking it again loses nothing.
class HoistGroup : public QGroupBox {
  Q_OBJECT

 public:
  explicit HoistGroup(QWidget* parent = nullptr);

  void setConfig(const Config& c);  // emits nothing
  void applyTo(Config& c) const;    // move.hoist and shaper.rope_schedule

  bool hoisting() const { return isChecked(); }
  FieldEditor* editor(const QString& dotted_key) const;
  const QList<FieldEditor*>& editors() const { return editors_; }
  QComboBox* profileCombo() const { return profile_; }
  QComboBox* scheduleCombo() const { return schedule_; }

  void clearIssues();
  // Claims "move.hoist.*" (at its editor, else below the group) and "shaper.rope_schedule".
  bool showIssue(const QString& field, const QString& message);
  QString issueText() const;  // the message below the group, empty when none

 signals:
  void edited();

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void buildEditors();
  void retranslate();
  static QString scheduleName(RopeScheduleMode m);
  void updateRows();
  double* slotFor(const QString& key);

  QFormLayout* form_ = nullptr;
  QComboBox* profile_ = nullptr;
  QComboBox* schedule_ = nullptr;
  QLabel* profile_label_ = nullptr;
  QLabel* schedule_label_ = nullptr;
  QLabel* issue_ = nullptr;
  QList<FieldEditor*> editors_;
  HoistSpec spec_;
  RopeScheduleMode schedule_mode_ = RopeScheduleMode::Phase;
};

}  // namespace dualcrane
