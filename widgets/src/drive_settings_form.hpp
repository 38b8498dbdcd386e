// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QGroupBox>
#include <array>
#include <map>
#include <string>
#include <vector>

#include "dualcrane/drivers/drives_config.hpp"
#include "dualcrane/drivers/drives_fields.hpp"

class QAbstractSpinBox;
class QCheckBox;
class QComboBox;
class QGridLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QStackedWidget;
class QTabWidget;

namespace dualcrane {

class DriveSpeedForm;

// The Drives tab's settings box, top to bottom: two pages, "Trolleys" (each trolley's transport,
// then the limits of both side by side) and "Hoists" (whether the cranes have hoist drives, then
// each hoist's transport, limits and rope mapping, the same rows), below them the pair's own
// limits, a speed-reference drive's settings (DriveSpeedForm, shown for those profiles), then
// the drives-file buttons. The number rows are made from the drives file's tables
// (drivers::fields: label, range, step), so the form shows and accepts what the reader does;
// the limits among them are locked outside commissioning mode (setLimitsLocked). It edits a
// DrivesConfig; what it does not show stays as given (the swing and hook load sensors are the
// file's; a profile chosen here takes its register layout, and on the simulator its position
// encoder; a hoist drive turned on here is the simulator's, add_sim_hoists()).
class DriveSettingsForm : public QGroupBox {
  Q_OBJECT

 public:
  explicit DriveSettingsForm(QWidget* parent = nullptr);

  // Shows `cfg`; no edited() meanwhile. Without hoist drives the hoists' page shows, greyed,
  // those that turning them on adds.
  void load(const drivers::DrivesConfig& cfg);
  // `cfg` with what the form shows written into it: hoist drives added (the simulator's, at
  // the ropes of setNewHoistRopes) or removed as the form says.
  drivers::DrivesConfig applied(drivers::DrivesConfig cfg) const;
  // The ropes [m] of each crane that hoist drives turned on here start at on the simulator:
  // the case's, which the plan check holds the hoists to (10 m until told).
  void setNewHoistRopes(std::array<double, 2> ropes_m) { new_hoist_ropes_ = ropes_m; }
  // The "Load drives file…" button, whose menu the console fills.
  QPushButton* loadButton() const { return load_button_; }
  // After an edit was applied (`cfg`): shows what a newly chosen profile brought (its speed
  // block, a simulator's position sensor).
  void follow(const drivers::DrivesConfig& cfg);
  // validate()'s issues, each at the field it names where the form has one (its box tinted,
  // the issue in its tool tip).
  void showIssues(const std::vector<ValidationIssue>& issues);
  DriveSpeedForm* speedForm() const { return speed_; }
  // Locked: the limits and the hoists' rope mappings (the tables' `commissioning` rows) cannot
  // be edited; the console unlocks them in commissioning mode. The rest follows the form's own
  // enabled state.
  void setLimitsLocked(bool locked);
  // Trolley i's transport as the form names it ("Simulated (built-in)", "Modbus TCP", …).
  QString transportText(std::size_t i) const;
  // A transport so named.
  static QString transportName(drivers::Transport t);

 signals:
  // The operator changed a setting. `limit`: a limit (a drive's, the pair's, a rope mapping),
  // after which the settings are no longer the built-in rig's.
  void edited(bool limit);
  void saveRequested();

 protected:
  void changeEvent(QEvent* e) override;

 private:
  // drive(i)'s index: 0, 1 the trolleys (the first page), 2, 3 the hoists (the second).
  static constexpr std::size_t kDrives = 4;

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
  // One number of a table shown per drive: its label on each page it is on and its box per
  // drive (none where that drive has no such number: a trolley's rope mapping).
  template <class Owner>
  struct DriveRow {
    const drivers::NumberField<Owner>* field = nullptr;
    std::array<QLabel*, 2> labels{};  // the trolleys' page's, the hoists'
    std::array<QAbstractSpinBox*, kDrives> boxes{};
  };
  using LimitRow = DriveRow<drivers::DriveLimits>;
  using RopeRow = DriveRow<drivers::RopeMapping>;
  struct PairRow {
    const drivers::NumberField<drivers::DrivesConfig>* field = nullptr;
    QLabel* label = nullptr;
    QAbstractSpinBox* box = nullptr;
  };
  // A page's two columns (the trolleys' or the hoists'): the "Limits" title and their names.
  struct PageTitles {
    QLabel* limits = nullptr;
    std::array<QLabel*, 2> columns{};
  };

  QWidget* buildDrivesPage(std::size_t first);
  int addTransportRows(QGridLayout* grid, int row, std::size_t i);  // returns the next row
  QWidget* buildTcpPage(TransportRow& r);
  QWidget* buildRtuPage(TransportRow& r);
  int addLimitRows(QGridLayout* grid, int row, std::size_t first);  // returns the next row
  void addRopeRows(QGridLayout* grid, int row);
  int addPairRows(QGridLayout* grid, int row);  // returns the next row
  void addDrivesFileButtons(QGridLayout* grid, int row);
  QAbstractSpinBox* numberBox(const drivers::NumberRange& r, int decimals, double step, bool limit,
                              bool optional);
  void loadTransport(TransportRow& r, const drivers::DriveConfig& d);
  void applyDrive(std::size_t i, drivers::DriveConfig& d) const;
  void showHoists();
  void changed(bool limit);
  void retranslate();
  void retranslateLockTips();

  std::array<TransportRow, kDrives> transports_;
  std::vector<LimitRow> limits_;
  std::vector<RopeRow> ropes_;
  std::array<QComboBox*, 2> rope_directions_{};  // each hoist's rope_length.direction
  std::vector<PairRow> pair_;
  std::array<PageTitles, 2> titles_;
  QLabel* rope_direction_label_ = nullptr;
  QTabWidget* pages_ = nullptr;
  QCheckBox* has_hoists_ = nullptr;
  QWidget* hoist_columns_ = nullptr;  // greyed while the cranes have no hoist drives
  DriveSpeedForm* speed_ = nullptr;
  QPushButton* load_button_ = nullptr;
  QPushButton* save_button_ = nullptr;
  // drive(i)'s path in the file as validate() names its issues (DrivesConfig::path).
  std::array<std::string, kDrives> paths_{"drives[0]", "drives[1]", "drives[2]", "drives[3]"};
  // Each box's issue (validate()'s, in the UI language) where it has one.
  std::map<const QWidget*, QString> issues_;
  std::array<double, 2> new_hoist_ropes_{10.0, 10.0};
  bool loading_ = false;
  bool limits_locked_ = true;
};

}  // namespace dualcrane
