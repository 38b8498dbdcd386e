// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QGroupBox>
#include <QString>
#include <QVector>
#include <array>
#include <functional>
#include <optional>

#include "dualcrane/commissioning_record.hpp"
#include "dualcrane/config.hpp"
#include "dualcrane/drivers/verification.hpp"
#include "dualcrane/widgets/drive_adapter.hpp"  // MotionPlan and RunSummary as Qt metatypes

class QLabel;
class QPushButton;

namespace dualcrane {

class BackgroundJob;

// The Calibrate page's verification step, offered once a calibration was applied (what
// `dualcrane calibrate --verify` runs, drivers/verification.hpp): the config's move with the
// old config, then the same-length move with the calibrated one, each from a load at rest
// (drivers::rest_check on the console's readings; swinging, the step offers the console's
// settle) and each held so its
// residual swing is measured. Nothing is sent from here: each move is planned off the GUI
// thread and handed to the console as its next motion (planned()), and the operator runs it
// with the console's Start. Each run's measured residual, its standard error, its peak and its
// log become the commissioning record's before and after, shown side by side.
class CalibrationVerification : public QGroupBox {
  Q_OBJECT

 public:
  explicit CalibrationVerification(DriveAdapter* adapter, QWidget* parent = nullptr);
  ~CalibrationVerification() override;

  // The case before and after the Apply, and the plant identified (the hold's period): the
  // step is offered from its first move; what an earlier one measured is forgotten.
  void offer(const Config& before, const Config& after, const CraneParams& identified);
  void clear();  // a new calibration: nothing offered
  // Planning, planned (waiting for the console's Start) or moving.
  bool busy() const { return step_ != Step::Ready; }
  bool isPlanned() const { return step_ == Step::Planned; }
  bool canPlan(QString* whyNot = nullptr) const;
  // Both moves measured: the record's verification; none before.
  std::optional<RecordVerification> verification() const;
  // Each move's result once it ran (completed, measured or not).
  const std::array<std::optional<VerificationRun>, 2>& runs() const { return runs_; }
  QString statusText() const { return status_; }
  QString moveTitle() const;  // the next (or planned) move's, as the console titles it
  const Config& moveConfig() const { return nextConfig(); }  // and the config it is made from
  QPushButton* planButton() const { return plan_; }
  QPushButton* settleButton() const { return settle_; }
  QLabel* resultsLabel() const { return results_; }
  // How the load's rest is judged: the console's settle readings (TargetPanel::restCheck), so
  // that a load this step calls swinging is one the console's settle will settle.
  using RestJudge = std::function<std::optional<drivers::RestCheck>(const CraneParams&)>;
  void setRestJudge(RestJudge judge) { rest_judge_ = std::move(judge); }

 public slots:
  void planNext();
  void planStarted();  // the console's Start sent the planned move
  void planDropped();  // another motion was chosen: nothing runs
  // The run ended; `why`: its stop in words when it did not complete.
  void runFinished(const dualcrane::drivers::RunSummary& s, const QString& why);
  void refresh();

 signals:
  void planned(const dualcrane::drivers::MotionPlan& plan, const QVector<double>& t_s,
               const QVector<double>& theta1_deg);
  void settleRequested();  // the console's settle, as the next motion
  void logLine(const QString& text, bool problem);

 protected:
  void changeEvent(QEvent* e) override;

 private:
  enum class Step { Ready, Planning, Planned, Moving };
  struct Planned;
  static Planned makePlan(const Config& c, const drivers::DrivesConfig& d,
                          const std::array<double, 2>& x, double hold_s);
  void takePlan(const Planned& p);
  void say(const QString& text, bool problem);
  void retranslate();
  void showRuns();
  const Config& nextConfig() const { return which_ == 0 ? before_ : after_; }
  std::optional<drivers::RestCheck> restCheck() const;

  DriveAdapter* adapter_;
  BackgroundJob* jobs_;
  RestJudge rest_judge_;
  bool offered_ = false;
  Config before_, after_;
  CraneParams identified_;
  double hold_s_ = 0;
  int which_ = 0;  // the next move: 0 the old config, 1 the calibrated one
  Step step_ = Step::Ready;
  double distance_m_ = 0;  // the old config's move as it ran
  std::array<std::optional<VerificationRun>, 2> runs_;
  std::array<QString, 2> not_measured_;  // why a move has no result
  QString status_;
  bool status_problem_ = false;

  QLabel* intro_ = nullptr;
  QLabel* status_label_ = nullptr;
  QLabel* results_ = nullptr;
  QPushButton* plan_ = nullptr;
  QPushButton* settle_ = nullptr;
};

}  // namespace dualcrane
