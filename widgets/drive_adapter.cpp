// SPDX-License-Identifier: GPL-3.0-or-later
#include "drive_adapter.hpp"

#include <boost/asio/io_context.hpp>
#include <chrono>
#include <mutex>
#include <optional>

#include "dualcrane/drivers/modbus_client.hpp"
#include "dualcrane/drivers/simulated_drive.hpp"
#include "dualcrane/params.hpp"

namespace dualcrane {

using namespace drivers;

struct DriveAdapter::Shared {
  std::mutex mu;
  QVector<DriveSample> inbox;
  std::array<std::shared_ptr<DriveModel>, 2> models;
  std::optional<DriveFactory> factory;  // one per controller, so two RTU drives share a bus
};

namespace {

// A move at 100 Hz for a minute is 6000 samples; beyond that the plot has stopped reading them.
constexpr int kMaxInbox = 20000;

bool moving(ControllerState s) {
  return s == ControllerState::Running || s == ControllerState::Stopping;
}

}  // namespace

DriveAdapter::DriveAdapter(QObject* parent)
    : QObject(parent), cfg_(default_sim_config()), shared_(std::make_shared<Shared>()) {
  qRegisterMetaType<DriveSample>();
  qRegisterMetaType<QVector<DriveSample>>();
  qRegisterMetaType<Snapshot>();
  qRegisterMetaType<Event>();
  qRegisterMetaType<RunSummary>();
  qRegisterMetaType<MotionPlan>();
  qRegisterMetaType<ControllerState>();
  qRegisterMetaType<StopReason>();
  poll_.setInterval(50);
  connect(&poll_, &QTimer::timeout, this, &DriveAdapter::poll);
  poll_.start();
}

DriveAdapter::~DriveAdapter() = default;

bool DriveAdapter::setDrivesConfig(const DrivesConfig& cfg, QString* error) {
  if (controller_ && snapshot_.state != ControllerState::Disconnected) {
    if (error) *error = tr("Disconnect the drives before changing their settings.");
    return false;
  }
  controller_.reset();
  cfg_ = cfg;
  return true;
}

bool DriveAdapter::ensureController() {
  if (controller_) return true;
  // The controller thread builds the drives through this hook; it captures only the shared
  // block, never `this`, so nothing on that thread outlives or races this QObject.
  ControllerOptions opt;
  std::weak_ptr<Shared> weak = shared_;
  {
    const std::lock_guard lock(shared_->mu);
    shared_->models = {};
    shared_->factory.reset();
  }
  opt.make_drive = [weak](int index, const DriveConfig& dc,
                          boost::asio::io_context& io) -> std::shared_ptr<TrolleyDrive> {
    auto sh = weak.lock();
    if (dc.transport == Transport::Sim) {
      auto model = std::make_shared<DriveModel>(dc.sim, dc.registers);
      if (sh) {
        const std::lock_guard lock(sh->mu);
        sh->models[static_cast<std::size_t>(index)] = model;
      }
      return std::make_shared<SimulatedDrive>(io.get_executor(), dc, model);
    }
    if (!sh) return DriveFactory(io.get_executor()).make(dc);
    const std::lock_guard lock(sh->mu);
    if (!sh->factory) sh->factory.emplace(io.get_executor());
    return sh->factory->make(dc);
  };
  try {
    controller_ = std::make_unique<DualDriveController>(cfg_, std::move(opt));
  } catch (const std::exception& e) {
    const QString why = QString::fromStdString(e.what());
    emit message(tr("Drive settings refused: %1").arg(why), true);
    emit commandFinished(QStringLiteral("connect"), false, why);
    return false;
  }
  struct SampleObserver : drivers::ControllerObserver {
    std::function<void(const Snapshot&)> f;
    void on_snapshot(const Snapshot& s) override { f(s); }
  };
  auto obs = std::make_shared<SampleObserver>();
  obs->f = [weak](const Snapshot& s) {
    if (!moving(s.state)) return;
    auto sh = weak.lock();
    if (!sh) return;
    DriveSample d;
    d.t_s = s.plan_time_s;
    for (std::size_t i = 0; i < 2; ++i) {
      d.commanded_m[i] = s.drives[i].commanded_position_m;
      d.actual_m[i] = s.drives[i].actual_position_m;
    }
    d.spacing_error_m = s.spacing_error_m;
    const std::lock_guard lock(sh->mu);
    if (sh->inbox.size() < kMaxInbox) sh->inbox.push_back(d);
  };
  controller_->set_observer(obs);
  return true;
}

std::vector<Violation> DriveAdapter::checkPlan(const MotionPlan& plan) const {
  if (controller_) return controller_->check_plan(plan);
  return drivers::check_plan(cfg_, plan);
}

std::shared_ptr<DriveModel> DriveAdapter::simModel(int drive) const {
  if (drive < 0 || drive > 1) return nullptr;
  const std::lock_guard lock(shared_->mu);
  return shared_->models[static_cast<std::size_t>(drive)];
}

bool DriveAdapter::injectFault(int drive, std::uint16_t code) {
  auto m = simModel(drive);
  if (!m) {
    emit message(
        tr("Trolley %1 is not a connected simulated drive: no fault injected.").arg(drive + 1),
        true);
    return false;
  }
  m->inject_fault(sim_clock_now(), code);
  emit message(tr("Simulator: fault 0x%1 injected on trolley %2.")
                   .arg(code, 4, 16, QLatin1Char('0'))
                   .arg(drive + 1),
               false);
  return true;
}

bool DriveAdapter::dropLink(int drive) {
  auto m = simModel(drive);
  if (!m) {
    emit message(tr("Trolley %1 is not a connected simulated drive.").arg(drive + 1), true);
    return false;
  }
  m->set_link_dropped(true);
  emit message(tr("Simulator: trolley %1's link dropped (it stops answering).").arg(drive + 1),
               false);
  return true;
}

bool DriveAdapter::stall(int drive) {
  auto m = simModel(drive);
  if (!m) {
    emit message(tr("Trolley %1 is not a connected simulated drive.").arg(drive + 1), true);
    return false;
  }
  m->set_stalled(true);
  emit message(tr("Simulator: trolley %1 stalled (blocked, no fault raised).").arg(drive + 1),
               false);
  return true;
}

void DriveAdapter::track(const QString& command, std::future<CommandResult> f) {
  pending_.push_back({command, std::move(f)});
  QTimer::singleShot(0, this, &DriveAdapter::poll);
}

void DriveAdapter::connectDrives() {
  if (!ensureController()) return;
  emit message(tr("Connecting both drives…"), false);
  track(QStringLiteral("connect"), controller_->connect());
}

void DriveAdapter::disconnectDrives() {
  if (!controller_) return;
  track(QStringLiteral("disconnect"), controller_->disconnect());
}

void DriveAdapter::arm() {
  if (!controller_) {
    emit message(tr("Arm refused: connect the drives first."), true);
    return;
  }
  emit message(tr("Arming both drives…"), false);
  track(QStringLiteral("arm"), controller_->arm());
}

void DriveAdapter::disarm() {
  if (controller_) track(QStringLiteral("disarm"), controller_->disarm());
}

void DriveAdapter::start(const MotionPlan& plan) {
  if (!controller_) {
    emit message(tr("Start refused: no drives connected."), true);
    RunSummary s;
    s.stop_message = "no drives connected";
    emit moveFinished(s);
    return;
  }
  if (run_.valid()) {
    emit message(tr("Start refused: a move is already running."), true);
    return;
  }
  {
    const std::lock_guard lock(shared_->mu);
    shared_->inbox.clear();
  }
  run_ = controller_->start(plan);
  QTimer::singleShot(0, this, &DriveAdapter::poll);
}

void DriveAdapter::stop() {
  if (!controller_) return;
  controller_->stop("operator stop (Stop button)");
  emit message(tr("Stop: quick stop sent to both drives."), false);
}

void DriveAdapter::emergencyStop() {
  if (!controller_) {
    emit message(tr("E-STOP pressed: no drives connected, nothing to stop."), true);
    return;
  }
  // Before anything else, even the log line: the call only queues urgent quick stops.
  controller_->estop("E-STOP pressed by the operator");
  emit message(tr("E-STOP pressed by the operator: quick stop sent to both drives; "
                  "arming is locked until Fault reset."),
               true);
  QTimer::singleShot(0, this, &DriveAdapter::poll);
}

void DriveAdapter::faultReset() {
  if (!controller_) return;
  track(QStringLiteral("fault reset"), controller_->fault_reset());
}

void DriveAdapter::checkFutures() {
  using namespace std::chrono_literals;
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (it->result.wait_for(0s) != std::future_status::ready) {
      ++it;
      continue;
    }
    CommandResult r;
    try {
      r = it->result.get();
    } catch (const std::exception& e) {
      r.ok = false;
      r.message = e.what();
    }
    const QString cmd = it->command;
    it = pending_.erase(it);
    QString text = QString::fromStdString(r.message);
    for (const Violation& v : r.violations)
      text += QLatin1String("\n  ") + QString::fromStdString(v.message);
    emit message(r.ok ? tr("%1: done.").arg(cmd) : tr("%1 refused: %2").arg(cmd, text), !r.ok);
    emit commandFinished(cmd, r.ok, text);
  }
  if (run_.valid() && run_.wait_for(0s) == std::future_status::ready) {
    RunSummary s;
    try {
      s = run_.get();
    } catch (const std::exception& e) {
      s.stop_reason = StopReason::Internal;
      s.stop_message = e.what();
    }
    run_ = {};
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
      for (const Violation& v : s.violations)
        text += QLatin1String("\n  ") + QString::fromStdString(v.message);
      emit message(text, true);
    } else {
      emit message(tr("Move not completed (%1): %2")
                       .arg(QString::fromLatin1(to_string(s.stop_reason)),
                            QString::fromStdString(s.stop_message)),
                   true);
    }
    emit moveFinished(s);
  }
}

void DriveAdapter::poll() {
  if (!controller_) return;
  for (const Event& e : controller_->drain_events()) emit driveEvent(e);
  const Snapshot s = controller_->snapshot();
  const ControllerState before = snapshot_.state;
  snapshot_ = s;
  QVector<DriveSample> batch;
  {
    const std::lock_guard lock(shared_->mu);
    batch.swap(shared_->inbox);
  }
  if (!batch.isEmpty()) emit samples(batch);
  emit stateChanged(s);
  if (s.state != before) emit controllerStateChanged(s.state);
  const bool stoppedNow =
      s.stop_reason != StopReason::None &&
      (s.state == ControllerState::Stopping || s.state == ControllerState::Stopped);
  if (stoppedNow && !stopReported_) {
    stopReported_ = true;
    emit stopped(s.stop_reason, QString::fromStdString(s.stop_message));
  } else if (!stoppedNow) {
    stopReported_ = false;
  }
  checkFutures();
}

}  // namespace dualcrane
