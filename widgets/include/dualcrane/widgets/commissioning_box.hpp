// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QGroupBox>
#include <vector>

#include "dualcrane/setting_changes.hpp"

class QLabel;
class QPushButton;

namespace dualcrane {

// The Drives tab's commissioning mode (issue 24). Outside it the limits a commissioning engineer
// owns are locked: the drive limits and swing limits on this tab (drives_fields' `commissioning`
// rows) and the cranes' rated loads in the Case panel. The operator enters it explicitly
// (asked, never by accident) while the drives are neither armed nor moving; even then the limits
// are editable only with the drives disconnected (editable()), as the controller holds the ones
// it was connected with. Each change made meanwhile is logged with its old and new value and the
// time (setting_changes.hpp), shown here, written to the event log, and goes into the
// commissioning record the Calibrate page saves. The log lasts as long as the studio runs.
class CommissioningBox : public QGroupBox {
  Q_OBJECT

 public:
  explicit CommissioningBox(QWidget* parent = nullptr);

  bool active() const { return active_; }
  // The limits can be changed now: in commissioning mode with the drives disconnected.
  bool editable() const { return active_ && disconnected_; }
  // The drives' state, for entering (not while operating) and for editable().
  void setDrivesState(bool disconnected, bool operating);
  // Logs `changes`, stamped now, when in commissioning mode (a change outside it is not made
  // through the studio's locked fields: a drives file or case opened).
  void note(const std::vector<SettingChange>& changes);
  const std::vector<SettingChange>& changes() const { return changes_; }
  QPushButton* button() const { return button_; }

 public slots:
  // Enter (after the operator confirms) or leave.
  void toggle();

 signals:
  void editableChanged(bool editable);
  void logLine(const QString& text, bool problem);

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void setActive(bool on);
  void refresh();
  void retranslate();
  QString changeLine(const SettingChange& c) const;

  QPushButton* button_ = nullptr;
  QLabel* state_ = nullptr;
  QLabel* list_ = nullptr;
  std::vector<SettingChange> changes_;
  bool active_ = false, disconnected_ = true, operating_ = false;
  bool editable_shown_ = false;
};

}  // namespace dualcrane
