// SPDX-License-Identifier: GPL-3.0-or-later
// The supervised run shared by `run`, `calibrate` and `jog`.
#include "cmd_run_session.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "dualcrane/drivers/run_log.hpp"
#include "dualcrane/messages.hpp"
#include "dualcrane/params.hpp"

namespace dualcrane::cli {
namespace {

using namespace std::chrono_literals;
namespace drv = dualcrane::drivers;
using Clock = std::chrono::steady_clock;

// ---- stop requests ------------------------------------------------------------------------
//
// Whatever ends this process while it streams to the drives must stop both trolleys first:
// every catchable signal whose default action ends (or suspends) the process becomes a stop
// request. That is SIGINT (Ctrl-C), SIGTERM, SIGHUP (terminal gone), SIGQUIT (Ctrl-\), SIGTSTP
// (Ctrl-Z, which would otherwise suspend the stream mid-move until the drives' watchdogs trip),
// and the ones nobody types but a script, a timer or a resource limit sends: SIGUSR1/2,
// SIGALRM, SIGPROF, SIGVTALRM, SIGXCPU, SIGPWR, SIGSTKFLT, SIGIO and the real-time signals.
// Not the synchronous fault signals (SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGTRAP, SIGSYS) nor
// SIGABRT: they mean this process is broken, returning from their handler cannot continue it,
// and the drives' communication-loss watchdogs are what stops the trolleys then.
// SIGTTOU/SIGTTIN are ignored so a backgrounded run writing to its terminal is not suspended
// either. SIGPIPE is ignored (a closed stdout/stderr pipe, `... 2>&1 | tee` then Ctrl-C, gives
// EPIPE write errors, which nothing here acts on) and so is SIGXFSZ (a file size limit gives a
// write error, which the controller turns into a log_failed stop of both, with its reason).
//
// The first request is the operator's Stop (shaped to rest while moving), except SIGQUIT
// (Ctrl-\), which is the E-STOP (the immediate quick stop). Any further request during the same
// run is the E-STOP too: an operator pressing Ctrl-C again does not want to wait for the ramp.
//
// The handler only writes the signal number into a self-pipe. A watcher thread reads it and
// calls ctl.stop() or ctl.estop() at once, whatever the main thread is waiting for; the main
// thread is woken through a condition variable and checks the request before each further
// command.

constexpr int kFixedStopSignals[] = {SIGINT,  SIGTERM, SIGHUP,    SIGQUIT, SIGTSTP,
                                     SIGUSR1, SIGUSR2, SIGALRM,   SIGPROF, SIGVTALRM,
                                     SIGXCPU, SIGPWR,  SIGSTKFLT, SIGIO};
constexpr int kIgnoredSignals[] = {SIGPIPE, SIGXFSZ, SIGTTOU, SIGTTIN};

// The fixed ones, then SIGRTMIN..SIGRTMAX (known at run time only: the C library keeps a few
// for itself).
std::vector<int> stop_signals() {
  std::vector<int> v(std::begin(kFixedStopSignals), std::end(kFixedStopSignals));
  for (int s = SIGRTMIN; s <= SIGRTMAX; ++s) v.push_back(s);
  return v;
}

int g_signal_pipe = -1;  // write end, used by the handler only

extern "C" void on_stop_signal(int sig) {
  const int saved = errno;
  const unsigned char b = static_cast<unsigned char>(sig);
  if (g_signal_pipe >= 0) {
    [[maybe_unused]] const auto n = ::write(g_signal_pipe, &b, 1);
  }
  errno = saved;
}

std::string signal_name(int sig) {
  if (sig >= SIGRTMIN && sig <= SIGRTMAX) return "SIGRTMIN+" + std::to_string(sig - SIGRTMIN);
  const char* abbrev = ::sigabbrev_np(sig);
  return abbrev ? std::string("SIG") + abbrev : "signal " + std::to_string(sig);
}

std::string signal_words(int sig) {
  switch (sig) {
    case SIGINT:
      return "operator interrupt (SIGINT)";
    case SIGTERM:
      return "terminated (SIGTERM)";
    case SIGHUP:
      return "hangup, terminal closed (SIGHUP)";
    case SIGQUIT:
      return "quit (SIGQUIT), emergency stop";
    case SIGTSTP:
      return "suspend requested, refused while the drives are live (SIGTSTP)";
    default:
      return "signal " + signal_name(sig);
  }
}

class StopRequests {
 public:
  StopRequests() {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC | O_NONBLOCK) != 0) {
      throw std::runtime_error(std::string("cannot make the signal pipe: ") + std::strerror(errno));
    }
    read_fd_ = fds[0];
    write_fd_ = fds[1];
    g_signal_pipe = write_fd_;
    old_stop_.resize(stop_signals_.size());
    for (std::size_t i = 0; i < stop_signals_.size(); ++i) {
      struct sigaction sa {};
      sa.sa_handler = on_stop_signal;
      sigemptyset(&sa.sa_mask);
      sa.sa_flags = SA_RESTART;
      ::sigaction(stop_signals_[i], &sa, &old_stop_[i]);
    }
    for (std::size_t i = 0; i < std::size(kIgnoredSignals); ++i) {
      struct sigaction sa {};
      sa.sa_handler = SIG_IGN;
      sigemptyset(&sa.sa_mask);
      ::sigaction(kIgnoredSignals[i], &sa, &old_ignored_[i]);
    }
    watcher_ = std::thread([this] { watch(); });
  }

  ~StopRequests() {
    {
      std::lock_guard lk(mu_);
      ctl_ = nullptr;
      quit_ = true;
    }
    const unsigned char wake = 0;
    [[maybe_unused]] const auto n = ::write(write_fd_, &wake, 1);
    watcher_.join();
    // The old dispositions come back only now: a signal from here on finds nothing moving.
    for (std::size_t i = 0; i < stop_signals_.size(); ++i) {
      ::sigaction(stop_signals_[i], &old_stop_[i], nullptr);
    }
    for (std::size_t i = 0; i < std::size(kIgnoredSignals); ++i) {
      ::sigaction(kIgnoredSignals[i], &old_ignored_[i], nullptr);
    }
    g_signal_pipe = -1;
    ::close(read_fd_);
    ::close(write_fd_);
  }
  StopRequests(const StopRequests&) = delete;
  StopRequests& operator=(const StopRequests&) = delete;

  // The controller a stop request goes to (nullptr: none any more).
  void attach(drv::DualDriveController* ctl) {
    std::lock_guard lk(mu_);
    ctl_ = ctl;
  }

  int signal() const {
    std::lock_guard lk(mu_);
    return signal_;
  }
  // Whether the E-STOP was requested (SIGQUIT, or a second stop request).
  bool quick() const {
    std::lock_guard lk(mu_);
    return quick_;
  }
  // The request in words: the first one's, or the E-STOP's once there is one.
  std::string words() const {
    std::lock_guard lk(mu_);
    return words_;
  }
  // Sends the request in effect to `ctl` (again: both calls are idempotent).
  void apply(drv::DualDriveController& ctl) const {
    std::lock_guard lk(mu_);
    if (quick_) {
      ctl.estop(words_);
    } else if (signal_ != 0) {
      ctl.stop(words_);
    }
  }

  // Runs `issue` (a controller command, which returns at once) unless a stop was requested.
  // Serialised with the watcher: a signal that comes while a command is issued is followed by
  // its stop, never overtaken by the command.
  template <class F>
  bool unless_stopped(F&& issue) {
    std::lock_guard lk(mu_);
    if (signal_ != 0) return false;
    issue();
    return true;
  }

  // Wakes the waiting main thread (the controller observer calls this on every report).
  void poke() { cv_.notify_all(); }

  // Waits until `ready()` holds, the deadline passes, or `grace` after a stop request. Woken by
  // the signal watcher and the controller's reports; `ready` is looked at least every 20 ms
  // as well, for a future that got its value after the report that woke us.
  // kIgnore as the grace: a stop request does not end the wait.
  static constexpr Clock::duration kIgnore = Clock::duration::max();
  template <class Pred>
  bool wait(Pred ready, Clock::time_point deadline, Clock::duration grace = 0s) {
    std::unique_lock lk(mu_);
    for (;;) {
      if (ready()) return true;
      const auto now = Clock::now();
      if (now >= deadline) return false;
      auto until = std::min(deadline, now + 20ms);
      if (signal_ != 0 && grace != kIgnore) {
        if (now >= signal_at_ + grace) return false;
        until = std::min(until, signal_at_ + grace);
      }
      cv_.wait_until(lk, until);
    }
  }
  template <class T>
  bool wait_future(std::future<T>& f, Clock::time_point deadline, Clock::duration grace = 0s) {
    return wait([&] { return f.wait_for(0s) == std::future_status::ready; }, deadline, grace);
  }

 private:
  void watch() {
    for (;;) {
      pollfd p{read_fd_, POLLIN, 0};
      if (::poll(&p, 1, -1) < 0 && errno != EINTR) return;
      unsigned char buf[16];
      const auto n = ::read(read_fd_, buf, sizeof buf);
      std::lock_guard lk(mu_);
      if (quit_) return;
      for (ssize_t i = 0; i < n; ++i) {
        const int sig = buf[i];
        if (sig == 0) continue;
        const bool first = signal_ == 0;
        if (first) {
          signal_ = sig;
          signal_at_ = Clock::now();
        }
        if (!quick_ && (sig == SIGQUIT || !first)) {
          quick_ = true;
          words_ = first ? signal_words(sig)
                         : "second stop request, " + signal_words(sig) + ", emergency stop";
        } else if (first) {
          words_ = signal_words(sig);
        }
        // stop() and estop() are thread-safe and return at once; both cancel a connect or an
        // arm in progress; estop() quick-stops both drives whatever the controller is doing
        // (also during the operator stop's shaped deceleration).
        if (ctl_ && quick_) {
          ctl_->estop(words_);
        } else if (ctl_) {
          ctl_->stop(words_);
        }
      }
      cv_.notify_all();
    }
  }

  int read_fd_ = -1, write_fd_ = -1;
  const std::vector<int> stop_signals_ = stop_signals();
  std::vector<struct sigaction> old_stop_;
  struct sigaction old_ignored_[std::size(kIgnoredSignals)]{};
  mutable std::mutex mu_;
  std::condition_variable cv_;
  drv::DualDriveController* ctl_ = nullptr;
  int signal_ = 0;  // the first request's
  bool quick_ = false;
  std::string words_;
  Clock::time_point signal_at_{};
  bool quit_ = false;
  std::thread watcher_;
};

// Connects a controller to the stop requests for its lifetime (declared after it, so it lets go
// before the controller is destroyed).
class Attach {
 public:
  Attach(StopRequests& s, drv::DualDriveController& ctl) : s_(s) { s_.attach(&ctl); }
  ~Attach() { s_.attach(nullptr); }
  Attach(const Attach&) = delete;
  Attach& operator=(const Attach&) = delete;

 private:
  StopRequests& s_;
};

// Trolley 1's readings, one per polled cycle, for a plan made from the swing.
class ReadingLog {
 public:
  explicit ReadingLog(double cycle_s) : cycle_s_(cycle_s) {}
  void add(const drv::Snapshot& s) {
    std::lock_guard lk(mu_);
    const double t = static_cast<double>(s.total_cycles) * cycle_s_;
    if (!r_.t_s.empty() && t <= r_.t_s.back()) return;  // a state change, not a new cycle
    r_.t_s.push_back(t);
    r_.theta1_deg.push_back(s.drives[0].theta_meas_deg ? *s.drives[0].theta_meas_deg : NAN);
    r_.next_cycle_s = t + cycle_s_;
  }
  SwingReadings take_copy() const {
    std::lock_guard lk(mu_);
    return r_;
  }

 private:
  double cycle_s_;
  mutable std::mutex mu_;
  SwingReadings r_;
};

// The controller's reports wake the main thread; nothing else is done on its thread (but
// keeping the readings).
class Wakeup : public drv::ControllerObserver {
 public:
  Wakeup(StopRequests& s, std::shared_ptr<ReadingLog> readings)
      : s_(s), readings_(std::move(readings)) {}
  void on_event(const drv::Event&) override { s_.poke(); }
  void on_snapshot(const drv::Snapshot& snap) override {
    if (readings_) readings_->add(snap);
    s_.poke();
  }
  void on_command_done(drv::Command, const drv::CommandResult&) override { s_.poke(); }
  void on_run_done(const drv::RunSummary&) override { s_.poke(); }

 private:
  StopRequests& s_;
  std::shared_ptr<ReadingLog> readings_;
};

// ---- run log ------------------------------------------------------------------------------

// Why `path` cannot be this run's log, "" when it can. Checked, and the file created with its
// header, before anything is connected: the run log's own rules (never an input file, a
// device, FIFO or folder; a folder that takes a new file), and the header must reach the file
// (a full disk or a file size limit shows here, not after the drives are enabled).
std::string log_problem(const std::string& path, const std::vector<std::string>& inputs) {
  try {
    drv::RunLog log;
    log.open(path, inputs);  // RunLog::path_problem first, then the header to disk
    log.close();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

void print_violations(const std::vector<drv::Violation>& v) {
  for (const auto& x : v) std::fprintf(stderr, "  limit: %s\n", x.message.c_str());
}

// One line on stderr, redrawn in place on a terminal, every few seconds otherwise.
class Progress {
 public:
  explicit Progress(bool enabled) : enabled_(enabled), tty_(::isatty(2) != 0) {}
  void show(const drv::Snapshot& s) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (!tty_ && now - last_ < 2s) return;
    last_ = now;
    std::fprintf(stderr,
                 "%s[%-8s] t %6.2f / %6.2f s  x1 %8.4f m  x2 %8.4f m  track %6.1f mm  spacing "
                 "%6.1f mm%s",
                 tty_ ? "\r" : "", drv::to_string(s.state), s.plan_time_s, s.plan_duration_s,
                 s.drives[0].actual_position_m, s.drives[1].actual_position_m,
                 1e3 * std::max(std::fabs(s.drives[0].tracking_error_m),
                                std::fabs(s.drives[1].tracking_error_m)),
                 1e3 * s.spacing_error_m, tty_ ? "" : "\n");
    std::fflush(stderr);
    drawn_ = true;
  }
  void done() {
    if (enabled_ && tty_ && drawn_) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_, tty_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_{};
};

// "<drive> is operation enabled by another master" for the first drive that is, before this
// controller armed anything.
std::optional<std::string> enabled_by_other(const drv::Snapshot& s, const drv::DrivesConfig& d) {
  for (int i = 0; i < 2; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (s.drives[k].state == drv::cia402::State::OperationEnabled)
      return drv::Text(drv::texts::kEnabledByOther, {drv::Text::drive(i, d.drives[k].name)}).str();
  }
  return std::nullopt;
}

// A load that already swings refuses every motion but a settle, and the swing is judged only
// once the readings cover a swing period (docs/motion_gate.md): with a swing sensor, watch it
// that long before arming. False when a stop request came meanwhile.
bool watch_swing(drv::DualDriveController& ctl, const RunRequest& r, StopRequests& stops,
                 const char* who) {
  const bool sensor = r.drives.drives[0].sensor || r.drives.drives[1].sensor;
  if (!sensor || r.make_swing_plan) return true;  // a settle measures the swing itself
  const auto covered = [&](double need) {
    const drv::LiveState live = drv::live_state(ctl.snapshot());
    for (std::size_t i = 0; i < 2; ++i) {
      if (r.drives.drives[i].sensor && (!live.swing[i] || live.swing[i]->span_s < need))
        return false;
    }
    return true;
  };
  const drv::LiveState live = drv::live_state(ctl.snapshot());
  const double need =
      r.options.crane ? drv::swing_watch_s(*r.options.crane, live) : drv::kSwingWindow_s;
  if (covered(need)) return true;
  std::fprintf(stderr, "dualcrane %s: watching the swing for %.1f s (one swing period)\n", who,
               need);
  const auto until =
      Clock::now() + std::chrono::milliseconds(static_cast<long long>(need * 1e3)) + 2s;
  stops.wait([&] { return covered(need); }, until);
  return !stops.signal();
}

}  // namespace

void print_swing_and_log(const drv::RunSummary& s) {
  if (s.max_swing_deg) {
    std::printf("measured swing: max %s deg", figure_text(*s.max_swing_deg, 3).c_str());
    if (s.residual_swing_deg) {
      std::printf(", residual %s deg over the %s s after the motion stopped",
                  figure_text(*s.residual_swing_deg, 3).c_str(),
                  figure_text(s.residual_window_s, 3).c_str());
    }
    std::printf("\n");
  }
  if (!s.log_path.empty()) std::printf("run log: %s\n", s.log_path.c_str());
}

std::string describe_link(const drv::DriveConfig& d) {
  switch (d.transport) {
    case drv::Transport::Tcp:
      return d.name + " (tcp " + d.tcp.host + ":" + std::to_string(d.tcp.port) + " unit " +
             std::to_string(d.unit_id) + ")";
    case drv::Transport::Rtu:
      return d.name + " (rtu " + d.serial.device + " unit " + std::to_string(d.unit_id) + ")";
    case drv::Transport::Sim:
      break;
  }
  return d.name + " (built-in simulator)";
}

nlohmann::json violations_json(const std::vector<drv::Violation>& v) {
  auto a = nlohmann::json::array();
  for (const auto& x : v) {
    a.push_back({{"kind", drv::to_string(x.kind)},
                 {"drive", x.drive},
                 {"field", x.field},
                 {"value", x.value},
                 {"limit", x.limit},
                 {"at_s", x.at_s},
                 {"message", x.message}});
  }
  return a;
}

void ignore_broken_pipes() {
  struct sigaction sa {};
  sa.sa_handler = SIG_IGN;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGPIPE, &sa, nullptr);
}

namespace {

using Step = std::optional<RunOutcome>;  // set: the run ended in this phase, with that outcome

std::chrono::milliseconds cfg_ms(double ms) {
  return std::chrono::milliseconds(static_cast<long long>(std::ceil(ms)));
}

// perform_run's phases, in order: connect, watch, plan, arm, replan (a settle), move. Each
// returns the outcome when the run ends there; every end stops both trolleys first.
class RunSession {
 public:
  RunSession(const RunRequest& r, StopRequests& stops)
      : r_(r),
        stops_(stops),
        who_(r.who.c_str()),
        ctl_(r.drives, options(r)),
        readings_(r.make_swing_plan ? std::make_shared<ReadingLog>(r.drives.cycle_period_s())
                                    : nullptr),
        attach_(stops, ctl_),
        progress_(r.progress) {
    ctl_.set_observer(std::make_shared<Wakeup>(stops, readings_));
  }

  Step connect();
  Step watch();
  Step plan();
  Step arm();
  Step replan();
  RunOutcome move();

 private:
  static drv::ControllerOptions options(const RunRequest& r) {
    drv::ControllerOptions opt = r.options;
    opt.log_path = r.log;
    opt.protected_paths = r.inputs;
    return opt;
  }
  RunOutcome fail(int code, const std::string& reason, const std::string& message,
                  const std::vector<drv::Violation>& v = {});
  RunOutcome interrupted(const std::string& when) {
    return fail(kStoppedByFault, "operator_stop", stops_.words() + " " + when);
  }
  void settle();
  void disarm();
  Step check(const drv::MotionPlan& p, bool disarm_on_refusal);
  bool await_run(std::future<drv::RunSummary>& run, Clock::time_point begun, RunOutcome* out);

  const RunRequest& r_;
  StopRequests& stops_;
  const char* who_;
  RunOutcome out_;
  drv::DualDriveController ctl_;
  std::shared_ptr<ReadingLog> readings_;
  const Attach attach_;  // declared after ctl_: lets go of it before ctl_ is destroyed
  Progress progress_;
  std::optional<drv::MotionPlan> plan_;
  std::optional<drv::CheckedPlan> checked_;  // the plan with its verdict, computed once here
};

RunOutcome RunSession::fail(int code, const std::string& reason, const std::string& message,
                            const std::vector<drv::Violation>& v) {
  progress_.done();
  out_.exit_code = code;
  out_.completed = false;
  out_.reason = reason;
  out_.message = message;
  out_.summary.stop_message = message;
  out_.violations = v;
  std::fprintf(stderr, "dualcrane %s: %s: %s\n", who_, reason.c_str(), message.c_str());
  print_violations(v);
  return out_;
}

// After a stop request while connecting or arming: the quick stop has been sent by the
// watcher; wait (bounded) until the controller has left every enabled state.
void RunSession::settle() {
  stops_.apply(ctl_);
  stops_.wait([&] { return drv::idle(ctl_.snapshot().state); },
              Clock::now() + cfg_ms(r_.drives.stop_timeout_ms) + 1s, StopRequests::kIgnore);
}

void RunSession::disarm() {
  auto d = ctl_.disarm();
  if (stops_.wait_future(d, Clock::now() + 5s)) (void)d.get();
}

Step RunSession::connect() {
  double connect_ms = 0;
  for (int i = 0; i < r_.drives.drive_count(); ++i)  // the hoist drives' too
    connect_ms = std::max(connect_ms, r_.drives.drive(i).connect_timeout_ms);
  std::string links;
  for (int i = 0; i < r_.drives.drive_count(); ++i) {
    const bool last = i + 1 == r_.drives.drive_count();
    links += (i == 0 ? "" : last ? " and " : ", ") + describe_link(r_.drives.drive(i));
  }
  std::fprintf(stderr, "dualcrane %s: connecting to %s\n", who_, links.c_str());
  std::future<drv::CommandResult> connected;
  if (!stops_.unless_stopped([&] { connected = ctl_.connect(); })) {
    return interrupted("before connecting; nothing was sent to the drives");
  }
  // A stop request cancels the connect at once; the grace is for the controller to say so.
  // Nothing is enabled while connecting: the links close with the controller.
  if (!stops_.wait_future(connected, Clock::now() + cfg_ms(connect_ms) + 5s, 500ms)) {
    if (stops_.signal()) return interrupted("while connecting; the drives were not enabled");
    return fail(kStoppedByFault, "link_lost", "connecting to the drives did not finish");
  }
  const auto cr = connected.get();
  if (stops_.signal()) return interrupted("while connecting; the drives were not enabled");
  if (!cr.ok) return fail(kStoppedByFault, "link_lost", cr.message);
  return std::nullopt;
}

// The first reading (the plan starts where the trolleys stand), the swing watched, a pair
// another master drives refused, and a settle's swing measured.
Step RunSession::watch() {
  stops_.wait(
      [&] {
        const auto s = ctl_.snapshot();
        return s.drives[0].state != drv::cia402::State::Unknown &&
               s.drives[1].state != drv::cia402::State::Unknown;
      },
      Clock::now() + 5s);
  if (stops_.signal()) {
    settle();
    return interrupted("before arming; the drives were not enabled");
  }
  if (!watch_swing(ctl_, r_, stops_, who_)) {
    settle();
    return interrupted("while watching the swing; the drives were not enabled");
  }
  // A pair another master drives is not planned for: it stands nowhere long enough for a plan
  // to start there, and arming would refuse it anyway (the reason, not a stale start offset).
  if (const auto other = enabled_by_other(ctl_.snapshot(), r_.drives)) {
    settle();
    return fail(kStoppedByFault, "arm_refused", *other + "; nothing was planned or enabled");
  }
  if (r_.make_swing_plan && r_.observe_s > 0) {
    std::fprintf(stderr, "dualcrane %s: measuring the swing for %.1f s\n", who_, r_.observe_s);
    const auto until = Clock::now() + cfg_ms(r_.observe_s * 1e3);
    stops_.wait([&] { return ctl_.snapshot().state == drv::ControllerState::Stopped; }, until);
    if (stops_.signal()) {
      settle();
      return interrupted("while measuring the swing; the drives were not enabled");
    }
  }
  return std::nullopt;
}

// The plan admitted once, here (its verdict travels with it); refused, the run ends with the
// violations (after disarming both when they were armed: nothing moved).
Step RunSession::check(const drv::MotionPlan& p, bool disarm_on_refusal) {
  checked_ = ctl_.admit(p);
  if (auto v = ctl_.check_plan(*checked_); !v.empty()) {
    if (disarm_on_refusal) disarm();
    return fail(kBadInput, "plan_refused", "the plan violates the drives' limits", v);
  }
  return std::nullopt;
}

// Everything is checked before the drives are even enabled.
Step RunSession::plan() {
  if (r_.driven) return std::nullopt;
  const auto s0 = ctl_.snapshot();
  plan_ = r_.make_swing_plan ? r_.make_swing_plan(s0, readings_->take_copy()) : r_.make_plan(s0);
  // Its hook loads are checked from the swing the load has (watch_swing measured it).
  drv::take_measured_swing(*plan_, drv::live_state(s0));
  out_.plan = plan_;
  if (r_.print_plan) {
    std::printf("plan:\n%s\n", plan_->describe().c_str());
    std::fflush(stdout);  // before the stderr lines that follow
  }
  return check(*plan_, false);
}

Step RunSession::arm() {
  std::fprintf(stderr, "dualcrane %s: arming %s\n", who_,
               r_.drives.hoists ? "all four drives (trolleys and hoists)" : "both drives");
  std::future<drv::CommandResult> armed;
  if (!stops_.unless_stopped([&] { armed = ctl_.arm(); })) {
    settle();
    return interrupted("before arming; the drives were not enabled");
  }
  // A stop request during arming sends no further enable step; the controller answers at once.
  const char* cancelled =
      "while arming; arming cancelled, quick stop sent to both, the move was not started";
  if (!stops_.wait_future(armed, Clock::now() + cfg_ms(r_.drives.arm_timeout_ms) + 5s,
                          cfg_ms(r_.drives.stop_timeout_ms) + 1s)) {
    if (stops_.signal()) {
      settle();
      return interrupted(cancelled);
    }
    ctl_.stop("arming did not finish");
    return fail(kStoppedByFault, "arm_refused", "arming did not finish");
  }
  const auto ar = armed.get();
  if (stops_.signal()) {
    // Armed or not, nothing moves after a stop request.
    settle();
    return interrupted(cancelled);
  }
  if (!ar.ok) return fail(kStoppedByFault, "arm_refused", ar.message);
  return std::nullopt;
}

// A settle: the swing has moved on while arming, so the plan that starts is made from it now.
// Whatever refuses it leaves both drives disarmed, nothing having moved.
Step RunSession::replan() {
  if (!r_.make_swing_plan) return std::nullopt;
  try {
    plan_ = r_.make_swing_plan(ctl_.snapshot(), readings_->take_copy());
  } catch (...) {
    disarm();
    throw;
  }
  out_.plan = plan_;
  return check(*plan_, true);
}

// Waits for the run's end (standstill of both confirmed), redrawing the progress line (and
// calling a driven run's `during` at its own period). A stop request reaches the controller
// from the watcher at once. False, with *out set, when the controller did not confirm a stop.
bool RunSession::await_run(std::future<drv::RunSummary>& run, Clock::time_point begun,
                           RunOutcome* out) {
  const auto redraw = ::isatty(2) ? 100ms : 1000ms;
  const auto slice =
      r_.driven ? std::min<Clock::duration>(
                      redraw, std::chrono::duration_cast<Clock::duration>(
                                  std::chrono::duration<double>(r_.driven->during_period_s)))
                : Clock::duration(redraw);
  std::optional<Clock::time_point> give_up;
  bool told_quick = false;
  while (!stops_.wait_future(run, Clock::now() + slice, StopRequests::kIgnore)) {
    if (r_.driven) {
      // Serialised with the signal watcher: no jog command overtakes a stop request.
      const double elapsed = std::chrono::duration<double>(Clock::now() - begun).count();
      if (!stops_.unless_stopped([&] { r_.driven->during(ctl_, elapsed, false); })) {
        r_.driven->during(ctl_, elapsed, true);
      }
    }
    if (!stops_.signal()) {
      progress_.show(ctl_.snapshot());
      continue;
    }
    if (!give_up || (stops_.quick() && !told_quick)) {
      // The controller confirms standstill within its stop_timeout_ms or says it did not.
      if (!give_up) give_up = Clock::now() + cfg_ms(r_.drives.stop_timeout_ms) + 5s;
      progress_.done();
      told_quick = stops_.quick();
      std::fprintf(stderr, "dualcrane %s: %s: %s\n", who_, stops_.words().c_str(),
                   told_quick ? "E-STOP, quick stop of both trolleys"
                              : "shaped stop of both trolleys (a second stop request or "
                                "SIGQUIT: E-STOP, the quick stop)");
    } else if (Clock::now() > *give_up) {
      *out = fail(kStoppedByFault, "stop_timeout",
                  stops_.words() +
                      ": quick stop sent to both, the controller did not confirm "
                      "standstill; check both trolleys");
      return false;
    }
  }
  return true;
}

RunOutcome RunSession::move() {
  std::future<drv::RunSummary> run;
  const auto begun = Clock::now();
  if (!stops_.unless_stopped(
          [&] { run = r_.driven ? r_.driven->begin(ctl_) : ctl_.start(*checked_); })) {
    settle();
    return interrupted("before the move started; quick stop sent to both, nothing moved");
  }
  std::fprintf(stderr, "dualcrane %s: moving\n", who_);
  if (RunOutcome timed_out; !await_run(run, begun, &timed_out)) return timed_out;
  progress_.done();
  const drv::RunSummary s = run.get();
  out_.run_finished = true;
  out_.summary = s;
  if (!s.violations.empty()) {
    return fail(kBadInput, "plan_refused", s.stop_message, s.violations);
  }
  // Leave the drives disabled: the trolleys hold on their brakes, not on a stream of setpoints
  // that ends with this process.
  if (s.completed) disarm();
  out_.completed = s.completed;
  out_.reason = drv::to_string(s.stop_reason);
  out_.message = s.stop_message;
  out_.exit_code = s.completed ? kOk : kStoppedByFault;
  return out_;
}

}  // namespace

RunOutcome perform_run(const RunRequest& r) {
  // From here on every catchable signal is a stop request (also during the checks below:
  // nothing is connected yet then, and the run ends before connecting).
  StopRequests stops;
  // The run log is checked and created before any drive is connected, let alone enabled.
  if (!r.log.empty()) {
    if (auto why = log_problem(r.log, r.inputs); !why.empty()) throw InputError("--log", why);
  }
  RunSession run(r, stops);
  for (Step (RunSession::*phase)() : {&RunSession::connect, &RunSession::watch, &RunSession::plan,
                                      &RunSession::arm, &RunSession::replan}) {
    if (Step ended = (run.*phase)()) return *ended;
  }
  return run.move();
}

}  // namespace dualcrane::cli
