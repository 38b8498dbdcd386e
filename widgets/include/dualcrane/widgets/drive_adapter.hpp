// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QMetaType>
#include <QObject>
#include <QString>
#include <QVector>
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "dualcrane/drivers/controller.hpp"
#include "dualcrane/drivers/drive_model.hpp"
#include "dualcrane/drivers/drives_config.hpp"
#include "dualcrane/drivers/motion_plan.hpp"
#include "dualcrane/drivers/simulated_crane.hpp"
#include "dualcrane/shaper.hpp"

namespace dualcrane {

class BackgroundJob;

// One controller cycle, for live plots.
struct DriveSample {
  double t_s = 0;  // time into the plan
  std::array<double, 2> commanded_m{}, actual_m{};
  double spacing_error_m = 0;
  // What each trolley's swing sensor read [deg]; NaN without a sensor or a reading.
  std::array<double, 2> theta_meas_deg{std::numeric_limits<double>::quiet_NaN(),
                                       std::numeric_limits<double>::quiet_NaN()};
  // Each crane's hook load its hook_load register read [N]; NaN without one or a reading.
  std::array<double, 2> hook_load_n{std::numeric_limits<double>::quiet_NaN(),
                                    std::numeric_limits<double>::quiet_NaN()};
  // Each trolley's speed as its drive reports it [m/s], and a speed drive's reference as the
  // controller wrote it (NaN for a position drive, or one not enabled).
  std::array<double, 2> actual_speed_m_s{};
  std::array<double, 2> speed_reference_m_s{std::numeric_limits<double>::quiet_NaN(),
                                            std::numeric_limits<double>::quiet_NaN()};
};

// The bridge from the drive layer (its own Asio thread) to Qt's GUI thread. The controller
// pushes everything through its one observer (events, snapshots, command outcomes, the run's
// outcome); the observer only files what it gets and posts one queued call to this object,
// which re-emits it as signals on the GUI thread. No timer, no polling, no drive I/O on the
// GUI thread, no Qt type in drivers/.
//
// One controller lives across Disconnect -> Connect, so a stop it latched (an E-STOP, a fault)
// holds until a fault reset, and the built-in simulated trolleys keep their state: they stand
// where the last move or stop left them. Changed drive settings build a new controller (only
// while disconnected); a stop latched in the old one is carried over to the new one.
//
// Every move writes a run log like `dualcrane run --log` does: into runLogDirectory() while
// the move runs, then kept there as <date>-<time>.csv; both paths reach the event log.
class DriveAdapter : public QObject {
  Q_OBJECT

 public:
  explicit DriveAdapter(QObject* parent = nullptr);
  ~DriveAdapter() override;  // the controller quick-stops a moving rig and joins its thread

  // Takes effect at the next connectDrives(); refused while connected. The same settings
  // again change nothing (the controller, its latch and the simulated trolleys stay).
  bool setDrivesConfig(const drivers::DrivesConfig& cfg, QString* error = nullptr);
  const drivers::DrivesConfig& drivesConfig() const { return cfg_; }
  bool hasController() const { return controller_ != nullptr; }
  // The latest snapshot the controller pushed (state Disconnected before the first connect).
  const drivers::Snapshot& snapshot() const { return snapshot_; }
  // A stop (or E-STOP) is latched: nothing arms until a fault reset.
  bool stopLatched() const;
  // The controller's state/command table for the state shown now.
  drivers::Permission permission(drivers::Command c) const;
  // A checked plan's verdict plus the controller's live checks (where the trolleys stand, the
  // swing now) when it exists: cheap, for the GUI thread.
  std::vector<drivers::Violation> checkPlan(const drivers::CheckedPlan& plan) const;
  // Sends a plan admit() has already checked (refused in words like start()).
  void startChecked(drivers::CheckedPlan plan);
  // A start() whose plan is still being checked off the GUI thread.
  bool startPending() const { return start_pending_; }

  // Where run logs go; default defaultRunLogDirectory(). Used by the next controller built
  // (set it before the first connect).
  void setRunLogDirectory(const QString& dir) { log_dir_ = dir; }
  QString runLogDirectory() const { return log_dir_; }
  static QString defaultRunLogDirectory();          // <AppDataLocation>/runs
  QString lastRunLog() const { return last_log_; }  // the latest move's kept log, if any

  // The built-in simulated drives' models, drive(i) of the drives file (null for a drive on a
  // real transport, or a hoist without hoist drives), for fault injection in tests and
  // commissioning training. They outlive a disconnect.
  std::shared_ptr<drivers::DriveModel> simModel(int drive) const;
  // The crane behind the built-in simulated trolleys (what their swing sensors measure): takes
  // effect at the next connect from Disconnected, when the rig's crane is hung anew from where
  // the trolleys stand; the same plant again changes nothing. Throws what
  // drivers::require_valid throws. Default: the paper's crane.
  void setSimPlant(const drivers::SimPlant& plant);
  const drivers::SimPlant& simPlant() const { return plant_; }
  // On drive(drive)'s simulated model: the trolleys 0 and 1, the hoists 2 and 3.
  bool injectFault(int drive, std::uint16_t code);
  bool dropLink(int drive);
  bool stall(int drive);

  // Whether the jog limit of the latest setShaper() is still being computed (jogs and starts
  // are refused meanwhile).
  bool shaperPending() const { return shaper_pending_; }
  // Whether a jog may start now, and why not in the operator's words: the command table, the
  // jog limit still being computed, or a payload that overloads a crane even at rest (then no
  // jog is allowed at all). One answer for the jog buttons, keys and joystick.
  struct JogPermission {
    bool ok = false;
    QString why;  // empty when ok
  };
  JogPermission jogPermission() const;

 public slots:
  void connectDrives();
  void disconnectDrives();
  void arm();
  // Both drives back to ready to switch on, without a quick stop (a normal stop of an idle,
  // armed rig; nothing is latched).
  void disarm();
  // admit() runs off the GUI thread; the checked plan is sent from the GUI thread when its
  // verdict arrives, unless a newer start or a replaced controller made it stale.
  void start(const dualcrane::drivers::MotionPlan& plan);
  // The operator's jog command, -1..1 of the jog speed (DualDriveController::jog): from Armed
  // it starts a jog run (logged like a move), while jogging it is the new command (repeat it
  // within jog_heartbeat_ms), 0 = shaped stop. Refused in words unless the table allows it.
  void jog(double command);
  // The hoists' jog command per crane, -1..1 of its hoist's jog speed, + raising the hook
  // (DualDriveController::jog_hoists), in the same jog run as jog(); likewise refused.
  void jogHoists(std::array<double, 2> command);
  // The impulses for jogs and operator stops, kept for every controller built later, and the
  // crane they move (its rest angle for the
  // swing limit, its rated loads for the jog's acceleration: DualDriveController::set_shaper).
  void setShaper(const dualcrane::Shaper& shaper,
                 const std::optional<dualcrane::CraneParams>& crane = {});
  // A shaped stop to rest while a move or a jog is on (then latched), else a quick stop.
  void stop();
  // Quick stop of both trolleys and a latch that refuses arm() until faultReset(): callable
  // in any state (with nothing connected the latch holds for the next connect), never waits.
  void emergencyStop();
  void faultReset();

 signals:
  void stateChanged(const dualcrane::drivers::Snapshot& snapshot);  // every pushed snapshot
  void controllerStateChanged(dualcrane::drivers::ControllerState state);
  void driveEvent(const dualcrane::drivers::Event& event);
  // The adapter's own words for the log (command results, refusals, E-STOP, run logs).
  void message(const QString& text, bool problem);
  // Once per stop, with the controller's reason and its full sentence.
  void stopped(dualcrane::drivers::StopReason reason, const QString& why);
  // The outcome of connect/disconnect/arm/disarm/fault reset (command: to_string(Command)).
  void commandFinished(const QString& command, bool ok, const QString& message);
  // start()'s outcome: completed, stopped (reason) or refused (violations, nothing written).
  void moveFinished(const dualcrane::drivers::RunSummary& summary);
  void samples(const QVector<dualcrane::DriveSample>& batch);

 private:
  struct Shared;  // what the controller thread may touch: the inbox and the sim models
  // dropLink() and stall(): `set`(true) on drive(drive)'s simulated model, then `done` in the
  // log; refused (false, said in the log) for a drive that is not a connected simulated one.
  bool switchOnSimulated(int drive, void (drivers::DriveModel::*set)(bool), const QString& done);
  class Observer;
  bool ensureController();
  // The built-in trolleys' models, dropped when made for other settings (a new rig).
  void renewSimRigIfChanged();
  using DriveMaker = decltype(drivers::ControllerOptions::make_drive);
  static DriveMaker driveMaker(std::weak_ptr<Shared> weak);
  static void bindSimCrane(Shared& sh);
  void carryLatchOver();             // a replaced controller's latch, onto the new one
  void dropController(bool notify);  // notify = emit the Disconnected state
  void deliver();  // on the GUI thread: everything the observer filed since the last call
  void applySnapshot(const drivers::Snapshot& s);
  void commandDone(drivers::Command c, const drivers::CommandResult& r);
  void runDone(drivers::RunSummary s);
  bool refuse(drivers::Command c);  // says why and returns true when the table refuses it
  bool refuseStart();               // the same for a start, with its RunSummary
  void refuseRun(const drivers::Text& why);
  // Hands shaper_ and crane_ to the controller, the jog limit computed on jog_limits_.
  void applyShaper();
  bool refuseWhileShaperPending(const QString& what);
  // jog() and jogHoists(): refused in words (false), or the jog run opened where `moves`
  // starts one from Armed.
  bool beginJog(bool moves);
  // Why jogs and starts wait while the jog limit is computed (applyShaper).
  static QString shaperPendingText();
  void sendChecked(drivers::CheckedPlan plan);
  void nameRunLog();  // where the run starting now is kept when it ends

  drivers::DrivesConfig cfg_;
  drivers::SimPlant plant_;
  Shaper shaper_;                     // for jogs and operator stops (default unshaped)
  std::optional<CraneParams> crane_;  // the crane they move (setShaper)
  bool jog_run_ = false;              // a jog run was opened and has not ended yet
  std::shared_ptr<Shared> shared_;
  std::unique_ptr<drivers::DualDriveController> controller_;
  std::string controller_cfg_;  // to_json_text() of the settings controller_ was built with
  drivers::Snapshot snapshot_;
  bool carry_latch_ = false;  // a latch of a replaced controller, for the next one
  drivers::Text carried_why_;
  bool stop_reported_ = false;
  QString log_dir_;
  QString live_log_;  // the file the controller writes during a move
  QString next_log_;  // where the current move's log is kept when it ends
  QString last_log_;
  // start()'s admit() off the GUI thread. Only the latest start's verdict arrives: a newer
  // start and every controller replaced cancel the check on the lane, so a verdict for a
  // controller that is gone is dropped, never handed to it. The lanes are children: they wait
  // for a computation still running, which touches only its own copies.
  BackgroundJob* start_checks_;
  bool start_pending_ = false;
  // setShaper()'s jog limit (some simulations of the payload), handed to the controller when
  // it is the latest; until then jogs and starts are refused, so none runs with the limit of
  // another crane (or none).
  BackgroundJob* jog_limits_;
  bool shaper_pending_ = false;
  drivers::Text no_jog_;  // the jog limit's reason when even the payload at rest overloads
};

}  // namespace dualcrane

Q_DECLARE_METATYPE(dualcrane::DriveSample)
Q_DECLARE_METATYPE(dualcrane::drivers::Snapshot)
Q_DECLARE_METATYPE(dualcrane::drivers::Event)
Q_DECLARE_METATYPE(dualcrane::drivers::RunSummary)
Q_DECLARE_METATYPE(dualcrane::drivers::MotionPlan)
Q_DECLARE_METATYPE(dualcrane::drivers::ControllerState)
Q_DECLARE_METATYPE(dualcrane::drivers::StopReason)
