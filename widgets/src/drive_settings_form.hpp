// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QGroupBox>
#include <array>
#include <vector>

#include "dualcrane/drivers/drives_config.hpp"
#include "dualcrane/drivers/drives_fields.hpp"

class QAbstractSpinBox;
class QComboBox;
class QGridLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QStackedWidget;

namespace dualcrane {

class DriveSpeedForm;

// The Drives tab's settings box, top to bottom: each trolley's transport, the limits of both
// side by side, the pair's own limits, a speed-reference drive's settings (DriveSpeedForm,
// shown for those profiles), then the drives-file buttons. The limit rows are made
// from the drives file's tables (drivers::fields: label, range, step), so the form shows and
// accepts what the reader does; the limits among them are locked outside commissioning mode
// (setLimitsLocked). It edits a DrivesConfig; what it does not show stays as given
// (the swing and hook load sensors are the file's; a profile chosen here takes its register
// layout, and on the simulator its position encoder).
class DriveSettingsForm : public QGroupBox {
  Q_OBJECT

 public:
  explicit DriveSettingsForm(QWidget* parent = nullptr);

  // Shows `cfg`; no edited() meanwhile.
  void load(const drivers::DrivesConfig& cfg);
  // `cfg` with what the form shows written into it.
  drivers::DrivesConfig applied(drivers::DrivesConfig cfg) const;
  // The "Load drives file…" button, whose menu the console fills.
  QPushButton* loadButton() const { return load_button_; }
  // After an edit was applied (`cfg`): shows what a newly chosen profile brought (its speed
  // block, a simulator's position sensor).
  void follow(const drivers::DrivesConfig& cfg);
  // validate()'s issues, each at the field it names where the form has one.
  void showIssues(const std::vector<ValidationIssue>& issues);
  DriveSpeedForm* speedForm() const { return speed_; }
  // Locked: the limits (the tables' `commissioning` rows) cannot be edited; the console unlocks
  // them in commissioning mode. The rest follows the form's own enabled state.
  void setLimitsLocked(bool locked);
  // Trolley i's transport as the form names it ("Simulated (built-in)", "Modbus TCP", …).
  QString transportText(std::size_t i) const;
  // A transport so named (a hoist drive's, which the form does not show).
  static QString transportName(drivers::Transport t);

 signals:
  // The operator changed a setting. `limit`: a limit (a trolley's or the pair's spacing error
  // limit), after which the settings are no longer the built-in rig's.
  void edited(bool limit);
  void saveRequested();

 protected:
  void changeEvent(QEvent* e) override;

 private:
  struct TransportRow {
    QLabel* title = nullptr;
    QComboBox* transport = nullptr;
    QComboBox* profile = nullptr;  // the drive profile (drivers::all_profiles(), in that order)
    QStackedWidget* page = nullptr;
    QLabel* sim = nullptr;
    QLineEdit* host = nullptr;
    QSpinBox* port = nullptr;
    QLineEdit* device = nullptr;
    QComboBox* baud = nullptr;
    QComboBox* parity = nullptr;
    QSpinBox* unit = nullptr;
  };
  // One number of the tables: its label and its box (one per trolley, or one for the pair).
  struct LimitRow {
    const drivers::NumberField<drivers::DriveLimits>* field = nullptr;
    QLabel* label = nullptr;
    std::array<QAbstractSpinBox*, 2> boxes{};
  };
  struct PairRow {
    const drivers::NumberField<drivers::DrivesConfig>* field = nullptr;
    QLabel* label = nullptr;
    QAbstractSpinBox* box = nullptr;
  };

  int addTransportRows(QGridLayout* grid, int row, std::size_t i);  // returns the next row
  QWidget* buildTcpPage(TransportRow& r);
  QWidget* buildRtuPage(TransportRow& r);
  int addLimitRows(QGridLayout* grid, int row);  // returns the next row
  int addPairRows(QGridLayout* grid, int row);   // returns the next row
  void addDrivesFileButtons(QGridLayout* grid, int row);
  QAbstractSpinBox* numberBox(const drivers::NumberRange& r, int decimals, double step, bool limit);
  void loadTransport(TransportRow& r, const drivers::DriveConfig& d);
  void changed(bool limit);
  void retranslate();
  void retranslateLockTips();

  std::array<TransportRow, 2> transports_;
  std::vector<LimitRow> limits_;
  std::vector<PairRow> pair_;
  QLabel* limits_title_ = nullptr;
  std::array<QLabel*, 2> limits_columns_{};
  DriveSpeedForm* speed_ = nullptr;
  QPushButton* load_button_ = nullptr;
  QPushButton* save_button_ = nullptr;
  bool loading_ = false;
  bool limits_locked_ = true;
};

}  // namespace dualcrane
