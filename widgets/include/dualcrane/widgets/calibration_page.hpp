// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>
#include <QVector>
#include <QWidget>
#include <cstdint>
#include <memory>
#include <optional>

#include "dualcrane/config.hpp"
#include "dualcrane/drivers/motion_plan.hpp"
#include "dualcrane/identify.hpp"
#include "dualcrane/shaper_ranking.hpp"
#include "dualcrane/widgets/drive_adapter.hpp"  // MotionPlan and DriveSample as Qt metatypes

class QCustomPlot;
class QLabel;
class QPushButton;
class QTableWidget;

namespace dualcrane {

struct CalibrationGuard;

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
  ShaperRanking ranking;
};

// The commissioning procedure of `dualcrane calibrate` on the console's drives: the test move
// (drivers/calibration.hpp), its measured swing live over the model's prediction of the same
// move, then off the GUI thread the identification of the free swing in the run log and every
// shaper ranked on the identified plant; Apply hands the plant and the recommended shaper to
// the case's editors.
class CalibrationPage : public QWidget {
  Q_OBJECT

 public:
  CalibrationPage(DriveAdapter* adapter, QWidget* parent = nullptr);
  ~CalibrationPage() override;

  void setCase(const Config& c);  // the last valid case (the preview's)
  void setCaseReadiness(const QStringList& reasons);
  bool canRun(QString* whyNot = nullptr) const;
  bool busy() const { return phase_ != Phase::Idle; }  // choosing, moving or identifying
  QString statusText() const;
  const std::optional<CalibrationResult>& result() const { return result_; }
  bool exportCsv(const QString& path, QString* error = nullptr) const;
  // One page: case, identified plant, the fit plot, the shaper table; PNG or PDF by suffix.
  bool exportReport(const QString& path, QString* error = nullptr) const;
  QCustomPlot* plot() const { return plot_; }
  QTableWidget* shaperTable() const { return table_; }
  QPushButton* runButton() const { return run_; }
  QPushButton* applyButton() const { return apply_; }

 public slots:
  void runTestMove();
  void apply();
  void refresh();

 signals:
  // The console starts it (its live plot follows it like any move); predicted: the config
  // model's theta1 swing for it [deg] over the plan's time.
  void startRequested(const dualcrane::drivers::MotionPlan& plan, const QVector<double>& t_s,
                      const QVector<double>& theta1_deg);
  void applyRequested(const dualcrane::CraneParams& plant, dualcrane::ShaperType shaper);
  void logLine(const QString& text, bool problem);
  void finished(bool identified);  // after the identification (or a refusal) is shown

 protected:
  void changeEvent(QEvent* e) override;

 private:
  enum class Phase { Idle, Choosing, Moving, Identifying };
  void retranslate();
  void onSamples(const QVector<DriveSample>& batch);
  void onMoveFinished(bool completed, const QString& why, const QString& log);
  void showResult();
  void fail(const QString& why);
  void exportCsvDialog();
  void exportReportDialog();

  DriveAdapter* adapter_;
  std::shared_ptr<CalibrationGuard> guard_;
  std::optional<Config> case_;
  QStringList case_reasons_;
  Phase phase_ = Phase::Idle;
  std::uint64_t generation_ = 0;
  MoveSpec move_;
  double record_s_ = 0;
  double theta0_ = 0;  // the first reading of the test move [deg]
  bool have_theta0_ = false;
  QString status_;
  bool status_problem_ = false;
  std::optional<CalibrationResult> result_;

  QPushButton* run_ = nullptr;
  QPushButton* apply_ = nullptr;
  QPushButton* csv_ = nullptr;
  QPushButton* report_ = nullptr;
  QLabel* status_label_ = nullptr;
  QLabel* result_label_ = nullptr;
  QCustomPlot* plot_ = nullptr;
  QTableWidget* table_ = nullptr;
};

}  // namespace dualcrane
