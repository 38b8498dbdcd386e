// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/drivers/controller.hpp"

#include <pthread.h>

#include <algorithm>
#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cmath>
#include <cstring>
#include <deque>
#include <mutex>
#include <thread>

#include "dualcrane/drivers/modbus_client.hpp"
#include "dualcrane/drivers/run_log.hpp"
#include "dualcrane/params.hpp"
#include "input_messages.hpp"

namespace dualcrane::drivers {

namespace asio = boost::asio;
using Clock = std::chrono::steady_clock;
using cia402::State;
using detail::number_text;

namespace {

constexpr std::size_t kMaxEvents = 10000;

std::string mm(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f mm", m * 1e3);
  return buf;
}

bool at_rest_state(State s) {
  return s != State::OperationEnabled;
}

template <class T>
std::future<T> ready_future(T v) {
  std::promise<T> p;
  p.set_value(std::move(v));
  return p.get_future();
}

}  // namespace

const char* to_string(ControllerState s) {
  switch (s) {
    case ControllerState::Disconnected:
      return "disconnected";
    case ControllerState::Connecting:
      return "connecting";
    case ControllerState::Connected:
      return "connected";
    case ControllerState::Arming:
      return "arming";
    case ControllerState::Armed:
      return "armed";
    case ControllerState::Running:
      return "running";
    case ControllerState::Stopping:
      return "stopping";
    case ControllerState::Stopped:
      return "stopped";
  }
  return "?";
}

const char* to_string(StopReason r) {
  switch (r) {
    case StopReason::None:
      return "none";
    case StopReason::OperatorStop:
      return "operator_stop";
    case StopReason::EStop:
      return "estop";
    case StopReason::DriveFault:
      return "drive_fault";
    case StopReason::DriveStateLost:
      return "drive_state_lost";
    case StopReason::ReplyTimeout:
      return "reply_timeout";
    case StopReason::LinkLost:
      return "link_lost";
    case StopReason::TrackingError:
      return "tracking_error";
    case StopReason::SpacingError:
      return "spacing_error";
    case StopReason::StopTimeout:
      return "stop_timeout";
    case StopReason::SettleTimeout:
      return "settle_timeout";
    case StopReason::LogFailed:
      return "log_failed";
    case StopReason::ForeignMaster:
      return "foreign_master";
    case StopReason::Internal:
      return "internal";
  }
  return "?";
}

const char* to_string(EventKind k) {
  switch (k) {
    case EventKind::Info:
      return "info";
    case EventKind::Warning:
      return "warning";
    case EventKind::Fault:
      return "fault";
    case EventKind::Stop:
      return "stop";
    case EventKind::StateChange:
      return "state";
    case EventKind::MoveCompleted:
      return "completed";
  }
  return "?";
}

// Everything below runs on the controller's io thread unless it says otherwise; the mutex only
// guards what other threads read (snapshot, events, callbacks).
struct DualDriveController::Impl : std::enable_shared_from_this<DualDriveController::Impl> {
  struct DriveRt {
    std::shared_ptr<TrolleyDrive> drive;
    DriveFeedback fb;
    bool have_fb = false;
    bool link_up = false;
    int missed = 0;
    int busy = 0;            // requests of the current cycle still outstanding
    bool read_done = false;  // feedback of the current cycle in (or failed)
    double cmd_x = 0, cmd_v = 0;
    // actual - commanded at the instant the drive sampled its position: on a slow bus the
    // reply comes well after the tick, and the trolley has moved on by v * delay meanwhile.
    double err = 0;
    double hold_x = 0;  // target while armed and not running
    std::uint64_t setpoint_writes = 0;
    // Quick stops sent; a read issued after the latest one shows whether the drive obeyed.
    std::uint64_t qs_epoch = 0;
    bool fb_after_qs = false;
    bool reported_silent = false;
  };

  DrivesConfig cfg;
  ControllerOptions opt;
  // Owned through a pointer so the destructor can destroy leftover handlers (which hold
  // references back to this object) before the object itself goes.
  std::unique_ptr<asio::io_context> io_holder = std::make_unique<asio::io_context>();
  asio::io_context& io = *io_holder;
  asio::executor_work_guard<asio::io_context::executor_type> work{io.get_executor()};
  std::optional<asio::steady_timer> timer_holder{std::in_place, io};
  asio::steady_timer& cycle_timer = *timer_holder;
  std::thread thread;
  Clock::time_point created = Clock::now();
  Clock::duration period;

  std::array<DriveRt, 2> d;
  ControllerState state = ControllerState::Disconnected;
  bool cycling = false;
  Clock::time_point next_tick{};
  Clock::time_point tick_time{};
  std::uint64_t total_cycles = 0;
  double lateness_ms = 0;

  // The move.
  std::optional<MotionPlan> plan;
  Clock::time_point plan_t0{};
  std::uint64_t k = 0;  // cycle index in the move
  std::uint64_t run_cycles = 0, late_cycles = 0;
  double plan_t = 0;
  double max_track = 0, max_spacing = 0, spacing_err = 0;
  bool plan_done = false;
  Clock::time_point settle_deadline{}, stop_deadline{};
  std::optional<std::promise<RunSummary>> run_promise;
  StopReason stop_reason = StopReason::None;
  std::string stop_message;
  bool estop_latched = false;
  RunLog log;
  bool logging = false;
  std::string row_events;
  bool cycle_late = false;

  // Shared with other threads.
  mutable std::mutex mu;
  Snapshot snap;
  std::deque<Event> pending_events, all_events;
  std::shared_ptr<ControllerObserver> observer;

  Impl(DrivesConfig c, ControllerOptions o) : cfg(std::move(c)), opt(std::move(o)) {
    period = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double, std::milli>(cfg.cycle_period_ms));
    for (int i = 0; i < 2; ++i) {
      auto& dc = cfg.drives[static_cast<std::size_t>(i)];
      // Resolve "auto" once so every transport applies the same deadline.
      dc.reply_timeout_ms = cfg.reply_timeout_s(i) * 1e3;
      snap.drives[static_cast<std::size_t>(i)].name = dc.name;
    }
  }

  double now_s() const { return std::chrono::duration<double>(Clock::now() - created).count(); }

  // ---- reporting --------------------------------------------------------------------------
  void emit(EventKind kind, int drive, const std::string& msg) {
    Event e{now_s(), kind, drive, msg};
    if (!row_events.empty()) row_events += "; ";
    row_events += std::string(to_string(kind)) + ": " + msg;
    std::shared_ptr<ControllerObserver> cb;
    {
      std::lock_guard lk(mu);
      pending_events.push_back(e);
      all_events.push_back(e);
      while (pending_events.size() > kMaxEvents) pending_events.pop_front();
      while (all_events.size() > kMaxEvents) all_events.pop_front();
      cb = observer;
    }
    if (cb) cb->on_event(e);
  }

  void set_state(ControllerState s) {
    if (s == state) return;
    state = s;
    emit(EventKind::StateChange, -1, std::string("controller ") + to_string(s));
    publish();
  }

  void publish() {
    Snapshot s;
    s.state = state;
    for (std::size_t i = 0; i < 2; ++i) {
      auto& o = s.drives[i];
      const auto& r = d[i];
      o.name = cfg.drives[i].name;
      o.link_up = r.link_up;
      o.status_word = r.fb.status_word;
      o.state = r.have_fb ? r.fb.state : State::Unknown;
      o.state_text = r.have_fb ? cia402::describe_status(r.fb.status_word) : "no reply yet";
      o.fault_code = r.fb.fault_code;
      o.fault_text = cia402::fault_code_name(r.fb.fault_code);
      o.commanded_position_m = r.cmd_x;
      o.commanded_velocity_m_s = r.cmd_v;
      o.actual_position_m = r.fb.position_m;
      o.actual_velocity_m_s = r.fb.velocity_m_s;
      o.tracking_error_m = r.err;
      o.missed_replies = r.missed;
      o.setpoint_writes = r.setpoint_writes;
    }
    s.plan_time_s = plan_t;
    s.plan_duration_s = plan ? plan->duration_s() : 0;
    s.spacing_error_m = spacing_err;
    s.max_tracking_error_m = max_track;
    s.max_spacing_error_m = max_spacing;
    s.cycles = run_cycles;
    s.late_cycles = late_cycles;
    s.stop_reason = stop_reason;
    s.stop_message = stop_message;
    s.estop_latched = estop_latched;
    s.cycle_lateness_ms = lateness_ms;
    s.total_cycles = total_cycles;
    std::shared_ptr<ControllerObserver> cb;
    {
      std::lock_guard lk(mu);
      snap = s;
      cb = observer;
    }
    if (cb) cb->on_snapshot(s);
  }

  bool moving_states() const {
    return state == ControllerState::Armed || state == ControllerState::Running ||
           state == ControllerState::Stopping;
  }

  // ---- cycle ------------------------------------------------------------------------------
  void start_cycling() {
    if (cycling) return;
    cycling = true;
    next_tick = Clock::now() + period;
    schedule();
  }

  void schedule() {
    auto self = shared_from_this();
    cycle_timer.expires_at(next_tick);
    cycle_timer.async_wait([self](const boost::system::error_code& ec) {
      if (ec || !self->cycling) return;
      self->tick();
    });
  }

  void tick() {
    const auto now = Clock::now();
    tick_time = now;
    lateness_ms = std::chrono::duration<double, std::milli>(now - next_tick).count();
    const auto scheduled = next_tick;
    // One clock for both drives and for the plan: the schedule is absolute, so lateness never
    // accumulates into drift; a whole missed period is skipped rather than sent in a burst.
    next_tick += period;
    std::uint64_t skipped = 0;
    while (next_tick <= now) {
      next_tick += period;
      ++skipped;
    }
    ++total_cycles;
    const bool late_wake = lateness_ms > std::max(1.0, 0.1 * cfg.cycle_period_ms);

    // The previous cycle goes to the log before this one starts.
    if (logging && (state == ControllerState::Running || state == ControllerState::Stopping)) {
      write_row();
    }
    cycle_late = late_wake || skipped > 0 || d[0].busy > 0 || d[1].busy > 0;

    if (state == ControllerState::Running) {
      k = static_cast<std::uint64_t>(
              std::llround(std::chrono::duration<double>(scheduled - plan_t0).count() /
                           (cfg.cycle_period_s()))) +
          skipped;
      // The setpoint is for the instant it is sent: a cycle that wakes late commands where the
      // trolleys should be now, not where they should have been, which the drives (extrapolating
      // the last setpoint meanwhile) already are.
      plan_t = std::max(0.0, std::chrono::duration<double>(now - plan_t0).count());
      ++run_cycles;
      if (cycle_late) ++late_cycles;
      for (int i = 0; i < 2; ++i) {
        auto& r = d[static_cast<std::size_t>(i)];
        r.cmd_x = plan->commanded_position(i, plan_t);
        r.cmd_v = plan_t >= plan->duration_s() ? 0.0 : plan->commanded_velocity(i, plan_t);
      }
    } else if (state == ControllerState::Armed) {
      for (auto& r : d) {
        r.cmd_x = r.hold_x;
        r.cmd_v = 0;
      }
    } else if (state == ControllerState::Stopping) {
      ++run_cycles;
      // The log's clock keeps running through the stop; the commanded positions stay frozen.
      plan_t = std::max(0.0, std::chrono::duration<double>(now - plan_t0).count());
      if (Clock::now() >= stop_deadline) finish_stop(true);
    }

    const bool write = state == ControllerState::Armed || state == ControllerState::Running;
    // Setpoints of both drives first, back to back, then both reads: the two writes leave
    // within microseconds of each other on separate links, and first on a shared bus.
    if (write) {
      for (int i = 0; i < 2; ++i) send_setpoint(i);
    }
    for (int i = 0; i < 2; ++i) {
      auto& r = d[static_cast<std::size_t>(i)];
      if (state == ControllerState::Stopping && r.fb_after_qs &&
          r.fb.state == State::OperationEnabled && r.link_up) {
        // The drive answered after the quick stop and is still enabled: say it again.
        ++r.qs_epoch;
        r.fb_after_qs = false;
        r.drive->async_quick_stop([](const DriveResult&) {});
      }
      send_read(i);
    }
    publish();
    if (cycling) schedule();
  }

  double expected_position(int i) const {
    const auto& r = d[static_cast<std::size_t>(i)];
    if (state != ControllerState::Running || !plan) return r.cmd_x;
    const double since_tick = std::chrono::duration<double>(Clock::now() - tick_time).count();
    return plan->commanded_position(i, std::min(plan_t + since_tick, plan->duration_s()));
  }

  void send_setpoint(int i) {
    auto& r = d[static_cast<std::size_t>(i)];
    if (!r.link_up || r.busy > 0) return;
    ++r.busy;
    auto self = shared_from_this();
    r.drive->async_write_setpoint(r.cmd_x, r.cmd_v, [self, i](const DriveResult& res) {
      auto& rr = self->d[static_cast<std::size_t>(i)];
      --rr.busy;
      if (res.ok()) {
        ++rr.setpoint_writes;
      } else {
        self->on_failure(i, res, false);
      }
    });
  }

  void send_read(int i) {
    auto& r = d[static_cast<std::size_t>(i)];
    if (!r.link_up) return;
    // A read still outstanding from an earlier cycle: do not pile up more behind it.
    if (r.busy > 1 || (r.busy == 1 && !r.read_done)) return;
    r.read_done = false;
    ++r.busy;
    auto self = shared_from_this();
    const auto epoch = r.qs_epoch;
    r.drive->async_read_feedback([self, i, epoch](const DriveResult& res, const DriveFeedback& fb) {
      auto& rr = self->d[static_cast<std::size_t>(i)];
      --rr.busy;
      rr.read_done = true;
      if (!res.ok()) return self->on_failure(i, res, true);
      if (epoch == rr.qs_epoch) rr.fb_after_qs = true;
      if (rr.missed >= self->cfg.missed_reply_cycles) {
        self->emit(EventKind::Info, i, rr.drive->name() + " answers again");
      }
      rr.missed = 0;
      rr.reported_silent = false;
      rr.fb = fb;
      rr.have_fb = true;
      rr.err = fb.position_m - self->expected_position(i);
      self->on_feedback(i);
    });
  }

  void on_failure(int i, const DriveResult& res, bool is_read) {
    auto& r = d[static_cast<std::size_t>(i)];
    const std::string who = r.drive->name();
    const bool active = state == ControllerState::Armed || state == ControllerState::Running;
    if (res.code == DriveErrc::Cancelled) return;
    if (res.code == DriveErrc::LinkDown || res.code == DriveErrc::NotConnected) {
      if (r.link_up) {
        r.link_up = false;
        emit(EventKind::Fault, i, who + ": link lost (" + res.message + ")");
        if (moving_states() || state == ControllerState::Arming) {
          trigger_stop(StopReason::LinkLost, who + ": link lost: " + res.message, i);
        }
        // Nothing reconnects by itself: the operator asks for it with connect().
        if (state == ControllerState::Stopping) check_stopped();
      }
      return;
    }
    if (!is_read) {
      // A late write shows up as a late read of the same cycle; count cycles once, by reads.
      if (res.code == DriveErrc::Timeout) return;
      emit(EventKind::Warning, i, who + ": setpoint write failed: " + res.message);
      if (active) {
        trigger_stop(StopReason::DriveFault, who + " rejected the setpoint: " + res.message, i);
      }
      return;
    }
    ++r.missed;
    if (res.code != DriveErrc::Timeout) emit(EventKind::Warning, i, who + ": " + res.message);
    if (r.missed < cfg.missed_reply_cycles) return;
    if (!r.reported_silent) {
      r.reported_silent = true;
      emit(EventKind::Fault, i,
           who + ": no valid reply for " + std::to_string(r.missed) +
               " cycles (missed_reply_cycles = " + std::to_string(cfg.missed_reply_cycles) + ")");
    }
    if (active) {
      trigger_stop(StopReason::ReplyTimeout,
                   who + " missed its reply deadline (" +
                       number_text(cfg.reply_timeout_s(i) * 1e3) + " ms) in " +
                       std::to_string(r.missed) +
                       " consecutive cycles (allowed: fewer than missed_reply_cycles = " +
                       std::to_string(cfg.missed_reply_cycles) + "); last: " + res.message,
                   i);
    }
    if (state == ControllerState::Stopping) check_stopped();
  }

  void on_feedback(int i) {
    auto& r = d[static_cast<std::size_t>(i)];
    const std::string who = r.drive->name();
    const auto& fb = r.fb;
    const bool active = state == ControllerState::Armed || state == ControllerState::Running;
    if (fb.state == State::Fault || fb.state == State::FaultReactionActive) {
      if (active) {
        trigger_stop(StopReason::DriveFault,
                     who + " reports fault " + cia402::fault_code_name(fb.fault_code) +
                         " (status " + cia402::describe_status(fb.status_word) + ")",
                     i);
      }
    } else if (active && fb.state != State::OperationEnabled) {
      trigger_stop(StopReason::DriveStateLost,
                   who + " left operation enabled on its own: status " +
                       cia402::describe_status(fb.status_word),
                   i);
    }
    if (state == ControllerState::Running || state == ControllerState::Armed) {
      const double err = r.err;
      const double lim = cfg.drives[static_cast<std::size_t>(i)].limits.tracking_error_limit_m;
      if (state == ControllerState::Running) max_track = std::max(max_track, std::fabs(err));
      if (std::fabs(err) > lim) {
        trigger_stop(StopReason::TrackingError,
                     who + ": tracking error " + mm(err) + " (actual " +
                         number_text(fb.position_m) + " m, commanded " + number_text(r.cmd_x) +
                         " m) exceeds drives[" + std::to_string(i) +
                         "].limits.tracking_error_limit_m = " + mm(lim),
                     i);
      }
    }
    if (d[0].read_done && d[1].read_done && d[0].have_fb && d[1].have_fb) on_both_read();
    if (state == ControllerState::Stopping) check_stopped();
  }

  void on_both_read() {
    const double act = d[1].fb.position_m - d[0].fb.position_m;
    // (x2 - x1) - (x2_cmd - x1_cmd), each side at its own sampling instant.
    spacing_err = d[1].err - d[0].err;
    if (state != ControllerState::Running && state != ControllerState::Armed) return;
    if (state == ControllerState::Running)
      max_spacing = std::max(max_spacing, std::fabs(spacing_err));
    if (std::fabs(spacing_err) > cfg.spacing_error_limit_m) {
      trigger_stop(StopReason::SpacingError,
                   "spacing error (x2 - x1) - (x2_cmd - x1_cmd) = " + mm(spacing_err) +
                       " (x2 - x1 = " + number_text(act) +
                       " m) exceeds spacing_error_limit_m = " + mm(cfg.spacing_error_limit_m),
                   -1);
      return;
    }
    if (state == ControllerState::Running) check_completed();
  }

  void check_completed() {
    if (plan_t < plan->duration_s()) return;
    if (!plan_done) {
      plan_done = true;
      settle_deadline =
          Clock::now() + std::chrono::milliseconds(static_cast<long long>(cfg.settle_timeout_ms));
    }
    bool settled = true;
    for (std::size_t i = 0; i < 2; ++i) {
      settled = settled && std::fabs(d[i].fb.velocity_m_s) <= cfg.standstill_speed_m_s &&
                std::fabs(d[i].fb.position_m - d[i].cmd_x) <=
                    std::min(cfg.drives[i].limits.tracking_error_limit_m, 0.005);
    }
    if (settled) {
      for (auto& r : d) r.hold_x = r.cmd_x;
      if (logging) write_row();
      emit(EventKind::MoveCompleted, -1,
           "move completed in " + number_text(std::round(plan_t * 1000) / 1000) +
               " s; max tracking error " + mm(max_track) + ", max spacing error " +
               mm(max_spacing));
      set_state(ControllerState::Armed);
      finish_run(true);
      return;
    }
    if (Clock::now() >= settle_deadline) {
      trigger_stop(StopReason::SettleTimeout,
                   "the trolleys did not come to rest at their end positions within "
                   "settle_timeout_ms = " +
                       number_text(cfg.settle_timeout_ms) + " ms",
                   -1);
    }
  }

  // ---- stopping ---------------------------------------------------------------------------
  void trigger_stop(StopReason reason, const std::string& message, int drive) {
    if (state == ControllerState::Stopping || state == ControllerState::Stopped) {
      if (reason == StopReason::EStop) estop_latched = true;
      return;
    }
    const bool was_moving = moving_states() || state == ControllerState::Arming;
    if (reason == StopReason::EStop) estop_latched = true;
    // Both trolleys, always, whichever one misbehaved: a tandem lift cannot continue on one.
    for (auto& r : d) {
      ++r.qs_epoch;
      r.fb_after_qs = false;
      if (r.link_up) r.drive->async_quick_stop([](const DriveResult&) {});
    }
    emit(EventKind::Stop, drive,
         std::string("quick stop of both trolleys (") + to_string(reason) + "): " + message);
    if (!was_moving) {
      publish();
      return;
    }
    stop_reason = reason;
    stop_message = message;
    stop_deadline =
        Clock::now() + std::chrono::milliseconds(static_cast<long long>(cfg.stop_timeout_ms));
    set_state(ControllerState::Stopping);
    if (logging) log.sync();
    check_stopped();
  }

  void check_stopped() {
    if (state != ControllerState::Stopping) return;
    for (std::size_t i = 0; i < 2; ++i) {
      const auto& r = d[i];
      // A drive we cannot hear from is left to its own watchdog; waiting longer helps nobody.
      const bool unreachable = !r.link_up || r.missed >= cfg.missed_reply_cycles;
      if (unreachable) continue;
      if (!r.have_fb || !r.read_done) return;
      if (!at_rest_state(r.fb.state) || std::fabs(r.fb.velocity_m_s) > cfg.standstill_speed_m_s)
        return;
    }
    finish_stop(false);
  }

  void finish_stop(bool timed_out) {
    if (state != ControllerState::Stopping) return;
    if (timed_out) {
      emit(EventKind::Warning, -1,
           "standstill of both trolleys not confirmed within stop_timeout_ms = " +
               number_text(cfg.stop_timeout_ms) + " ms");
    }
    for (std::size_t i = 0; i < 2; ++i) {
      if (!d[i].link_up || d[i].missed >= cfg.missed_reply_cycles) {
        emit(EventKind::Warning, static_cast<int>(i),
             d[i].drive->name() +
                 ": standstill not confirmed (no reply); relying on its "
                 "communication-loss watchdog");
      }
    }
    if (logging) write_row();
    set_state(ControllerState::Stopped);
    finish_run(false);
  }

  void finish_run(bool completed) {
    if (logging) {
      log.sync();
    }
    if (!run_promise) return;
    RunSummary s;
    s.completed = completed;
    s.stop_reason = completed ? StopReason::None : stop_reason;
    s.stop_message = completed ? "" : stop_message;
    s.max_tracking_error_m = max_track;
    s.max_spacing_error_m = max_spacing;
    s.cycles = run_cycles;
    s.late_cycles = late_cycles;
    s.log_path = logging ? log.path() : "";
    if (logging) {
      log.close();
      logging = false;
    }
    auto p = std::move(*run_promise);
    run_promise.reset();
    publish();
    p.set_value(s);
  }

  void write_row() {
    LogRow row;
    row.t_s = plan_t;
    row.cycle = run_cycles;
    for (std::size_t i = 0; i < 2; ++i) {
      row.cmd_m[i] = d[i].cmd_x;
      row.act_m[i] = d[i].fb.position_m;
      row.cmd_v_m_s[i] = d[i].cmd_v;
      row.act_v_m_s[i] = d[i].fb.velocity_m_s;
      row.status[i] = d[i].fb.status_word;
    }
    row.spacing_error_m = spacing_err;
    row.late = cycle_late;
    row.events = std::move(row_events);
    row_events.clear();
    try {
      log.write(row);
    } catch (const std::exception& e) {
      // The log must never be what stops (or fails to stop) a move.
      emit(EventKind::Warning, -1, std::string("run log: ") + e.what());
    }
  }

  // ---- commands ---------------------------------------------------------------------------
  void do_connect(std::shared_ptr<std::promise<CommandResult>> p) {
    if (state == ControllerState::Running || state == ControllerState::Arming ||
        state == ControllerState::Connecting || state == ControllerState::Stopping) {
      return p->set_value({false, std::string("cannot connect while ") + to_string(state), {}});
    }
    for (int i = 0; i < 2; ++i) {
      auto& r = d[static_cast<std::size_t>(i)];
      if (!r.drive) {
        try {
          r.drive = opt.make_drive ? opt.make_drive(i, cfg.drives[static_cast<std::size_t>(i)], io)
                                   : nullptr;
          if (!r.drive) {
            if (!factory) factory = std::make_unique<DriveFactory>(io.get_executor());
            r.drive = factory->make(cfg.drives[static_cast<std::size_t>(i)]);
          }
        } catch (const std::exception& e) {
          return p->set_value(
              {false, cfg.drives[static_cast<std::size_t>(i)].name + ": " + e.what(), {}});
        }
      }
    }
    const auto prev = state;
    if (prev == ControllerState::Disconnected) set_state(ControllerState::Connecting);
    auto self = shared_from_this();
    auto remaining = std::make_shared<int>(2);
    auto errors = std::make_shared<std::string>();
    for (int i = 0; i < 2; ++i) {
      auto& r = d[static_cast<std::size_t>(i)];
      const auto done = [self, i, remaining, errors, p, prev](const DriveResult& res) {
        auto& rr = self->d[static_cast<std::size_t>(i)];
        if (res.ok()) {
          if (!rr.link_up) self->emit(EventKind::Info, i, rr.drive->name() + ": link up");
          rr.link_up = true;
          rr.missed = 0;
          rr.read_done = rr.busy == 0;
        } else {
          *errors += (errors->empty() ? "" : "; ") + res.message;
          self->emit(EventKind::Fault, i, res.message);
        }
        if (--*remaining) return;
        const bool ok = errors->empty();
        if (prev == ControllerState::Disconnected) {
          self->set_state(ok ? ControllerState::Connected : ControllerState::Disconnected);
        }
        if (ok) self->start_cycling();
        p->set_value({ok, *errors, {}});
      };
      if (r.link_up && r.drive->is_connected()) {
        asio::post(io, [done] { done({}); });
      } else {
        r.link_up = false;
        r.drive->async_connect(done);
      }
    }
  }

  void do_disconnect(std::shared_ptr<std::promise<CommandResult>> p) {
    if (moving_states() || state == ControllerState::Arming) {
      return p->set_value(
          {false,
           std::string("cannot disconnect while ") + to_string(state) + "; stop or disarm first",
           {}});
    }
    cycling = false;
    cycle_timer.cancel();
    for (auto& r : d) {
      if (r.drive) r.drive->close();
      r.link_up = false;
      r.have_fb = false;
      r.busy = 0;
    }
    set_state(ControllerState::Disconnected);
    p->set_value({true, "", {}});
  }

  void do_arm(std::shared_ptr<std::promise<CommandResult>> p) {
    if (estop_latched) {
      return p->set_value({false, "emergency stop latched: fault_reset() first", {}});
    }
    if (state == ControllerState::Stopped) {
      return p->set_value(
          {false,
           "stopped (" + std::string(to_string(stop_reason)) + "): fault_reset() first",
           {}});
    }
    if (state == ControllerState::Armed) return p->set_value({true, "already armed", {}});
    if (state != ControllerState::Connected) {
      return p->set_value({false, std::string("cannot arm while ") + to_string(state), {}});
    }
    for (const auto& r : d) {
      if (!r.link_up) return p->set_value({false, r.drive->name() + ": link is down", {}});
    }
    set_state(ControllerState::Arming);
    auto self = shared_from_this();
    auto remaining = std::make_shared<int>(2);
    auto errors = std::make_shared<std::string>();
    const auto timeout = std::chrono::milliseconds(static_cast<long long>(cfg.arm_timeout_ms));
    for (int i = 0; i < 2; ++i) {
      auto& r = d[static_cast<std::size_t>(i)];
      const auto enabled = [self, i, remaining, errors, p](const DriveResult& res) {
        if (!res.ok()) {
          *errors += (errors->empty() ? "" : "; ") + res.message;
          self->emit(EventKind::Fault, i, "arm: " + res.message);
        }
        if (--*remaining) return;
        self->arm_finished(errors->empty(), *errors, p);
      };
      const double wd = cfg.drives[static_cast<std::size_t>(i)].comm_loss_timeout_ms * 1e-3;
      r.drive->async_write_comm_timeout(wd, [self, i, timeout, enabled](const DriveResult& res) {
        if (!res.ok()) return enabled(res);
        self->d[static_cast<std::size_t>(i)].drive->async_enable(timeout, enabled);
      });
    }
  }

  // Takes drive i back to ready to switch on after an arm that did not complete; `done` gets ""
  // only once the drive has acknowledged the shutdown and no longer reports operation enabled.
  // A write that timed out may not have reached the drive yet (it can still be queued in the
  // drive's server when we give up waiting), so it is repeated: shutdown is idempotent, and
  // replies on one link come in order, so an acknowledged repeat means the drive has processed
  // the earlier ones too. Past the deadline, or with the link gone, the drive is sent a quick
  // stop and `done` gets what could not be confirmed.
  struct DisableOp : std::enable_shared_from_this<DisableOp> {
    std::shared_ptr<Impl> ctl;
    int i;
    Clock::time_point deadline;
    asio::steady_timer timer;
    std::function<void(std::string)> done;
    std::string last_error;

    DisableOp(std::shared_ptr<Impl> c, int drive, std::function<void(std::string)> h)
        : ctl(std::move(c)),
          i(drive),
          deadline(Clock::now() +
                   std::chrono::milliseconds(static_cast<long long>(ctl->cfg.arm_timeout_ms))),
          timer(ctl->io),
          done(std::move(h)) {}

    TrolleyDrive& drive() { return *ctl->d[static_cast<std::size_t>(i)].drive; }

    void write() {
      auto self = shared_from_this();
      drive().async_disable([self](const DriveResult& r) {
        if (r.ok()) return self->check();
        self->retry_or_give_up(r);
      });
    }

    void check() {
      auto self = shared_from_this();
      drive().async_read_feedback([self](const DriveResult& r, const DriveFeedback& fb) {
        if (r.ok() && fb.state != State::OperationEnabled) return self->done("");
        // A status the drive cannot serve (a register map it does not match): the shutdown it
        // acknowledged is all the confirmation there is.
        if (r.code == DriveErrc::Exception) return self->done("");
        self->retry_or_give_up(
            r.ok() ? DriveResult{DriveErrc::Refused,
                                 "still reports " + cia402::describe_status(fb.status_word)}
                   : r);
      });
    }

    void retry_or_give_up(const DriveResult& r) {
      last_error = r.message;
      const bool unreachable = r.code == DriveErrc::LinkDown || r.code == DriveErrc::NotConnected ||
                               r.code == DriveErrc::Cancelled;
      auto self = shared_from_this();
      if (!unreachable && Clock::now() < deadline) {
        timer.expires_after(std::chrono::milliseconds(2));
        timer.async_wait([self](const boost::system::error_code&) { self->write(); });
        return;
      }
      drive().async_quick_stop([self](const DriveResult& q) {
        const auto msg = self->drive().name() +
                         " not confirmed back to ready to switch on after the failed arm (" +
                         self->last_error + "); quick stop " +
                         (q.ok() ? std::string("sent") : "failed: " + q.message);
        self->ctl->emit(EventKind::Fault, self->i, msg);
        self->done(msg);
      });
    }
  };

  // Both drives through DisableOp (a drive whose link is down is left to its watchdog, as the
  // link loss has already been reported); `done` gets "; "-prefixed problems, "" if none.
  void disable_both(std::function<void(const std::string&)> done) {
    auto remaining = std::make_shared<int>(2);
    auto problems = std::make_shared<std::string>();
    for (int i = 0; i < 2; ++i) {
      const auto part = [remaining, problems, done](const std::string& problem) {
        if (!problem.empty()) *problems += "; " + problem;
        if (--*remaining) return;
        done(*problems);
      };
      if (d[static_cast<std::size_t>(i)].link_up) {
        std::make_shared<DisableOp>(shared_from_this(), i, part)->write();
      } else {
        asio::post(io, [part] { part(""); });
      }
    }
  }

  void arm_finished(bool ok, const std::string& errors,
                    const std::shared_ptr<std::promise<CommandResult>>& p) {
    if (state != ControllerState::Arming) {
      // Stopped (or link lost) while arming: whatever got enabled is being quick-stopped.
      return p->set_value({false, errors.empty() ? "arming interrupted" : errors, {}});
    }
    if (!ok) {
      // Both or neither: the one that did enable goes back to ready to switch on, and the
      // command reports only once that is confirmed.
      auto self = shared_from_this();
      return disable_both([self, errors, p](const std::string& problems) {
        if (self->state == ControllerState::Arming) self->set_state(ControllerState::Connected);
        p->set_value({false, errors + problems, {}});
      });
    }
    for (auto& r : d) {
      r.hold_x = r.fb.position_m;
      r.cmd_x = r.hold_x;
      r.cmd_v = 0;
    }
    // Positions as the drives report them after enabling (they held them as their target).
    auto self = shared_from_this();
    auto remaining = std::make_shared<int>(2);
    for (int i = 0; i < 2; ++i) {
      d[static_cast<std::size_t>(i)].drive->async_read_feedback(
          [self, i, remaining, p](const DriveResult& res, const DriveFeedback& fb) {
            auto& rr = self->d[static_cast<std::size_t>(i)];
            if (res.ok()) {
              rr.fb = fb;
              rr.have_fb = true;
              rr.hold_x = fb.position_m;
              rr.cmd_x = fb.position_m;
            }
            if (--*remaining) return;
            if (self->state != ControllerState::Arming) {
              return p->set_value({false, "arming interrupted: " + self->stop_message, {}});
            }
            for (const auto& r : self->d) {
              if (r.fb.state != State::OperationEnabled) {
                // Both or neither, as above: report once both are confirmed disabled.
                const auto why = r.drive->name() + " is not operation enabled";
                return self->disable_both([self, why, p](const std::string& problems) {
                  if (self->state == ControllerState::Arming) {
                    self->set_state(ControllerState::Connected);
                  }
                  p->set_value({false, why + problems, {}});
                });
              }
            }
            self->stop_reason = StopReason::None;
            self->stop_message.clear();
            self->set_state(ControllerState::Armed);
            self->emit(
                EventKind::Info, -1,
                "both drives operation enabled, holding at x1 = " + number_text(self->d[0].hold_x) +
                    " m, x2 = " + number_text(self->d[1].hold_x) + " m");
            p->set_value({true, "", {}});
          });
    }
  }

  void do_disarm(std::shared_ptr<std::promise<CommandResult>> p) {
    if (state != ControllerState::Armed) {
      return p->set_value({false,
                           std::string("cannot disarm while ") + to_string(state) +
                               (state == ControllerState::Running ? "; stop first" : ""),
                           {}});
    }
    auto self = shared_from_this();
    auto remaining = std::make_shared<int>(2);
    auto errors = std::make_shared<std::string>();
    set_state(ControllerState::Connected);
    for (auto& r : d) {
      r.drive->async_disable([self, remaining, errors, p](const DriveResult& res) {
        if (!res.ok()) *errors += (errors->empty() ? "" : "; ") + res.message;
        if (--*remaining) return;
        p->set_value({errors->empty(), *errors, {}});
      });
    }
  }

  std::vector<Violation> violations_for(const MotionPlan& plan_in) {
    auto v = drivers::check_plan(cfg, plan_in);
    if (d[0].have_fb && d[1].have_fb) {
      for (auto& s : check_start(cfg, plan_in, {d[0].fb.position_m, d[1].fb.position_m})) {
        v.push_back(s);
      }
    }
    return v;
  }

  void do_start(MotionPlan p, std::shared_ptr<std::promise<RunSummary>> promise) {
    RunSummary refused;
    refused.stop_reason = StopReason::None;
    // Limits first: a bad plan is reported as such whatever state we are in.
    refused.violations = violations_for(p);
    if (!refused.violations.empty()) {
      refused.stop_message =
          "plan refused: " + refused.violations.front().message +
          (refused.violations.size() > 1
               ? " (and " + std::to_string(refused.violations.size() - 1) + " more)"
               : "");
      emit(EventKind::Warning, -1, refused.stop_message);
      return promise->set_value(refused);
    }
    if (state != ControllerState::Armed) {
      refused.stop_message = std::string("cannot start while ") + to_string(state) +
                             (state == ControllerState::Connected ? "; arm first" : "");
      return promise->set_value(refused);
    }
    if (!opt.log_path.empty()) {
      try {
        log.open(opt.log_path);
        logging = true;
      } catch (const std::exception& e) {
        refused.stop_message = e.what();
        return promise->set_value(refused);
      }
    }
    plan = std::move(p);
    run_promise = std::move(*promise);
    // The move starts on the next tick of the running schedule, so it shares the clock.
    plan_t0 = next_tick;
    k = 0;
    plan_t = 0;
    run_cycles = late_cycles = 0;
    max_track = max_spacing = 0;
    plan_done = false;
    stop_reason = StopReason::None;
    stop_message.clear();
    row_events.clear();
    emit(EventKind::Info, -1, "move started: " + plan->describe());
    set_state(ControllerState::Running);
  }

  void do_fault_reset(std::shared_ptr<std::promise<CommandResult>> p) {
    if (state == ControllerState::Running || state == ControllerState::Stopping ||
        state == ControllerState::Arming || state == ControllerState::Armed) {
      return p->set_value({false, std::string("cannot reset while ") + to_string(state), {}});
    }
    auto self = shared_from_this();
    auto remaining = std::make_shared<int>(0);
    auto errors = std::make_shared<std::string>();
    const auto done = [self, remaining, errors, p]() {
      if (--*remaining) return;
      self->estop_latched = false;
      if (self->state == ControllerState::Stopped) {
        self->stop_reason = StopReason::None;
        self->stop_message.clear();
        const bool links = self->d[0].link_up && self->d[1].link_up;
        self->set_state(links ? ControllerState::Connected : ControllerState::Disconnected);
      }
      self->emit(EventKind::Info, -1, errors->empty() ? "fault reset" : "fault reset: " + *errors);
      self->publish();
      p->set_value({errors->empty(), *errors, {}});
    };
    *remaining = 1;  // released after the loop, so an early completion cannot finish it
    for (auto& r : d) {
      if (!r.link_up) continue;
      ++*remaining;
      const auto h = [errors, done](const DriveResult& res) {
        if (!res.ok()) *errors += (errors->empty() ? "" : "; ") + res.message;
        done();
      };
      // Always the full sequence (0x00, 0x80 edge, 0x00): the cached status may be a cycle
      // old, and the edge is harmless to a drive that is not in fault. It also takes a drive
      // out of quick stop active back to switch on disabled.
      r.drive->async_fault_reset(h);
    }
    asio::post(io, done);
  }

  std::unique_ptr<DriveFactory> factory;
};

DualDriveController::DualDriveController(DrivesConfig cfg, ControllerOptions opt) {
  require_consistent(cfg);
  impl_ = std::make_shared<Impl>(std::move(cfg), std::move(opt));
  auto impl = impl_;
  impl_->thread = std::thread([impl] {
    const int prio = impl->opt.realtime_priority;
    if (prio > 0) {
      sched_param sp{};
      sp.sched_priority = std::clamp(prio, 1, 99);
      const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
      if (rc != 0) {
        impl->emit(EventKind::Warning, -1,
                   "realtime priority " + std::to_string(prio) + " refused (" + std::strerror(rc) +
                       "); running with normal scheduling");
      }
    }
    impl->io.run();
  });
}

DualDriveController::~DualDriveController() {
  auto impl = impl_;
  std::promise<void> stopped;
  auto fut = stopped.get_future();
  asio::post(impl->io, [impl, &stopped] {
    const bool moving = impl->moving_states() || impl->state == ControllerState::Arming;
    if (moving) {
      impl->trigger_stop(StopReason::Internal, "controller shut down", -1);
    }
    // Give the quick stop (urgent, first in each queue) time to reach the wire before closing.
    auto t = std::make_shared<asio::steady_timer>(impl->io);
    t->expires_after(moving ? std::chrono::milliseconds(50) : std::chrono::milliseconds(0));
    t->async_wait([impl, t, &stopped](const boost::system::error_code&) {
      impl->cycling = false;
      impl->cycle_timer.cancel();
      if (impl->run_promise) {
        impl->stop_message =
            impl->stop_message.empty() ? "controller shut down" : impl->stop_message;
        impl->finish_run(false);
      }
      for (auto& r : impl->d) {
        if (r.drive) r.drive->close();
      }
      impl->log.close();
      stopped.set_value();
    });
  });
  fut.wait();
  impl->work.reset();
  impl->io.stop();
  if (impl->thread.joinable()) impl->thread.join();
  // Drives and timers hold io's services; release them, then the handlers io still holds.
  for (auto& r : impl->d) r.drive.reset();
  impl->factory.reset();
  impl->timer_holder.reset();
  impl->io_holder.reset();
}

const DrivesConfig& DualDriveController::config() const {
  return impl_->cfg;
}

std::future<CommandResult> DualDriveController::connect() {
  auto p = std::make_shared<std::promise<CommandResult>>();
  auto f = p->get_future();
  auto impl = impl_;
  asio::post(impl->io, [impl, p] { impl->do_connect(p); });
  return f;
}

std::future<CommandResult> DualDriveController::disconnect() {
  auto p = std::make_shared<std::promise<CommandResult>>();
  auto f = p->get_future();
  auto impl = impl_;
  asio::post(impl->io, [impl, p] { impl->do_disconnect(p); });
  return f;
}

std::future<CommandResult> DualDriveController::arm() {
  auto p = std::make_shared<std::promise<CommandResult>>();
  auto f = p->get_future();
  auto impl = impl_;
  asio::post(impl->io, [impl, p] { impl->do_arm(p); });
  return f;
}

std::future<CommandResult> DualDriveController::disarm() {
  auto p = std::make_shared<std::promise<CommandResult>>();
  auto f = p->get_future();
  auto impl = impl_;
  asio::post(impl->io, [impl, p] { impl->do_disarm(p); });
  return f;
}

std::vector<Violation> DualDriveController::check_plan(const MotionPlan& plan) const {
  auto v = drivers::check_plan(impl_->cfg, plan);
  Snapshot s = snapshot();
  const bool known = s.drives[0].state != State::Unknown && s.drives[1].state != State::Unknown &&
                     s.drives[0].link_up && s.drives[1].link_up;
  if (known) {
    for (auto& x : check_start(impl_->cfg, plan,
                               {s.drives[0].actual_position_m, s.drives[1].actual_position_m})) {
      v.push_back(x);
    }
  }
  return v;
}

std::future<RunSummary> DualDriveController::start(const MotionPlan& plan) {
  auto p = std::make_shared<std::promise<RunSummary>>();
  auto f = p->get_future();
  auto impl = impl_;
  asio::post(impl->io, [impl, plan, p] { impl->do_start(plan, p); });
  return f;
}

void DualDriveController::stop(const std::string& reason) {
  auto impl = impl_;
  asio::post(impl->io,
             [impl, reason] { impl->trigger_stop(StopReason::OperatorStop, reason, -1); });
}

void DualDriveController::estop(const std::string& reason) {
  auto impl = impl_;
  // dispatch-like urgency: post is still the only thread-safe way in; it runs next.
  asio::post(impl->io, [impl, reason] { impl->trigger_stop(StopReason::EStop, reason, -1); });
}

std::future<CommandResult> DualDriveController::fault_reset() {
  auto p = std::make_shared<std::promise<CommandResult>>();
  auto f = p->get_future();
  auto impl = impl_;
  asio::post(impl->io, [impl, p] { impl->do_fault_reset(p); });
  return f;
}

Snapshot DualDriveController::snapshot() const {
  std::lock_guard lk(impl_->mu);
  return impl_->snap;
}

void DualDriveController::set_observer(std::shared_ptr<ControllerObserver> obs) {
  std::lock_guard lk(impl_->mu);
  impl_->observer = std::move(obs);
}

std::vector<Event> DualDriveController::drain_events() {
  std::lock_guard lk(impl_->mu);
  std::vector<Event> out(impl_->pending_events.begin(), impl_->pending_events.end());
  impl_->pending_events.clear();
  return out;
}

std::vector<Event> DualDriveController::event_log() const {
  std::lock_guard lk(impl_->mu);
  return {impl_->all_events.begin(), impl_->all_events.end()};
}

}  // namespace dualcrane::drivers
