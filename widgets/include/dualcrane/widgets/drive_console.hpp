// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QDateTime>
#include <QElapsedTimer>
#include <QPointer>
#include <QString>
#include <QStringList>
#include <QTimer>
#include <QVariant>
#include <QWidget>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "dualcrane/config.hpp"
#include "dualcrane/drivers/drives_config.hpp"
#include "dualcrane/drivers/motion_plan.hpp"
#include "dualcrane/run_result.hpp"
#include "dualcrane/shaper.hpp"
#include "dualcrane/simulation.hpp"
#include "dualcrane/widgets/drive_adapter.hpp"
#include "dualcrane/widgets/next_motion.hpp"

class QComboBox;
class QCustomPlot;
class QCPAxisRect;
class QCPGraph;
class QDoubleSpinBox;
class QFrame;
class QGridLayout;
class QHBoxLayout;
class QVBoxLayout;
class QGroupBox;
class QLabel;
class QLayout;
class QMenu;
class QLineEdit;
class QListWidget;
class QPlainTextEdit;
class QPushButton;
class QSpinBox;
class QStackedWidget;
class QTabWidget;
class QCheckBox;

namespace dualcrane {

class BackgroundJob;
class CalibrationPage;
class CommissioningBox;
class DriveSettingsForm;
class JogPanel;
class RunHistoryPanel;
class SpeedTraces;
class TargetPanel;

// The operator's console for the two trolley drives: connection settings (the built-in
// simulated drives by default), connect / arm / disarm / start / stop / fault reset enabled
// from the controller's own state/command table (drivers::allowed) and what the case needs, a
// line that says why not ("Not ready to arm: …"), the plan's check (limits, and the predicted
// swing and hook loads of the previewed move: a slack rope refuses the start), both drives'
// state in words, a live plot of commanded vs actual positions and the spacing error, and a
// timestamped event log that can be saved.
class DriveConsole : public QWidget {
  Q_OBJECT

 public:
  explicit DriveConsole(QWidget* parent = nullptr);
  ~DriveConsole() override;

  // The plan after a successful preview: x1 = x1_start + traj, x2 = x1_start + D + traj, with
  // x1_start trolley 1's actual position when known; `predicted` is what the preview's
  // simulation of this move gives (the chosen shaper's run); `ropes`, with move.hoist, the
  // ropes' profiles that simulation hoisted on (CaseResult::ropes), which the hoist drives then
  // follow. Re-runs the plan check.
  void setPlan(const Config& c, TrajectoryPtr shaped_displacement, const SimMetrics& predicted,
               std::optional<RopeSchedule> ropes = std::nullopt);
  // The case's file name (empty: unsaved), written into each run's record for the history.
  void setCaseName(const QString& name) { case_name_ = name; }
  RunHistoryPanel* runHistory() const { return history_; }
  // The preview's θ1 swing for the plan [deg, from rest] over the plan's time: the live plot
  // overlays the measured swing on it during a move.
  void setPredictedSwing(const QVector<double>& t_s, const QVector<double>& theta1_deg);
  // Why the case behind the plan is not the one the operator committed (a refused field, an
  // edit not applied yet, a preview not computed yet), one reason per entry; empty = it is.
  // Arm and Start stay locked while there is any.
  void setCaseReadiness(const QStringList& reasons);
  // Replaces every drive setting (e.g. a drives file); refused while connected.
  bool setDrivesConfig(const drivers::DrivesConfig& cfg, QString* error = nullptr);
  // Reads and applies a drives file (on disk or one of the embedded ":/drives/…" examples),
  // saying in the event log what came of it. False when it was not applied.
  bool loadDrivesFile(const QString& path);
  // The "Load drives file" button's menu: the shipped examples, then "Other file…".
  QMenu* loadMenu() const { return load_menu_; }
  drivers::DrivesConfig drivesConfig() const;  // as currently edited

  DriveAdapter* adapter() const { return adapter_; }
  CalibrationPage* calibrationPage() const { return calibrate_; }
  // Commissioning mode: the limits' lock and the log of their changes.
  CommissioningBox* commissioning() const { return commissioning_; }
  JogPanel* jogPanel() const { return jog_; }
  TargetPanel* targetPanel() const { return target_; }
  QTabWidget* viewTabs() const { return views_; }
  QCustomPlot* livePlot() const { return plot_; }
  // The live plot's θ1 swing graphs: the prediction and what trolley 1's sensor measured.
  int predictedSwingGraph() const { return 5; }
  int measuredSwingGraph() const { return 6; }
  // The speed plot beside the live plot (speed-reference drives only): whether it shows, and
  // trolley i's speed reference (true) or actual speed (false).
  bool speedPanelShown() const;
  QCPGraph* speedGraph(int i, bool reference) const;
  // The crane the built-in simulated drives hang at the next connect: the case's crane, or
  // with the "plant differs" panel's values when it is checked.
  drivers::SimPlant simPlant() const;
  QCheckBox* plantDiffersCheck() const { return plant_differs_; }
  QDoubleSpinBox* plantField(int i) const { return plant_fields_[static_cast<std::size_t>(i)]; }
  // The plan Start would send now (the next motion's) and the check shown for it.
  std::optional<drivers::MotionPlan> currentPlan() const;
  // The motion Start runs: the case's move unless the operator chose a go-to, a return, a
  // settle or the calibration's test move (the Targets panel, the Calibrate tab). It goes
  // back to the case's move once the chosen motion has run, or by caseMoveButton.
  const NextMotion& nextMotion() const { return next_; }
  // What the model predicts for the plan shown (θ1, both hook loads), once its verdict is in.
  const PlanPrediction* shownPrediction() const;
  QString planText() const;  // "Next: Go to x1 = 10.000 m — x1 … → … m, x2 …, 6.2 s"
  const std::vector<drivers::Violation>& violations() const { return violations_; }
  // The plan's own check (admit(): limits, predicted hook loads, slack rope) runs off the GUI
  // thread; until its verdict for the plan shown has arrived the verdict reads "checking…"
  // and Start is locked.
  bool verdictPending() const { return verdict_pending_; }
  int verdictsShown() const { return verdicts_shown_; }      // verdicts taken for the display
  int verdictsDropped() const { return verdicts_dropped_; }  // stale ones: the plan changed
  // What the predicted swing and hook loads refuse (e.g. a slack rope), in words.
  const QStringList& loadRefusals() const { return load_refusals_; }
  QString logText() const;
  bool saveLog(const QString& path, QString* error = nullptr) const;
  // The line under the buttons: "Ready to arm", "Not ready to arm: …", "Not ready to start: …".
  QString readinessText() const;
  QString predictionText() const;
  QString lateCycleText() const;  // empty while the controller keeps its schedule

  // Whether each button is enabled right now (the same rules the buttons follow).
  bool canConnect() const;
  bool canDisconnect() const;
  bool canArm(QString* whyNot = nullptr) const;
  bool canDisarm() const;
  bool canStart(QString* whyNot = nullptr) const;
  bool canStop() const;
  bool canFaultReset() const;
  // Arming, armed, moving or stopping: the drives follow this plan, so the case behind it
  // must not change (the main window locks case edits and file opening meanwhile).
  bool operating() const;
  // -1: the console takes the height it is given (see drive_console.cpp).
  int heightForWidth(int width) const override;

 public slots:
  void connectDrives();
  void disconnectDrives();
  void arm();
  void disarm();
  // Runs the plan shown (the next motion), with the verdict shown.
  void startMove();
  // The next motion: the case's move again, or one the operator chose (shown, checked, run by
  // Start; nothing moves here).
  void chooseCaseMove();
  void chooseMotion(dualcrane::drivers::MotionPurpose purpose, double x1_m);
  // `title`: what the Move panel and the run's record call it (empty: its purpose's name).
  void choosePlan(const dualcrane::drivers::MotionPlan& plan, const QString& title = {},
                  const std::optional<dualcrane::Config>& config = std::nullopt);
  // The operator's jog command (JogPanel): -1..1 of the jog speed, 0 = shaped stop.
  void jog(double command);
  // The hoists' jog command (JogPanel): per crane -1..1, + raising its hook, 0 = shaped stop.
  void jogHoists(double crane1, double crane2);
  // Both trolleys to rest: a shaped stop during a move or a jog (the controller's), then
  // latched; a quick stop otherwise.
  void stop();
  // Quick stop of both drives at once, from any state (the main window's E-STOP).
  void emergencyStop();
  void faultReset();
  // The Fault reset button: asks first when a stop is latched, then faultReset().
  void confirmFaultReset();
  // Simulator faults (simulated drives only) on drive(drive): trolleys 0, 1; hoists 2, 3.
  void injectFault(int drive);
  void dropLink(int drive);
  void stall(int drive);
  // A line for the event log from elsewhere in the studio.
  void note(const QString& text, bool problem = false) { appendLog(text, problem); }

 signals:
  void logMessage(const QString& line);  // every line the event log gets, with its timestamp
  void operatingChanged(bool operating);

 private:
  // setPlan's part for the built-in simulated rig: its trolleys at the case's spacing, its
  // hoists on the case's ropes (a drives file's rig stays as it is).
  void followCaseOnBuiltInRig(const Config& c);
  // Before a jog command: one that starts a jog run from Armed starts the live plot over.
  void jogRunStarts(bool moves);
  struct DriveRow {
    QGroupBox* box = nullptr;
    QLabel* state = nullptr;
    QLabel* detail = nullptr;
  };

  // Texts that follow a language switch: the source text (translated in this class's
  // context) and where it goes.
  enum class Kind { Text, Title, ToolTip, Placeholder, Prefix, ComboItem };
  struct Text {
    QPointer<QObject> object;
    const char* source = nullptr;
    QString arg;  // for "%1"
    Kind kind = Kind::Text;
    int index = -1;  // ComboItem
  };
  QLabel* label(const char* text, const QString& arg = {});
  QPushButton* push(const char* text, const QString& arg = {});
  QGroupBox* group(const char* title, const QString& arg = {});
  void tip(QWidget* w, const char* text);
  void comboItem(QComboBox* c, const char* text, const QVariant& value);
  void remember(QObject* o, const char* text, Kind kind, const QString& arg = {});
  void applyText(const Text& t);
  void retranslatePlot();
  void rebuildLoadMenu();

  QWidget* buildLeftColumn();
  QLayout* buildRightColumn();
  QLayout* buildLog();
  void setupReplot();
  void connectAdapter();
  QWidget* buildSettings();
  void saveDrivesFileDialog();
  QWidget* buildControls();
  QPushButton* moveButton(const char* text, const char* name);
  QGridLayout* buildMoveButtons();
  void addPlanLines(QVBoxLayout* lay);
  QHBoxLayout* buildSwingRow();
  void connectMoveButtons();
  QWidget* buildStatus();
  QWidget* buildSimFaults();
  QWidget* buildSimPlant();
  void setupPlot();
  void loadIntoUi(const drivers::DrivesConfig& cfg);
  void settingsEdited();
  void recheck();
  void refresh();
  void refreshDrives(const drivers::Snapshot& s);
  // The simulator faults: enabled with a simulated drive connected, the hoists' with hoists.
  void refreshSimFaults(drivers::ControllerState st);
  void refreshController(const drivers::Snapshot& s);
  void showVerdict();
  // The plan check's verdict for `plan` under `cfg`: violations_ from it (plus the live checks)
  // when it has arrived, else one is requested off the GUI thread and false returned.
  bool takeVerdict(const drivers::MotionPlan& plan, const drivers::DrivesConfig& cfg, bool live);
  void requestVerdict(const drivers::MotionPlan& plan, const std::string& cfg_key,
                      const drivers::DrivesConfig& cfg);
  struct Verdict;
  void onVerdict(Verdict v);
  std::optional<drivers::MotionPlan> nextPlan(QString* why) const;
  std::optional<drivers::MotionPlan> nextPlanFromRest(QString* why) const;
  void setNext(NextMotion m);
  void showPlanPreview();
  void refreshSwing(const drivers::Snapshot& s);
  void startSettle();
  QWidget* buildHoldField();
  QWidget* buildResultLines();
  void noteRunStarted(const QString& title, std::optional<RunResult> prediction);
  void showRunResult(const drivers::RunSummary& s);
  // `config`: what the run was made from (the case, or a verification's own).
  void writeRunRecord(const drivers::RunSummary& s, const QString& title,
                      const std::optional<RunResult>& predicted,
                      const std::optional<Config>& config);
  double holdSeconds() const;
  void prepareRun(const drivers::MotionPlan& plan, const QVector<double>& t_s,
                  const QVector<double>& theta1_deg);
  void saveLogDialog();
  static QString planSummary(const drivers::MotionPlan& plan);
  void appendLog(const QString& text, bool problem = false);
  void followLog();
  void onSnapshot(const drivers::Snapshot& s);
  void onSamples(const QVector<DriveSample>& batch);
  void onEvent(const drivers::Event& e);

 protected:
  void changeEvent(QEvent* e) override;

 private:
  std::vector<Text> texts_;
  DriveAdapter* adapter_ = nullptr;
  drivers::DrivesConfig base_;  // what the form does not show: register maps, timeouts, sim
  bool defaults_ = true;        // still the built-in simulated rig, so it follows D
  std::optional<Config> config_;
  TrajectoryPtr shaped_;
  std::optional<RopeSchedule> ropes_;  // the case's planned rope profiles (with move.hoist)
  std::optional<SimMetrics> predicted_;
  std::vector<drivers::Violation> violations_;
  QStringList load_refusals_;
  QString plan_problem_;  // why no plan could be made, when that is the case
  // admit()'s verdict: the one shown, and the one being computed. Only the latest request's
  // verdict arrives (verdicts_ drops the others), so one for a plan replaced meanwhile is never
  // shown.
  struct Verdict {
    drivers::MotionPlan plan;
    std::string cfg;  // to_json_text() of the drive settings it was checked against
    std::optional<drivers::CheckedPlan> checked;
    QString error;  // admit() threw
    PlanPrediction prediction;
    std::optional<RunResult> result;  // predict_plan_result: shown beside the measured one
  };
  NextMotion next_;
  // The go-to or return plan last made, kept while the trolleys stand where it starts.
  mutable std::optional<drivers::MotionPlan> target_cache_;
  mutable double target_cache_x1_ = 0;
  bool preview_pending_ = true;  // the live plot is to show the next plan's prediction
  bool running_next_ = false;    // the run on is the chosen motion: the case's move follows it
  std::optional<Verdict> verdict_, checking_;
  bool verdict_pending_ = false;  // the plan shown has no verdict yet
  int verdicts_shown_ = 0;
  int verdicts_dropped_ = 0;
  QElapsedTimer live_recheck_;  // since the live part of the start check was last judged
  QStringList case_reasons_;
  drivers::Snapshot snap_;  // the latest the adapter pushed: what the labels show
  bool operating_ = false;
  // Late controller cycles, as the snapshots report them.
  std::uint64_t late_seen_ = 0;    // late cycles of the current move already reported
  std::uint64_t late_logged_ = 0;  // the count at the last log line (1, 10, 100, ...)
  double worst_lateness_ms_ = 0;   // since connect
  QString late_warning_;           // the controller's latest warning about timing
  QDateTime late_warning_at_;

  // drive(i) of the drives file: the trolleys, then the hoists (shown with hoist drives only).
  std::array<DriveRow, 4> rows_;
  DriveSettingsForm* settings_ = nullptr;  // the Drives box: transports, limits, files
  QGroupBox* sim_box_ = nullptr;
  std::vector<QPushButton*> sim_hoist_buttons_;  // the hoists' column of the simulator faults
  QSpinBox* fault_code_ = nullptr;
  QMenu* load_menu_ = nullptr;
  QPushButton* connect_button_ = nullptr;
  QPushButton* disconnect_button_ = nullptr;
  QPushButton* arm_button_ = nullptr;
  QPushButton* disarm_button_ = nullptr;
  QPushButton* start_button_ = nullptr;
  QPushButton* stop_button_ = nullptr;
  QPushButton* reset_button_ = nullptr;
  QPushButton* case_button_ = nullptr;   // back to the case's move as the next motion
  QLabel* swing_label_ = nullptr;        // the measured swing and hook loads
  QPushButton* swing_settle_ = nullptr;  // Plan settle, offered when the load swings
  QLabel* readiness_label_ = nullptr;
  QLabel* plan_label_ = nullptr;
  QLabel* verdict_label_ = nullptr;
  QLabel* prediction_label_ = nullptr;
  QListWidget* violation_list_ = nullptr;
  // The last motion's result (predicted beside measured), and the hold it is fitted over.
  QLabel* result_label_ = nullptr;
  QDoubleSpinBox* hold_field_ = nullptr;
  // The motion started here that runs now: its title and prediction, for its result. None
  // started here (a jog from the Jog box): the result that comes is a jog's.
  std::optional<QString> run_title_;
  std::optional<RunResult> run_prediction_;
  std::optional<Config> run_config_;  // the run's own config where it is not the case
  QLabel* controller_label_ = nullptr;
  QLabel* stop_label_ = nullptr;
  QLabel* late_label_ = nullptr;
  QCustomPlot* plot_ = nullptr;
  QCPAxisRect* swing_rect_ = nullptr;
  std::unique_ptr<SpeedTraces> speed_traces_;
  QTabWidget* views_ = nullptr;
  CalibrationPage* calibrate_ = nullptr;
  CommissioningBox* commissioning_ = nullptr;
  RunHistoryPanel* history_ = nullptr;  // the Runs tab: the run logs, replayed on request
  QString case_name_;                   // the case's file name, for the run's record
  JogPanel* jog_ = nullptr;
  TargetPanel* target_ = nullptr;
  Shaper shaper_;  // the case's designed shaper: jogs, stops and target moves
  QGroupBox* plant_box_ = nullptr;
  QCheckBox* plant_differs_ = nullptr;
  // rope length [m], spacing offset [m], swing damping, sensor noise [deg], sensor bias [deg]
  std::array<QDoubleSpinBox*, 5> plant_fields_{};
  QVector<double> predicted_t_, predicted_theta_;
  double theta0_ = 0;
  bool have_theta0_ = false;
  QPlainTextEdit* log_ = nullptr;
  bool log_follows_ = true;          // scrolled to its end: new lines stay in view
  QLabel* last_problem_ = nullptr;   // the latest refusal or fault, outside the log
  QLabel* settings_lock_ = nullptr;  // why the settings cannot be edited while connected
  QTimer replot_;
  // admit() off the GUI thread, the latest request winning. A child: it waits for a check
  // still running, which touches only its own copies.
  BackgroundJob* verdicts_;
};

}  // namespace dualcrane
