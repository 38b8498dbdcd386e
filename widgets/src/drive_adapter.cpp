// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/drive_adapter.hpp"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>
#include <boost/asio/io_context.hpp>
#include <mutex>
#include <optional>
#include <utility>

#include "drive_names.hpp"
#include "dualcrane/drivers/modbus_client.hpp"
#include "dualcrane/drivers/simulated_crane.hpp"
#include "dualcrane/drivers/simulated_drive.hpp"
#include "dualcrane/params.hpp"
#include "dualcrane/widgets/background_job.hpp"
#include "dualcrane/widgets/driver_text.hpp"

namespace dualcrane {

using namespace drivers;

namespace {

// A move at 100 Hz for a minute is 6000 samples; beyond that the plot has stopped reading them.
constexpr int kMaxInbox = 20000;
constexpr std::size_t kMaxEvents = 10000;

// What a simulated drive's model is made of: a model is kept (position, state, faults) for as
// long as these stay the same, whatever else of the drive settings changes.
std::string model_fingerprint(const DriveConfig& d) {
  DrivesConfig c;
  for (auto& x : c.drives) {
    x.transport = Transport::Sim;
    x.sim = d.sim;
    x.registers = d.registers;
  }
  return to_json_text(c);
}

QString command_name(Command c) {
  switch (c) {
    case Command::Connect:
      return DriveAdapter::tr("Connect");
    case Command::Disconnect:
      return DriveAdapter::tr("Disconnect");
    case Command::Arm:
      return DriveAdapter::tr("Arm");
    case Command::Disarm:
      return DriveAdapter::tr("Disarm");
    case Command::Start:
      return DriveAdapter::tr("Start");
    case Command::Stop:
      return DriveAdapter::tr("Stop");
    case Command::EStop:
      return DriveAdapter::tr("E-STOP");
    case Command::FaultReset:
      return DriveAdapter::tr("Fault reset");
    case Command::Jog:
      return DriveAdapter::tr("Jog");
  }
  return {};
}

}  // namespace

struct DriveAdapter::Shared {
  std::mutex mu;
  DriveAdapter* target = nullptr;  // nulled (under mu) before the adapter goes
  std::uint64_t epoch = 0;         // of the controller whose observer may file here
  bool posted = false;             // a deliver() is queued and has not run yet
  std::optional<Snapshot> snapshot;
  std::vector<Event> events;
  QVector<DriveSample> samples;
  std::vector<std::pair<Command, CommandResult>> done;
  std::vector<RunSummary> runs;
  // The built-in simulated drives (drive(i): the trolleys, then any hoists), kept across
  // controllers while their settings stay.
  std::array<std::shared_ptr<DriveModel>, 4> models;
  std::array<std::string, 4> model_cfg;
  // With simulated hoist drives: how their positions give the ropes (the drives file's).
  std::optional<std::array<RopeMapping, 2>> hoist_ropes;
  // The crane behind the models, kept (through their hooks) while they are and the plant
  // stays; remade when any model or the plant is.
  std::array<std::weak_ptr<DriveModel>, 4> crane_models;
  SimPlant plant;
  std::string plant_key;                // of `plant`
  std::string crane_plant_key;          // of the plant the current crane was made with
  std::optional<DriveFactory> factory;  // one per controller, so two RTU drives share a bus

  void post_locked() {
    if (posted || !target) return;
    posted = true;
    DriveAdapter* t = target;
    QMetaObject::invokeMethod(
        t, [t] { t->deliver(); }, Qt::QueuedConnection);
  }
};

// Called on the controller thread: files what it gets and asks for one deliver() on the GUI
// thread. Never blocks beyond the inbox mutex, never touches the adapter itself.
class DriveAdapter::Observer : public ControllerObserver {
 public:
  Observer(std::shared_ptr<Shared> s, std::uint64_t epoch) : s_(std::move(s)), epoch_(epoch) {}

  void on_event(const Event& e) override {
    const std::lock_guard lock(s_->mu);
    if (s_->epoch != epoch_) return;
    if (s_->events.size() < kMaxEvents) s_->events.push_back(e);
    s_->post_locked();
  }
  void on_snapshot(const Snapshot& snap) override {
    const std::lock_guard lock(s_->mu);
    if (s_->epoch != epoch_) return;
    s_->snapshot = snap;
    if (drivers::trolleys_may_move(snap.state) && s_->samples.size() < kMaxInbox) {
      DriveSample d;
      d.t_s = snap.plan_time_s;
      for (std::size_t i = 0; i < 2; ++i) {
        d.commanded_m[i] = snap.drives[i].commanded_position_m;
        d.actual_m[i] = snap.drives[i].actual_position_m;
      }
      d.spacing_error_m = snap.spacing_error_m;
      for (std::size_t i = 0; i < 2; ++i) {
        if (snap.drives[i].theta_meas_deg) d.theta_meas_deg[i] = *snap.drives[i].theta_meas_deg;
        if (snap.drives[i].hook_load_n) d.hook_load_n[i] = *snap.drives[i].hook_load_n;
        d.actual_speed_m_s[i] = snap.drives[i].actual_velocity_m_s;
        if (const auto& ref = snap.drives[i].speed_reference_m_s) d.speed_reference_m_s[i] = *ref;
      }
      s_->samples.push_back(d);
    }
    s_->post_locked();
  }
  void on_command_done(Command c, const CommandResult& r) override {
    const std::lock_guard lock(s_->mu);
    if (s_->epoch != epoch_) return;
    s_->done.emplace_back(c, r);
    s_->post_locked();
  }
  void on_run_done(const RunSummary& r) override {
    const std::lock_guard lock(s_->mu);
    if (s_->epoch != epoch_) return;
    s_->runs.push_back(r);
    s_->post_locked();
  }

 private:
  std::shared_ptr<Shared> s_;
  std::uint64_t epoch_;
};

DriveAdapter::DriveAdapter(QObject* parent)
    : QObject(parent),
      cfg_(default_sim_config()),
      shared_(std::make_shared<Shared>()),
      log_dir_(defaultRunLogDirectory()),
      start_checks_(new BackgroundJob(this)),
      jog_limits_(new BackgroundJob(this)) {
  qRegisterMetaType<DriveSample>();
  qRegisterMetaType<QVector<DriveSample>>();
  qRegisterMetaType<Snapshot>();
  qRegisterMetaType<Event>();
  qRegisterMetaType<RunSummary>();
  qRegisterMetaType<MotionPlan>();
  qRegisterMetaType<ControllerState>();
  qRegisterMetaType<StopReason>();
  const std::lock_guard lock(shared_->mu);
  shared_->target = this;
}

// A verdict or a jog limit still being computed never reaches this object: its lane drops it.
DriveAdapter::~DriveAdapter() {
  {
    const std::lock_guard lock(shared_->mu);
    shared_->target = nullptr;
  }
  dropController(false);
}

QString DriveAdapter::defaultRunLogDirectory() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
         QStringLiteral("/runs");
}

bool DriveAdapter::stopLatched() const {
  // estop_latched implies stop_latched; both are read so neither alone can be missed.
  return carry_latch_ || snapshot_.stop_latched || snapshot_.estop_latched;
}

Permission DriveAdapter::permission(Command c) const {
  return allowed(snapshot_.state, stopLatched(), c);
}

DriveAdapter::JogPermission DriveAdapter::jogPermission() const {
  const Permission p = permission(Command::Jog);
  if (!p.ok) return {false, permission_text(p.why)};
  if (shaper_pending_) return {false, shaperPendingText()};
  if (!no_jog_.empty()) return {false, driver_text(no_jog_)};
  return {true, {}};
}

bool DriveAdapter::refuse(Command c) {
  const Permission p = permission(c);
  if (p.ok) return false;
  emit message(tr("%1 refused: %2").arg(command_name(c), permission_text(p.why)), true);
  emit commandFinished(QString::fromLatin1(to_string(c)), false, QString::fromStdString(p.why));
  return true;
}

bool DriveAdapter::setDrivesConfig(const DrivesConfig& cfg, QString* error) {
  if (controller_ && snapshot_.state != ControllerState::Disconnected) {
    if (error) *error = tr("Disconnect the drives before changing their settings.");
    return false;
  }
  cfg_ = cfg;
  if (controller_ && to_json_text(cfg_) != controller_cfg_) {
    // Different drives: a new controller at the next connect. What the old one latched is not
    // forgotten with it.
    if (stopLatched()) {
      carry_latch_ = true;
      carried_why_ =
          snapshot_.stop_text.empty()
              ? drivers::Text(drivers::texts::kCarriedLatch)
              : drivers::Text(drivers::texts::kCarriedLatchBecause, {snapshot_.stop_text});
    }
    dropController(true);
  }
  return true;
}

void DriveAdapter::dropController(bool notify) {
  if (!controller_) return;
  controller_->set_observer(nullptr);
  {
    const std::lock_guard lock(shared_->mu);
    ++shared_->epoch;  // anything the old observer still files is dropped
    shared_->snapshot.reset();
    shared_->events.clear();
    shared_->samples.clear();
    shared_->done.clear();
    shared_->runs.clear();
    // Links made by the factory belong to the old controller's io_context: they go first.
    shared_->factory.reset();
  }
  controller_.reset();
  controller_cfg_.clear();
  snapshot_ = Snapshot{};
  // A plan being checked for the old controller is never sent to the new one.
  start_checks_->cancel();
  const bool was_pending = std::exchange(start_pending_, false);
  if (!notify) return;
  if (was_pending)
    refuseRun(drivers::Text(
        tr("the drive settings changed while the plan was being checked").toStdString()));
  emit stateChanged(snapshot_);
  emit controllerStateChanged(snapshot_.state);
}

bool DriveAdapter::ensureController() {
  if (controller_) return true;
  ControllerOptions opt;
  if (!log_dir_.isEmpty()) {
    QDir().mkpath(log_dir_);
    live_log_ = QDir(log_dir_).filePath(
        QStringLiteral("in-progress-%1.csv").arg(QCoreApplication::applicationPid()));
    opt.log_path = QDir::toNativeSeparators(live_log_).toStdString();
  }
  renewSimRigIfChanged();
  opt.make_drive = driveMaker(shared_);
  std::uint64_t epoch = 0;
  {
    const std::lock_guard lock(shared_->mu);
    epoch = ++shared_->epoch;
  }
  try {
    controller_ = std::make_unique<DualDriveController>(cfg_, std::move(opt));
  } catch (const std::exception& e) {
    const QString why = QString::fromStdString(e.what());
    emit message(tr("Drive settings refused: %1").arg(why), true);
    return false;
  }
  controller_cfg_ = to_json_text(cfg_);
  applyShaper();
  controller_->set_observer(std::make_shared<Observer>(shared_, epoch));
  carryLatchOver();
  return true;
}

// The built-in trolleys are one rig: a model made for other settings (another spacing, say)
// means a new rig, both trolleys at their initial positions, not one kept and one new.
void DriveAdapter::renewSimRigIfChanged() {
  const std::lock_guard lock(shared_->mu);
  bool same = true, any = false;
  for (int k = 0; k < cfg_.drive_count(); ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (cfg_.drive(k).transport != Transport::Sim) continue;
    any = any || shared_->models[i];
    same = same && shared_->models[i] && shared_->model_cfg[i] == model_fingerprint(cfg_.drive(k));
  }
  std::optional<std::array<RopeMapping, 2>> ropes;
  if (cfg_.hoists)
    ropes = std::array<RopeMapping, 2>{(*cfg_.hoists)[0].rope, (*cfg_.hoists)[1].rope};
  same = same && ropes == shared_->hoist_ropes;
  shared_->hoist_ropes = ropes;
  if (!same) {
    shared_->models = {};
    shared_->model_cfg = {};
    if (any) {
      QMetaObject::invokeMethod(
          this,
          [this, x1 = cfg_.drives[0].sim.initial_position_m,
           x2 = cfg_.drives[1].sim.initial_position_m] {
            emit message(tr("New simulated rig for the new settings: trolley 1 at %1 m, "
                            "trolley 2 at %2 m.")
                             .arg(x1)
                             .arg(x2),
                         false);
          },
          Qt::QueuedConnection);
    }
  }
}

// The controller thread builds the drives through this hook; it captures only the shared
// block, never `this`, so nothing on that thread outlives or races this QObject.
// One crane behind the simulated drives once every one it hangs from has its model: the two
// trolleys, and with simulated hoist drives both hoists too (the ropes then follow them).
// Under sh.mu.
void DriveAdapter::bindSimCrane(Shared& sh) {
  const auto& m = sh.models;
  const std::size_t n = sh.hoist_ropes ? 4 : 2;
  bool changed = sh.crane_plant_key != sh.plant_key;
  for (std::size_t i = 0; i < n; ++i) {
    if (!m[i]) return;
    changed = changed || sh.crane_models[i].lock() != m[i];
  }
  if (!changed) return;
  if (sh.hoist_ropes)
    SimulatedCrane::bind(sh.plant, m[0], m[1], {{m[2], m[3]}, *sh.hoist_ropes});
  else
    SimulatedCrane::bind(sh.plant, m[0], m[1]);
  sh.crane_models = {};
  for (std::size_t i = 0; i < n; ++i) sh.crane_models[i] = m[i];
  sh.crane_plant_key = sh.plant_key;
}

DriveAdapter::DriveMaker DriveAdapter::driveMaker(std::weak_ptr<Shared> weak) {
  return [weak](int index, const DriveConfig& dc,
                boost::asio::io_context& io) -> std::shared_ptr<TrolleyDrive> {
    auto sh = weak.lock();
    if (dc.transport == Transport::Sim) {
      std::shared_ptr<DriveModel> model;
      if (sh) {
        const std::lock_guard lock(sh->mu);
        const auto i = static_cast<std::size_t>(index);
        const std::string fp = model_fingerprint(dc);
        if (!sh->models[i] || sh->model_cfg[i] != fp) {
          sh->models[i] = std::make_shared<DriveModel>(dc.sim, dc.registers, dc.profile);
          sh->model_cfg[i] = fp;
        }
        model = sh->models[i];
        bindSimCrane(*sh);
      }
      return std::make_shared<SimulatedDrive>(io.get_executor(), dc, model);
    }
    if (!sh) return DriveFactory(io.get_executor()).make(dc);
    const std::lock_guard lock(sh->mu);
    if (!sh->factory) sh->factory.emplace(io.get_executor());
    return sh->factory->make(dc);
  };
}

void DriveAdapter::carryLatchOver() {
  if (!carry_latch_) return;
  // estop() latches in every state, also with nothing connected: the next connect is
  // Stopped and arming waits for a fault reset, as it would have with the old controller.
  controller_->estop(carried_why_);
  carry_latch_ = false;
  emit message(tr("New drive settings: %1 is carried over; fault reset after connecting.")
                   .arg(driver_text(carried_why_)),
               true);
}

std::vector<Violation> DriveAdapter::checkPlan(const CheckedPlan& plan) const {
  if (controller_) return controller_->check_plan(plan);
  return plan.violations();
}

namespace {
// One text per plant: what a rebuilt crane would differ in.
std::string plant_key(const SimPlant& p) {
  std::string k;
  for (const ParamInfo& info : crane_param_table())
    k += std::to_string(get_param(p.crane, info.key)) + ";";
  k += std::to_string(p.options.swing_damping) + ";" + std::to_string(p.sensor_noise_deg) + ";" +
       std::to_string(p.sensor_bias_deg) + ";" + std::to_string(p.seed);
  return k;
}
}  // namespace

void DriveAdapter::setSimPlant(const SimPlant& plant) {
  require_valid(plant);
  plant_ = plant;
  const std::string key = plant_key(plant);
  const std::lock_guard lock(shared_->mu);
  // Read by the controller thread when it builds the drives, i.e. at the next connect.
  shared_->plant = plant;
  shared_->plant_key = key;
}

std::shared_ptr<DriveModel> DriveAdapter::simModel(int drive) const {
  // The hoists' models are in the shared state as the trolleys' are, with hoist drives only.
  if (drive < 0 || drive >= cfg_.drive_count()) return nullptr;
  const auto i = static_cast<std::size_t>(drive);
  const DriveConfig& dc = cfg_.drive(drive);
  if (dc.transport != Transport::Sim) return nullptr;
  const std::lock_guard lock(shared_->mu);
  // A model made for other settings is not the drive the next connect will talk to.
  if (shared_->model_cfg[i] != model_fingerprint(dc)) return nullptr;
  return shared_->models[i];
}

namespace {
// The drive as the studio names it everywhere: trolley 1 or 2, hoist 1 or 2.
QString sim_drive_name(int drive) {
  return driver_text(drivers::Text::drive(drive, {}));
}
}  // namespace

bool DriveAdapter::injectFault(int drive, std::uint16_t code) {
  auto m = simModel(drive);
  if (!m) {
    emit message(
        tr("No fault injected: %1 is not a connected simulated drive.").arg(sim_drive_name(drive)),
        true);
    return false;
  }
  m->inject_fault(sim_clock_now(), code);
  emit message(tr("Simulator: fault 0x%1 injected on %2.")
                   .arg(code, 4, 16, QLatin1Char('0'))
                   .arg(sim_drive_name(drive)),
               false);
  return true;
}

bool DriveAdapter::dropLink(int drive) {
  return switchOnSimulated(
      drive, &drivers::DriveModel::set_link_dropped,
      tr("Simulator: %1's link dropped (it stops answering).").arg(sim_drive_name(drive)));
}

bool DriveAdapter::stall(int drive) {
  return switchOnSimulated(
      drive, &drivers::DriveModel::set_stalled,
      tr("Simulator: %1 stalled (blocked, no fault raised).").arg(sim_drive_name(drive)));
}

bool DriveAdapter::switchOnSimulated(int drive, void (drivers::DriveModel::*set)(bool),
                                     const QString& done) {
  auto m = simModel(drive);
  if (!m) {
    emit message(tr("Refused: %1 is not a connected simulated drive.").arg(sim_drive_name(drive)),
                 true);
    return false;
  }
  ((*m).*set)(true);
  emit message(done, false);
  return true;
}

void DriveAdapter::connectDrives() {
  if (refuse(Command::Connect) || !ensureController()) return;
  // A dropped link of a simulated drive is a fault of the session that saw it, not of the
  // trolley: reconnecting picks the wire up again.
  for (int i = 0; i < cfg_.drive_count(); ++i) {
    if (auto m = simModel(i)) m->set_link_dropped(false);
  }
  emit message(tr("Connecting both drives…"), false);
  controller_->connect();
}

void DriveAdapter::disconnectDrives() {
  if (!controller_ || refuse(Command::Disconnect)) return;
  controller_->disconnect();
}

void DriveAdapter::arm() {
  if (refuse(Command::Arm)) return;
  if (!snapshot_.not_ready_to_arm.empty()) {
    const QString why = driver_text(snapshot_.not_ready_text);
    emit message(tr("Arm refused: %1").arg(why), true);
    emit commandFinished(QString::fromLatin1(to_string(Command::Arm)), false, why);
    return;
  }
  emit message(tr("Arming both drives…"), false);
  controller_->arm();
}

void DriveAdapter::disarm() {
  if (!controller_ || refuse(Command::Disarm)) return;
  emit message(tr("Disarming both drives (no quick stop)…"), false);
  controller_->disarm();
}

bool DriveAdapter::refuseStart() {
  if (controller_ && permission(Command::Start).ok) {
    if (!shaper_pending_) return false;
    refuseRun(drivers::Text(shaperPendingText().toStdString()));
    return true;
  }
  const Permission p = permission(Command::Start);
  // The studio's own words when there is no controller: already in the operator's language.
  refuseRun(controller_ ? drivers::Text::permission(p.why)
                        : drivers::Text(tr("no drives connected").toStdString()));
  return true;
}

void DriveAdapter::refuseRun(const drivers::Text& why) {
  emit message(tr("Start refused: %1").arg(driver_text(why)), true);
  RunSummary s;
  s.stop_text = why;
  s.stop_message = s.stop_text.str();
  emit moveFinished(s);
}

void DriveAdapter::start(const MotionPlan& plan) {
  if (refuseStart()) return;
  start_pending_ = true;
  // A start still being checked is superseded by this one.
  start_checks_->submit(
      [cfg = cfg_, plan](const BackgroundJob::Context&) {
        std::pair<std::optional<CheckedPlan>, QString> verdict;
        try {
          verdict.first = admit(cfg, plan);
        } catch (const std::exception& e) {
          verdict.second = QString::fromStdString(e.what());
        }
        return verdict;
      },
      [this](std::pair<std::optional<CheckedPlan>, QString> verdict) {
        start_pending_ = false;
        if (!verdict.first) {
          refuseRun(drivers::Text(
              tr("the plan cannot be checked: %1").arg(verdict.second).toStdString()));
          return;
        }
        if (refuseStart()) return;  // the state changed while it was checked
        sendChecked(std::move(*verdict.first));
      });
}

void DriveAdapter::startChecked(CheckedPlan plan) {
  if (refuseStart()) return;
  start_checks_->cancel();  // a start still being checked is superseded by this one
  start_pending_ = false;
  sendChecked(std::move(plan));
}

void DriveAdapter::sendChecked(CheckedPlan plan) {
  {
    const std::lock_guard lock(shared_->mu);
    shared_->samples.clear();
  }
  nameRunLog();
  controller_->start(std::move(plan));
}

void DriveAdapter::nameRunLog() {
  if (live_log_.isEmpty()) return;
  QDir().mkpath(log_dir_);
  // Named when it starts, so two moves in one second still get a file each.
  const QString stamp =
      QDateTime::currentDateTime().toString(QStringLiteral("yyyy-MM-dd'T'HH-mm-ss"));
  QString name = QDir(log_dir_).filePath(stamp + QStringLiteral(".csv"));
  for (int n = 2; QFileInfo::exists(name); ++n)
    name = QDir(log_dir_).filePath(QStringLiteral("%1-%2.csv").arg(stamp).arg(n));
  next_log_ = name;
  emit message(tr("Run log: %1 (kept as %2 when the move ends)")
                   .arg(QDir::toNativeSeparators(live_log_), QDir::toNativeSeparators(next_log_)),
               false);
}

bool DriveAdapter::beginJog(bool moves) {
  if (!controller_) {
    emit message(tr("Jog refused: %1").arg(tr("no drives connected")), true);
    return false;
  }
  if (refuse(Command::Jog) || refuseWhileShaperPending(tr("Jog"))) return false;
  // A jog from Armed opens a run (and its log), as a move does; the rest only steer it.
  if (snapshot_.state == ControllerState::Armed && moves && !jog_run_) {
    jog_run_ = true;
    {
      const std::lock_guard lock(shared_->mu);
      shared_->samples.clear();
    }
    nameRunLog();
  }
  return true;
}

void DriveAdapter::jog(double command) {
  if (beginJog(command != 0.0)) controller_->jog(command);
}

void DriveAdapter::jogHoists(std::array<double, 2> command) {
  if (beginJog(command[0] != 0.0 || command[1] != 0.0)) controller_->jog_hoists(command);
}

void DriveAdapter::setShaper(const Shaper& shaper, const std::optional<CraneParams>& crane) {
  shaper_ = shaper;
  crane_ = crane;
  applyShaper();
}

void DriveAdapter::applyShaper() {
  if (!controller_) return;
  no_jog_ = drivers::Text{};
  if (!crane_) {
    jog_limits_->cancel();  // a limit still computed for an earlier crane is not wanted
    shaper_pending_ = false;
    controller_->set_shaper(shaper_);
    return;
  }
  shaper_pending_ = true;
  // A limit still computed for an earlier shaper or crane is superseded by this one.
  jog_limits_->submit(
      [cfg = cfg_, s = shaper_, c = *crane_](const BackgroundJob::Context&) {
        return drivers::jog_load_limit_for(cfg, s, c);
      },
      [this, s = shaper_, c = *crane_](const JogLoadLimit& limit) {
        if (!controller_) return;  // its controller is gone
        shaper_pending_ = false;
        no_jog_ = limit.acceleration_m_s2 > 0 ? drivers::Text{} : limit.message;
        controller_->set_shaper(s, c, limit);
      });
}

QString DriveAdapter::shaperPendingText() {
  return tr(
      "the jog and stop limits for the case's crane are still being computed; try again "
      "in a moment");
}

bool DriveAdapter::refuseWhileShaperPending(const QString& what) {
  if (!shaper_pending_) return false;
  emit message(tr("%1 refused: %2").arg(what, shaperPendingText()), true);
  return true;
}

void DriveAdapter::stop() {
  if (!controller_) {
    emit message(tr("Stop: nothing connected, nothing to stop."), false);
    return;
  }
  const ControllerState st = snapshot_.state;
  controller_->stop(drivers::texts::kStopButton);
  const bool shaped = drivers::stop_is_shaped(st);
  emit message(shaped ? tr("Stop: shaped stop of both trolleys to rest, then latched.")
                      : tr("Stop: quick stop sent to both drives."),
               false);
}

void DriveAdapter::emergencyStop() {
  const ControllerState before = snapshot_.state;
  if (!ensureController()) {
    emit message(tr("E-STOP pressed: the drive settings are invalid, so nothing is connected "
                    "and nothing can move."),
                 true);
    return;
  }
  // Before anything else, even the log line: the call only queues urgent quick stops.
  controller_->estop(drivers::texts::kEStopByOperator);
  QString what;
  if (before == ControllerState::Disconnected) {
    what =
        tr("E-STOP pressed: nothing is connected, so nothing was moving. The stop is "
           "latched: after connecting, Fault reset before arming.");
  } else if (before == ControllerState::Connecting) {
    what = tr("E-STOP pressed: connecting cancelled; the stop is latched until Fault reset.");
  } else {
    QStringList down;
    for (std::size_t i = 0; i < 2; ++i) {
      if (!snapshot_.drives[i].link_up) down << tr("trolley %1").arg(i + 1);
    }
    if (down.isEmpty()) {
      what =
          tr("E-STOP pressed by the operator: quick stop sent to both drives; arming is "
             "locked until Fault reset.");
    } else if (down.size() == 1) {
      what = tr("E-STOP pressed by the operator: quick stop sent; %1 does not answer (its link "
                "is down), its own watchdog has to stop it. Arming is locked until Fault reset.")
                 .arg(down.front());
    } else {
      what =
          tr("E-STOP pressed by the operator: neither drive answers (links down); only "
             "their own watchdogs can stop them. Arming is locked until Fault reset.");
    }
  }
  emit message(what, true);
}

void DriveAdapter::faultReset() {
  if (!controller_ || refuse(Command::FaultReset)) return;
  emit message(tr("Fault reset of both drives…"), false);
  controller_->fault_reset();
}

void DriveAdapter::deliver() {
  std::optional<Snapshot> snap;
  std::vector<Event> events;
  QVector<DriveSample> batch;
  std::vector<std::pair<Command, CommandResult>> done;
  std::vector<RunSummary> runs;
  {
    const std::lock_guard lock(shared_->mu);
    shared_->posted = false;
    snap.swap(shared_->snapshot);
    events.swap(shared_->events);
    batch.swap(shared_->samples);
    done.swap(shared_->done);
    runs.swap(shared_->runs);
  }
  for (const Event& e : events) emit driveEvent(e);
  if (snap) applySnapshot(*snap);
  if (!batch.isEmpty()) emit samples(batch);
  for (const auto& [c, r] : done) commandDone(c, r);
  for (RunSummary& r : runs) runDone(std::move(r));
}

void DriveAdapter::applySnapshot(const Snapshot& s) {
  const ControllerState before = snapshot_.state;
  snapshot_ = s;
  emit stateChanged(s);
  if (s.state != before) emit controllerStateChanged(s.state);
  const bool stoppedNow =
      s.stop_reason != StopReason::None &&
      (s.state == ControllerState::Stopping || s.state == ControllerState::Stopped);
  if (stoppedNow && !stop_reported_) {
    stop_reported_ = true;
    emit stopped(s.stop_reason, driver_text(s.stop_text));
  } else if (!stoppedNow) {
    stop_reported_ = false;
  }
}

void DriveAdapter::commandDone(Command c, const CommandResult& r) {
  QString text = driver_text(r.text);
  for (const Violation& v : r.violations) text += QLatin1String("\n  ") + violation_text(v);
  emit message(
      r.ok ? tr("%1: done.").arg(command_name(c)) : tr("%1 refused: %2").arg(command_name(c), text),
      !r.ok);
  emit commandFinished(QString::fromLatin1(to_string(c)), r.ok, text);
}

void DriveAdapter::runDone(RunSummary s) {
  jog_run_ = false;
  if (s.completed) {
    emit message(tr("Move completed: max tracking error %1 mm, max spacing error %2 mm, "
                    "%3 cycles (%4 late).")
                     .arg(s.max_tracking_error_m * 1e3, 0, 'f', 1)
                     .arg(s.max_spacing_error_m * 1e3, 0, 'f', 1)
                     .arg(s.cycles)
                     .arg(s.late_cycles),
                 false);
  } else if (!s.violations.empty()) {
    QString text = tr("Start refused by the limit check, nothing was sent:");
    for (const Violation& v : s.violations) text += QLatin1String("\n  ") + violation_text(v);
    emit message(text, true);
  } else if (s.stop_reason == StopReason::None) {
    emit message(tr("Start refused: %1").arg(driver_text(s.stop_text)), true);
  } else {
    emit message(tr("Move not completed (%1): %2")
                     .arg(stop_reason_name(s.stop_reason), driver_text(s.stop_text)),
                 true);
  }
  // The controller rewrites its log file at the next start: the finished one is kept under
  // the name it was given when the move started.
  if (!s.log_path.empty()) {
    const QString written = QString::fromStdString(s.log_path);
    QString kept = written;
    if (!next_log_.isEmpty() && QFile::rename(written, next_log_)) kept = next_log_;
    s.log_path = QDir::toNativeSeparators(kept).toStdString();
    last_log_ = kept;
    emit message(kept == written ? tr("Run log written: %1").arg(QDir::toNativeSeparators(kept))
                                 : tr("Run log kept: %1").arg(QDir::toNativeSeparators(kept)),
                 kept == written && !next_log_.isEmpty());
  }
  next_log_.clear();
  emit moveFinished(s);
}

}  // namespace dualcrane
