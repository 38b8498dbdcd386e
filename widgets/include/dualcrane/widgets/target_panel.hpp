// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QGroupBox>
#include <QString>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "dualcrane/config.hpp"
#include "dualcrane/drivers/controller.hpp"
#include "dualcrane/drivers/drives_config.hpp"
#include "dualcrane/drivers/motion_plan.hpp"
#include "dualcrane/drivers/motion_target.hpp"
#include "dualcrane/drivers/verification.hpp"
#include "dualcrane/shaper.hpp"

class QLabel;
class QPushButton;

namespace dualcrane {

class DriveAdapter;
class FieldEditor;

// Where the console's trolleys stand (drivers::where_trolleys_stand): the live reading when
// connected, else the built-in simulated trolleys' models, else the drives' configured starts.
std::array<double, 2> trolleys_stand(const DriveAdapter& adapter, const drivers::DrivesConfig& d,
                                     double spacing_m);

// Absolute moves from where the trolleys stand, chosen here as the console's next motion: trolley 1
// to a target (the spacing kept, the range that keeps both inside their travel shown), back to
// where the last run of this session began, and a settle move that cancels the swing trolley 1's
// sensor measures. Every plan carries the case's crane, so the controller's check holds each hook
// load to its rating.
class TargetPanel : public QGroupBox {
  Q_OBJECT

 public:
  TargetPanel(DriveAdapter* adapter, QWidget* parent = nullptr);

  // The case (its move profile, crane and designed shaper) the plans are made for.
  void setCase(const Config& c, const Shaper& shaper);
  // The drive settings the plans are checked against (the console's form).
  void setDrives(const drivers::DrivesConfig& d);
  const drivers::DrivesConfig& drivesConfig() const { return drives_; }
  // A run (move or jog) begins with the trolleys at `at`: "Return to start" goes back there.
  void noteRunStart(const std::array<double, 2>& at);
  std::optional<double> returnX1() const { return return_x1_; }

  drivers::TargetRange range() const;
  // The plans the buttons choose; none (and why in words) when there is no case yet, the
  // target is outside the range or the swing cannot be measured.
  std::optional<drivers::MotionPlan> targetPlan(double x1_m, QString* why = nullptr) const;
  std::optional<drivers::MotionPlan> returnPlan(QString* why = nullptr) const;
  std::optional<drivers::SettlePlan> settlePlan(QString* why = nullptr) const;
  // Trolley 1's swing readings kept for the settle fit (controller clock, last 60 s).
  std::size_t readings() const { return t_s_.size(); }
  // Whether the load rests as the settle's fit of these readings sees it, for `crane`
  // (drivers::rest_check, the verification moves' rule); none while they are too short.
  std::optional<drivers::RestCheck> restCheck(const CraneParams& crane) const;

  // The target field: committed by Enter or leaving it, refused there with the range when it
  // is outside it (targetIssue()), and never moved by the panel.
  FieldEditor* targetField() const { return target_; }
  double target() const;
  QString targetIssue() const;
  QPushButton* goButton() const { return go_; }
  QPushButton* returnButton() const { return return_; }
  QPushButton* settleButton() const { return settle_; }
  QLabel* rangeLabel() const { return range_label_; }

 public slots:
  void refresh();
  void goToTarget();
  void returnToStart();
  void settle();

 signals:
  // The operator chose the console's next motion: a go-to or a return to trolley 1 at x1_m
  // (the console plans it from where the trolleys stand, shows it, and Start runs it), or a
  // settle (x1_m unused; settlePlan() makes it). Nothing moves here.
  void motionChosen(dualcrane::drivers::MotionPurpose purpose, double x1_m);
  void logLine(const QString& text, bool problem);

 protected:
  void changeEvent(QEvent* e) override;

 private:
  void retranslate();
  void onSnapshot(const drivers::Snapshot& s);
  double spacing() const;
  void checkTarget(const drivers::TargetRange& r);

  DriveAdapter* adapter_;
  std::optional<Config> config_;
  Shaper shaper_;
  drivers::DrivesConfig drives_;
  std::optional<double> return_x1_;
  std::vector<double> t_s_, theta1_deg_;  // controller clock, NaN = no reading
  std::uint64_t last_cycle_ = 0;
  drivers::ControllerState last_state_ = drivers::ControllerState::Disconnected;
  bool last_latched_ = false;
  FieldEditor* target_ = nullptr;
  QPushButton* go_ = nullptr;
  QPushButton* return_ = nullptr;
  QPushButton* settle_ = nullptr;
  QLabel* range_label_ = nullptr;
};

}  // namespace dualcrane
