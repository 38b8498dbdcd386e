// SPDX-License-Identifier: GPL-3.0-or-later
// The thin Asio shell around ControllerCore: the only part of the controller that reads the
// clock or touches a drive.
//
//   caller thread(s)            controller thread (io_context)
//   ────────────────            ──────────────────────────────────────────────────────────
//   connect()/arm()/… ──post──▶ core.command(now) ─┐
//                               cycle timer ───────┼─▶ core.tick(now, scheduled)
//                               drive handlers ────┘   core.reply(now, reply)
//                                                          │ take_output()
//                                                          ▼
//                               requests → TrolleyDrive, rows → RunLog (write error → core),
//   futures ◀──────────────────  outcomes → promises, events + snapshot → observer
//
// One deadline actor: the cycle timer, on an absolute schedule (lateness never accumulates
// into drift; a whole missed period is skipped rather than sent in a burst).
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
#include <map>
#include <mutex>
#include <thread>

#include "dualcrane/drivers/controller_core.hpp"
#include "dualcrane/drivers/modbus_client.hpp"
#include "dualcrane/drivers/run_log.hpp"

namespace dualcrane::drivers {

namespace asio = boost::asio;
using Clock = std::chrono::steady_clock;

namespace {

constexpr std::size_t kMaxEvents = 10000;

}  // namespace

// The jog's hook-load limit for the tandem reference the core builds (build_ramps).
JogLoadLimit jog_load_limit_for(const DrivesConfig& cfg, const Shaper& s,
                                const CraneParams& crane) {
  const auto& a = cfg.drives[0].limits;
  const auto& b = cfg.drives[1].limits;
  return jog_load_limit(crane, s, std::min(a.jog_speed(), b.jog_speed()),
                        std::min(a.max_acceleration_m_s2, b.max_acceleration_m_s2),
                        cfg.cycle_period_s());
}

struct DualDriveController::Impl : std::enable_shared_from_this<DualDriveController::Impl> {
  explicit Impl(DrivesConfig c, ControllerOptions o)
      : core(std::move(c)), cfg(core.config()), opt(std::move(o)) {
    period = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double, std::milli>(cfg.cycle_period_ms));
    if (opt.shaper) core.set_shaper(*opt.shaper);
    if (opt.crane)
      core.set_crane(*opt.crane,
                     jog_load_limit_for(cfg, opt.shaper.value_or(Shaper{}), *opt.crane));
    snap = core.snapshot();
  }

  ControllerCore core;
  const DrivesConfig& cfg;
  ControllerOptions opt;

  // The studio calls set_shaper() after every preview, mostly with the shaper and crane it
  // already gave; the limit (some full simulations, tens of ms in the caller's thread, which
  // there is the GUI's) is computed again only when either changed.
  JogLoadLimit cached_load_limit(const Shaper& s, const CraneParams& crane) {
    const std::lock_guard lock(limit_mu);
    if (!limit_memo || limit_memo->shaper != s || limit_memo->crane != crane) {
      limit_memo = LimitMemo{s, crane, jog_load_limit_for(cfg, s, crane)};
      ++load_limit_computations;
    }
    return limit_memo->limit;
  }
  struct LimitMemo {
    Shaper shaper;
    CraneParams crane;
    JogLoadLimit limit;
  };
  std::mutex limit_mu;  // set_shaper() may be called from any thread
  std::optional<LimitMemo> limit_memo;
  std::size_t load_limit_computations = 0;
  // Owned through a pointer so the destructor can destroy leftover handlers (which hold
  // references back to this object) before the object itself goes.
  std::unique_ptr<asio::io_context> io_holder = std::make_unique<asio::io_context>();
  asio::io_context& io = *io_holder;
  asio::executor_work_guard<asio::io_context::executor_type> work{io.get_executor()};
  std::optional<asio::steady_timer> timer_holder{std::in_place, io};
  asio::steady_timer& cycle_timer = *timer_holder;
  std::thread thread;
  Clock::time_point created = Clock::now();
  Clock::duration period{};
  Clock::time_point next_tick{};
  bool cycling = false;
  std::array<std::shared_ptr<TrolleyDrive>, 4> drives;  // the trolleys, then any hoists
  std::unique_ptr<DriveFactory> factory;

  RunLog log;
  std::uint64_t next_ticket = 1;
  std::map<std::uint64_t, std::shared_ptr<std::promise<CommandResult>>> promises;
  std::shared_ptr<std::promise<RunSummary>> run_promise;

  // Shared with other threads.
  mutable std::mutex mu;  // snapshot and event queues
  Snapshot snap;
  std::deque<Event> all_events;
  // Held while an observer callback runs, so set_observer(nullptr) can wait it out; recursive
  // so an observer may detach itself from inside a callback.
  std::recursive_mutex cb_mu;
  std::shared_ptr<ControllerObserver> observer;

  double now() const { return std::chrono::duration<double>(Clock::now() - created).count(); }

  template <class F>
  void notify(F&& f) {
    std::lock_guard lk(cb_mu);
    if (observer) f(*observer);
  }

  // ---- core output -----------------------------------------------------------------------
  void flush() {
    // Writing a row can fail, which the core turns into a stop, which has output of its own.
    for (int guard = 0; guard < 8; ++guard) {
      CoreOutput o = core.take_output();
      const bool empty = o.requests.empty() && o.events.empty() && o.done.empty() && !o.run_done &&
                         o.log_rows.empty() && !o.snapshot_changed;
      if (empty) return;
      for (const auto& r : o.requests) issue(r);
      std::string log_error;
      if (log.is_open()) {
        for (const auto& row : o.log_rows) {
          try {
            log.write(row);
          } catch (const std::exception& e) {
            log_error = e.what();
            log.close();
            break;
          }
        }
        if (o.sync_log && log.is_open()) log.sync();
      }
      for (const auto& e : o.events) publish_event(e);
      // The snapshot first: whoever wakes on a future sees the state the outcome left.
      if (o.snapshot_changed || !o.done.empty() || o.run_done) publish_snapshot();
      for (const auto& d : o.done) {
        const auto it = promises.find(d.ticket);
        if (it != promises.end()) {
          auto p = it->second;
          promises.erase(it);
          p->set_value(d.result);
        }
        notify([&](ControllerObserver& ob) { ob.on_command_done(d.command, d.result); });
      }
      if (o.run_done) {
        RunSummary s = *o.run_done;
        if (o.close_log && log.is_open()) {
          s.log_path = log.path();
          log.close();
        } else if (o.close_log) {
          s.log_path = opt.log_path;
        }
        if (run_promise) {
          auto p = std::move(run_promise);
          run_promise.reset();
          p->set_value(s);
        }
        notify([&](ControllerObserver& ob) { ob.on_run_done(s); });
      }
      if (!log_error.empty()) core.log_failed(now(), log_error);
    }
  }

  void publish_event(const Event& e) {
    {
      std::lock_guard lk(mu);
      all_events.push_back(e);
      while (all_events.size() > kMaxEvents) all_events.pop_front();
    }
    notify([&](ControllerObserver& ob) { ob.on_event(e); });
  }

  void publish_snapshot() {
    Snapshot s = core.snapshot();
    {
      std::lock_guard lk(mu);
      snap = s;
    }
    notify([&](ControllerObserver& ob) { ob.on_snapshot(s); });
  }

  // Deliveries from the drives, always on this thread and never inside the request call.
  void deliver(int i, std::uint64_t id, const DriveResult& r, const DriveFeedback& fb = {}) {
    core.reply(now(), DriveReply{i, id, r, fb});
    flush();
  }

  void issue(const DriveRequest& q) {
    auto& drive = drives[static_cast<std::size_t>(q.drive)];
    const int i = q.drive;
    const auto id = q.id;
    auto self = shared_from_this();
    if (!drive) {
      if (q.kind == RequestKind::Close) return;
      asio::post(io, [self, i, id] {
        self->deliver(i, id, {DriveErrc::NotConnected, "no drive"});
      });
      return;
    }
    const auto done = [self, i, id](const DriveResult& r) { self->deliver(i, id, r); };
    switch (q.kind) {
      case RequestKind::Connect:
        return drive->async_connect(done);
      case RequestKind::Close:
        return drive->close();
      case RequestKind::WriteControl:
        return drive->async_write_control(q.control_word, done,
                                          q.urgent ? Priority::Urgent : Priority::Normal);
      case RequestKind::WriteSetpoint:
        return drive->async_write_setpoint(q.position_m, q.velocity_m_s, done);
      case RequestKind::WriteCommTimeout:
        return drive->async_write_comm_timeout(q.timeout_s, done);
      case RequestKind::Read:
        return drive->async_read_feedback(
            [self, i, id](const DriveResult& r, const DriveFeedback& fb) {
              self->deliver(i, id, r, fb);
            });
    }
  }

  // ---- cycle -------------------------------------------------------------------------------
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
    const auto scheduled = next_tick;
    const auto wall = Clock::now();
    next_tick += period;
    while (next_tick <= wall) next_tick += period;
    core.tick(now(), std::chrono::duration<double>(scheduled - created).count());
    flush();
    if (cycling) schedule();
  }

  // ---- commands ----------------------------------------------------------------------------
  std::uint64_t ticket_for(std::shared_ptr<std::promise<CommandResult>> p) {
    const auto t = next_ticket++;
    promises[t] = std::move(p);
    return t;
  }

  bool make_drives(std::string& error) {
    for (int i = 0; i < cfg.drive_count(); ++i) {
      auto& r = drives[static_cast<std::size_t>(i)];
      if (r) continue;
      const auto& dc = cfg.drive(i);
      try {
        r = opt.make_drive ? opt.make_drive(i, dc, io) : nullptr;
        if (!r) {
          if (!factory) {
            factory = std::make_unique<DriveFactory>(io.get_executor(), opt.sim_plant);
            if (cfg.hoists)
              factory->set_hoist_ropes({(*cfg.hoists)[0].rope, (*cfg.hoists)[1].rope});
          }
          r = factory->make(dc, i);
        }
      } catch (const std::exception& e) {
        error = dc.name + ": " + e.what();
        return false;
      }
    }
    return true;
  }

  void do_start(const CheckedPlan& plan, std::shared_ptr<std::promise<RunSummary>> p) {
    // A jog run holding at rest ends first, its outcome to its own caller and its rows to its
    // own log, so that the move's summary and log are the move's.
    core.end_jog_hold(now());
    flush();
    // The core's own verdict, asked first, so a refused start never truncates a log file.
    const bool will_start = core.start_verdict(plan).ok() && !run_promise;
    if (will_start && !opt.log_path.empty()) {
      try {
        log.open(opt.log_path, opt.protected_paths);
      } catch (const std::exception& e) {
        RunSummary refused;
        refused.stop_text = Text(texts::kCannotStart, {std::string(e.what())});
        refused.stop_message = refused.stop_text.str();
        publish_event(make_event(now(), EventKind::Warning, -1, refused.stop_text));
        notify([&](ControllerObserver& ob) { ob.on_run_done(refused); });
        return p->set_value(refused);
      }
    }
    core.start(now(), plan);
    if (will_start) {
      run_promise = std::move(p);
      return flush();
    }
    // Refused: this output's run_done answers this call, not a move that may be running.
    CoreOutput o = core.take_output();
    for (const auto& e : o.events) publish_event(e);
    for (const auto& r : o.requests) issue(r);
    if (o.run_done) {
      notify([&](ControllerObserver& ob) { ob.on_run_done(*o.run_done); });
      p->set_value(*o.run_done);
    }
  }

  // A jog command (`jog` gives it to the core: a trolley or a hoist jog, `moves` when it is a
  // finite, non-zero command); `p` (may be null) gets the outcome of the run it starts or
  // continues.
  template <class Jog>
  void do_jog(bool moves, Jog jog, const std::shared_ptr<std::promise<RunSummary>>& p) {
    const auto refuse = [&](const Text& why) {
      RunSummary refused;
      refused.stop_text = why;
      refused.stop_message = why.str();
      if (p) p->set_value(refused);
    };
    // A jog that starts a run opens its log first, as start() does; never over a move's.
    const bool begins = core.state() == ControllerState::Armed && moves && !core.run_active() &&
                        allowed(core.state(), core.stop_latched(), Command::Jog).ok;
    if (begins && run_promise)
      return refuse(Text(texts::kCannotJog, {Text(texts::kRunStillReporting)}));
    if (begins && !opt.log_path.empty()) {
      try {
        log.open(opt.log_path, opt.protected_paths);
      } catch (const std::exception& e) {
        const Text why(texts::kCannotJog, {std::string(e.what())});
        publish_event(make_event(now(), EventKind::Warning, -1, why));
        return refuse(why);
      }
    }
    const Permission ok = jog(now());
    if (p) {
      if (!ok.ok) {
        refuse(Text(texts::kCannotJog, {Text::permission(ok.why)}));
      } else if (!core.run_active()) {
        refuse(Text(texts::kNothingToJog));
      } else if (!run_promise) {
        run_promise = p;
      } else {
        refuse(Text(texts::kCannotJog, {Text(texts::kOtherCallWaits)}));
      }
    }
    flush();
  }

  // Posts a jog to the controller's thread: `jog(core, now)` gives the command to the core; `p`
  // (may be null) gets the outcome of the run it starts or continues.
  template <class Jog>
  void post_jog(bool moves, Jog jog, std::shared_ptr<std::promise<RunSummary>> p) {
    asio::post(io, [self = shared_from_this(), moves, jog, p] {
      self->do_jog(
          moves, [&](double t) { return jog(self->core, t); }, p);
    });
  }

  void shutdown(std::promise<void>& stopped) {
    {
      std::lock_guard lk(cb_mu);
      observer.reset();  // the destructor never calls user callbacks
    }
    const auto st = core.state();
    const bool moving = operating(st);
    if (moving) core.stop(now(), StopReason::Internal, Text(texts::kControllerShutDown));
    flush();
    // Give the quick stops (urgent, first in each queue) time to reach the drives and be
    // acknowledged before the links close; bounded, since a dead link never acknowledges.
    auto t = std::make_shared<asio::steady_timer>(io);
    const auto deadline = Clock::now() + std::chrono::milliseconds(moving ? 300 : 0);
    finish_shutdown(t, deadline, &stopped);
  }

  void finish_shutdown(std::shared_ptr<asio::steady_timer> t, Clock::time_point deadline,
                       std::promise<void>* stopped) {
    if (core.quick_stop_in_flight() && Clock::now() < deadline) {
      auto self = shared_from_this();
      t->expires_after(std::chrono::milliseconds(2));
      t->async_wait([self, t, deadline, stopped](const boost::system::error_code&) {
        self->finish_shutdown(t, deadline, stopped);
      });
      return;
    }
    cycling = false;
    cycle_timer.cancel();
    if (run_promise) {
      RunSummary r = core.summary(false);
      if (r.stop_reason == StopReason::None) r.stop_reason = StopReason::Internal;
      if (r.stop_message.empty()) {
        r.stop_text = Text(texts::kControllerShutDown);
        r.stop_message = r.stop_text.str();
      }
      r.log_path = log.is_open() ? log.path() : "";
      auto p = std::move(run_promise);
      run_promise.reset();
      p->set_value(r);
    }
    for (auto& [ticket, p] : promises) {
      const Text why(texts::kControllerShutDown);
      p->set_value({false, why.str(), {}, why});
    }
    promises.clear();
    for (auto& d : drives) {
      if (d) d->close();
    }
    log.close();
    stopped->set_value();
  }
};

DualDriveController::DualDriveController(DrivesConfig cfg, ControllerOptions opt) {
  require_valid(cfg);  // the same check as a drives file's, whoever built cfg
  if (opt.sim_plant) require_valid(*opt.sim_plant);
  impl_ = std::make_shared<Impl>(std::move(cfg), std::move(opt));
  auto impl = impl_;
  impl_->thread = std::thread([impl] {
    const int prio = impl->opt.realtime_priority;
    if (prio > 0) {
      sched_param sp{};
      sp.sched_priority = std::clamp(prio, 1, 99);
      const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
      if (rc != 0) {
        impl->publish_event(make_event(
            impl->now(), EventKind::Warning, -1,
            Text(texts::kRealtimeRefused, {std::to_string(prio), std::string(std::strerror(rc))})));
      }
    }
    impl->io.run();
  });
  asio::post(impl->io, [impl] { impl->start_cycling(); });
}

DualDriveController::~DualDriveController() {
  auto impl = impl_;
  std::promise<void> stopped;
  auto fut = stopped.get_future();
  asio::post(impl->io, [impl, &stopped] { impl->shutdown(stopped); });
  fut.wait();
  impl->work.reset();
  impl->io.stop();
  if (impl->thread.joinable()) impl->thread.join();
  // Drives and timers hold io's services; release them, then the handlers io still holds.
  for (auto& d : impl->drives) d.reset();
  impl->factory.reset();
  impl->timer_holder.reset();
  impl->io_holder.reset();
}

const DrivesConfig& DualDriveController::config() const {
  return impl_->cfg;
}

namespace {

template <class F>
std::future<CommandResult> post_command(const std::shared_ptr<DualDriveController::Impl>& impl,
                                        F f) {
  auto p = std::make_shared<std::promise<CommandResult>>();
  auto fut = p->get_future();
  asio::post(impl->io, [impl, p, f] {
    const auto ticket = impl->ticket_for(p);
    f(*impl, ticket);
    impl->flush();
  });
  return fut;
}

}  // namespace

std::future<CommandResult> DualDriveController::connect() {
  return post_command(impl_, [](Impl& m, std::uint64_t t) {
    std::string error;
    if (!m.make_drives(error)) {
      // The transport's own words (a device or host that cannot be opened), as given.
      CoreOutput::Done d{t, Command::Connect, {false, error, {}, Text(error)}};
      m.promises[t]->set_value(d.result);
      m.promises.erase(t);
      m.notify([&](ControllerObserver& ob) { ob.on_command_done(Command::Connect, d.result); });
      return;
    }
    m.core.connect(m.now(), t);
  });
}

std::future<CommandResult> DualDriveController::disconnect() {
  return post_command(impl_, [](Impl& m, std::uint64_t t) { m.core.disconnect(m.now(), t); });
}

std::future<CommandResult> DualDriveController::arm() {
  return post_command(impl_, [](Impl& m, std::uint64_t t) { m.core.arm(m.now(), t); });
}

std::future<CommandResult> DualDriveController::disarm() {
  return post_command(impl_, [](Impl& m, std::uint64_t t) { m.core.disarm(m.now(), t); });
}

std::future<CommandResult> DualDriveController::fault_reset() {
  return post_command(impl_, [](Impl& m, std::uint64_t t) { m.core.fault_reset(m.now(), t); });
}

LiveState live_state(const Snapshot& s) {
  LiveState live;
  for (std::size_t i = 0; i < 2; ++i) {
    live.position_m[i] = s.drives[i].actual_position_m;
    live.swing[i] = s.drives[i].swing;
    live.ramp_time_s[i] = s.drives[i].ramp_time_s;
    // The measured rope (a rope length sensor's or the hoist drive's): check_plan's rope and
    // tilt checks see what the core's start verdict sees.
    live.rope_length_m[i] = s.drives[i].rope_length_m;
  }
  return live;
}

CheckedPlan DualDriveController::admit(const MotionPlan& plan) const {
  return drivers::admit(impl_->cfg, plan);
}

std::vector<Violation> DualDriveController::check_plan(const CheckedPlan& plan) const {
  auto v = plan.violations();
  const Snapshot s = snapshot();
  const bool known = s.drives[0].state != cia402::State::Unknown &&
                     s.drives[1].state != cia402::State::Unknown && s.drives[0].link_up &&
                     s.drives[1].link_up;
  if (known) {
    for (auto& x : check_live(impl_->cfg, plan.plan(), live_state(s))) v.push_back(x);
  }
  return v;
}

std::vector<Violation> DualDriveController::check_plan(const MotionPlan& plan) const {
  return check_plan(admit(plan));
}

std::future<RunSummary> DualDriveController::start(const MotionPlan& plan) {
  // The prediction runs here, in the caller's thread, never in a cycle.
  return start(admit(plan));
}

std::future<RunSummary> DualDriveController::start(CheckedPlan plan) {
  auto p = std::make_shared<std::promise<RunSummary>>();
  auto f = p->get_future();
  auto impl = impl_;
  asio::post(impl->io, [impl, plan = std::move(plan), p] { impl->do_start(plan, p); });
  return f;
}

void DualDriveController::stop(const Text& reason) {
  auto impl = impl_;
  asio::post(impl->io, [impl, reason] {
    impl->core.stop(impl->now(), StopReason::OperatorStop, reason);
    impl->flush();
  });
}

namespace {
bool jog_moves(std::initializer_list<double> command) {
  bool moves = false;
  for (const double c : command) {
    if (!std::isfinite(c)) return false;
    moves = moves || c != 0;
  }
  return moves;
}

}  // namespace

void DualDriveController::jog(double command, const JogOptions& opt) {
  impl_->post_jog(
      jog_moves({command}),
      [command, opt](ControllerCore& c, double t) { return c.jog(t, command, opt); }, nullptr);
}

std::future<RunSummary> DualDriveController::start_jog(double command, const JogOptions& opt) {
  auto p = std::make_shared<std::promise<RunSummary>>();
  auto f = p->get_future();  // before the controller's thread may set it
  impl_->post_jog(
      jog_moves({command}),
      [command, opt](ControllerCore& c, double t) { return c.jog(t, command, opt); }, p);
  return f;
}

void DualDriveController::jog_hoists(std::array<double, 2> command, const JogOptions& opt) {
  impl_->post_jog(
      jog_moves({command[0], command[1]}),
      [command, opt](ControllerCore& c, double t) { return c.jog_hoists(t, command, opt); },
      nullptr);
}

std::future<RunSummary> DualDriveController::start_jog_hoists(std::array<double, 2> command,
                                                              const JogOptions& opt) {
  auto p = std::make_shared<std::promise<RunSummary>>();
  auto f = p->get_future();  // before the controller's thread may set it
  impl_->post_jog(
      jog_moves({command[0], command[1]}),
      [command, opt](ControllerCore& c, double t) { return c.jog_hoists(t, command, opt); }, p);
  return f;
}

void DualDriveController::set_shaper(const Shaper& s, const std::optional<CraneParams>& crane) {
  auto impl = impl_;
  std::optional<JogLoadLimit> limit;
  if (crane) limit = impl->cached_load_limit(s, *crane);
  asio::post(impl->io, [impl, s, crane, limit] {
    impl->core.set_shaper(s);
    if (crane) impl->core.set_crane(*crane, *limit);
  });
}

void DualDriveController::set_shaper(const Shaper& s, const CraneParams& crane,
                                     const JogLoadLimit& limit) {
  auto impl = impl_;
  asio::post(impl->io, [impl, s, crane, limit] {
    impl->core.set_shaper(s);
    impl->core.set_crane(crane, limit);
  });
}

std::size_t DualDriveController::jog_limit_computations() const {
  const std::lock_guard lock(impl_->limit_mu);
  return impl_->load_limit_computations;
}

void DualDriveController::estop(const Text& reason) {
  auto impl = impl_;
  // post is the only thread-safe way in; it runs next, ahead of the next cycle.
  asio::post(impl->io, [impl, reason] {
    impl->core.stop(impl->now(), StopReason::EStop, reason);
    impl->flush();
  });
}

Snapshot DualDriveController::snapshot() const {
  std::lock_guard lk(impl_->mu);
  return impl_->snap;
}

void DualDriveController::set_observer(std::shared_ptr<ControllerObserver> obs) {
  std::lock_guard lk(impl_->cb_mu);
  impl_->observer = std::move(obs);
}

std::vector<Event> DualDriveController::event_log() const {
  std::lock_guard lk(impl_->mu);
  return {impl_->all_events.begin(), impl_->all_events.end()};
}

}  // namespace dualcrane::drivers
