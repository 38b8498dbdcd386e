// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>
#include <QVector>
#include <QWidget>
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

#include "dualcrane/commissioning_record.hpp"
#include "dualcrane/config.hpp"
#include "dualcrane/drivers/calibration_lags.hpp"
#include "dualcrane/drivers/motion_plan.hpp"
#include "dualcrane/identify.hpp"
#include "dualcrane/shaper_ranking.hpp"
#include "dualcrane/widgets/drive_adapter.hpp"  // MotionPlan and DriveSample as Qt metatypes

class QByteArray;
class QCustomPlot;
class QFont;
class QPainter;
class QLabel;
class QPushButton;
class QTableWidget;

namespace dualcrane {

class BackgroundJob;
class CalibrationVerification;

// What a calibration found: the case it ran for, the test move, the record, the swing
// identified in it, the plant that explains it and every shaper ranked on that plant.
struct CalibrationResult {
  Config config;
  MoveSpec move;
  double record_s = 0;
  QString log_path;
  QVector<double> t_s, theta1_deg;  // the record
  SwingIdentification id;
  CraneParams plant;
  drivers::DrivesConfig drives;    // what the test move ran on
  drivers::DriveLagFindings lags;  // each drive's lag identified from the record
  ShaperRanking ranking;           // through the identified lags where there are some
};

// Who made a commissioning record from what, as the studio knows it (MainWindow's).
struct CalibrationRecordSource {
  RecordIdentity identity;          // stamped now, with the case's and the drives' files
  QString language;                 // "en" or "zh_CN"
  std::vector<std::string> inputs;  // files a record must never overwrite
  std::vector<SettingChange> settings_changed;  // in commissioning mode (CommissioningBox)
};

// The commissioning procedure of `dualcrane calibrate` on the console's drives: the test move
// (drivers/calibration.hpp), its measured swing live over the model's prediction of the same
// move, then off the GUI thread the identification of the free swing in the run log and every
// shaper ranked on the identified plant; Apply hands the plant and the recommended shaper to
// the case's editors. Once applied, the verification step (CalibrationVerification) offers the
// case's move with the old config and with the calibrated one, each handed to the console the
// same way, their measured residuals the record's before and after.
class CalibrationPage : public QWidget {
  Q_OBJECT

 public:
  CalibrationPage(DriveAdapter* adapter, QWidget* parent = nullptr);
  ~CalibrationPage() override;

  void setCase(const Config& c);  // the last valid case (the preview's)
  void setCaseReadiness(const QStringList& reasons);
  bool canRun(QString* whyNot = nullptr) const;
  // Apply needs a result with a recommended shaper, and drives neither armed nor moving (the
  // case they follow does not change under them).
  bool canApply(QString* whyNot = nullptr) const;
  // Choosing, planned (waiting for the console's Start), moving or identifying; or a
  // verification move planning, planned or running.
  bool busy() const;
  QString statusText() const;
  const std::optional<CalibrationResult>& result() const { return result_; }
  bool exportCsv(const QString& path, QString* error = nullptr) const;
  // One page: case, identified plant, the fit plot, the shaper table; PNG or PDF by suffix.
  bool exportReport(const QString& path, QString* error = nullptr) const;
  // The commissioning record of the last calibration (core commissioning_record.hpp): `json`
  // written atomically, and beside it the PDF (the same name, .pdf) in the record's language.
  // Who made it from what comes from setRecordSource; what the last Apply changed, from
  // noteApplied; the verification moves' measured residuals once both ran (verification()).
  bool exportRecord(const QString& json, QString* error = nullptr) const;
  void setRecordSource(std::function<CalibrationRecordSource()> source) {
    record_source_ = std::move(source);
  }
  // The case before and after the last Apply: the record's old -> new values.
  void noteApplied(const Config& before, const Config& after);
  CommissioningRecord record(const RecordIdentity& identity) const;  // needs result()
  QPushButton* recordButton() const { return record_; }
  CalibrationVerification* verification() const { return verify_; }
  // The planned move's title for the console ("Verification move (old config)"); empty for
  // the test move (the console's own title).
  QString plannedTitle() const;
  // The config of the verification move planned (the old one, then the calibrated); none else.
  std::optional<Config> plannedConfig() const;
  QCustomPlot* plot() const { return plot_; }
  QTableWidget* shaperTable() const { return table_; }
  QPushButton* runButton() const { return run_; }
  QPushButton* applyButton() const { return apply_; }
  // Under Apply: why it is locked, or what the last Apply changed in the case.
  QLabel* applyLabel() const { return apply_label_; }

 public slots:
  // Plans the test move (off the GUI thread) and hands it to the console as its next motion
  // (planned()): the operator reviews it there and runs it with Start.
  void runTestMove();
  // The console's Start sent the planned test move: its swing is recorded and identified.
  void planStarted();
  // The console's next motion is no longer the test move (another was chosen, the trolleys
  // moved): nothing runs, nothing is identified.
  void planDropped();
  void apply();
  void refresh();
  // What the case's editors took from the last Apply ("crane.rope_length 10 → 10.693 m; …").
  void showApplied(const QString& changes);

 signals:
  // The test move, for the console to show as its next motion (its Start runs it, its live
  // plot follows it like any move); predicted: the config model's theta1 swing for it [deg]
  // over the plan's time.
  void planned(const dualcrane::drivers::MotionPlan& plan, const QVector<double>& t_s,
               const QVector<double>& theta1_deg);
  // The identified crane (its rope length explains the measured period), the identified
  // swing damping ratio and the recommended shaper, for the case's plant and design.
  void applyRequested(const dualcrane::CraneParams& plant, double damping,
                      dualcrane::ShaperType shaper);
  void logLine(const QString& text, bool problem);
  // The verification step's load swings: the console's settle, as its next motion.
  void settleRequested();
  void finished(bool identified);  // after the identification (or a refusal) is shown

 protected:
  void changeEvent(QEvent* e) override;

 private:
  enum class Phase { Idle, Choosing, Planned, Moving, Identifying };
  void retranslate();
  void onSamples(const QVector<DriveSample>& batch);
  void onMoveFinished(bool completed, const QString& why, const QString& log);
  void showResult();
  void fail(const QString& why);
  void exportCsvDialog();
  void exportReportDialog();
  void exportRecordDialog();
  // The test move chosen off the GUI thread (chooseTestMove), then shown and planned.
  struct TestMoveChoice;
  static TestMoveChoice chooseTestMove(const Config& c, const drivers::DrivesConfig& d,
                                       const std::array<double, 2>& x);
  void clearForChoosing();
  void takeTestMove(const TestMoveChoice& m);
  // The identification of a test move's log, off the GUI thread (error: what refused it).
  struct Identified {
    CalibrationResult result;
    QString error;
  };
  static Identified identify(const CalibrationResult& base);
  QByteArray renderReport(bool pdf) const;
  void paintReport(QPainter& p, int w, int h) const;
  int paintReportHead(QPainter& p, int w, int h) const;
  int paintReportRanking(QPainter& p, int y, const QFont& body) const;

  DriveAdapter* adapter_;
  BackgroundJob* jobs_;  // choosing the test move, then identifying its swing
  CalibrationVerification* verify_ = nullptr;
  std::optional<Config> case_;
  QStringList case_reasons_;
  Phase phase_ = Phase::Idle;
  MoveSpec move_;
  double record_s_ = 0;
  double theta0_ = 0;  // the first reading of the test move [deg]
  bool have_theta0_ = false;
  QString status_;
  bool status_problem_ = false;
  std::optional<CalibrationResult> result_;
  std::vector<AppliedChange> applied_changes_;  // of the last Apply of this result
  std::function<CalibrationRecordSource()> record_source_;
  QString applied_;  // what the last Apply changed, until the next calibration

  QPushButton* run_ = nullptr;
  QPushButton* apply_ = nullptr;
  QPushButton* csv_ = nullptr;
  QPushButton* report_ = nullptr;
  QPushButton* record_ = nullptr;
  QLabel* status_label_ = nullptr;
  QLabel* result_label_ = nullptr;
  QLabel* apply_label_ = nullptr;
  QCustomPlot* plot_ = nullptr;
  QTableWidget* table_ = nullptr;
};

}  // namespace dualcrane
