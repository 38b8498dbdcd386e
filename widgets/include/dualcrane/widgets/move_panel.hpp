// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QList>
#include <QWidget>

#include "dualcrane/config.hpp"
#include "dualcrane/widgets/case_panel.hpp"

class QComboBox;
class QFormLayout;
class QLabel;

namespace dualcrane {

class FieldEditor;
class HoistGroup;

// The move both trolleys make (the paper's exponential, a trapezoid or an S-curve) and how long
// and how finely it is simulated. Only the values the chosen profile uses are shown. Below
// them, the ropes' hoist during the move (HoistGroup).
class MovePanel : public CasePanel {
  Q_OBJECT

 public:
  explicit MovePanel(QWidget* parent = nullptr);

  void setConfig(const Config& c);  // emits nothing
  void applyTo(Config& c) const;

  MoveProfile profile() const;
  FieldEditor* editor(const QString& dotted_key) const;
  const QList<FieldEditor*>& editors() const { return editors_; }
  QComboBox* profileCombo() const { return profile_; }
  HoistGroup* hoistGroup() const { return hoist_; }

  void clearIssues() override;
  bool showIssue(const QString& field, const QString& message) override;

 private:
  void retranslate() override;
  void updateRows();
  double* slotFor(const QString& key);

  QComboBox* profile_ = nullptr;
  QLabel* profile_label_ = nullptr;
  QLabel* formula_ = nullptr;
  QLabel* profile_issue_ = nullptr;
  QFormLayout* form_ = nullptr;
  QList<FieldEditor*> editors_;
  HoistGroup* hoist_ = nullptr;
  MoveSpec move_;
  SimOptions sim_;
};

}  // namespace dualcrane
