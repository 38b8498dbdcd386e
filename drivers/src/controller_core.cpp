// SPDX-License-Identifier: GPL-3.0-or-later
// The stepped core of the dual-drive controller; the state diagram heads controller_core.hpp.
#include "dualcrane/drivers/controller_core.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <random>

#include "dualcrane/linkage.hpp"
#include "dualcrane/messages.hpp"
#include "input_messages.hpp"

namespace dualcrane::drivers {

using cia402::State;
using detail::number_text;

namespace {

constexpr std::size_t kRecentTargets = 8;
// Disarm and the back-out of a failed arm wait this long for both drives to confirm.
constexpr double kDisableConfirm_s = 1.0;
constexpr double kLateWarningInterval_s = 1.0;
constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

std::string deg(double rad) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f deg", rad * kDegPerRad);
  return buf;
}

std::string mm(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f mm", m * 1e3);
  return buf;
}

std::string hex_word(std::uint16_t w) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%04X", static_cast<unsigned>(w));
  return buf;
}

std::string ms(double s) {
  return number_text(std::round(s * 1e4) / 10) + " ms";
}

bool in_fault(State s) {
  return s == State::Fault || s == State::FaultReactionActive;
}

// Stopped by an earlier stop nobody has reset yet (quick-stop option code 6 keeps it there).
bool latched_state(State s) {
  return in_fault(s) || s == State::QuickStopActive;
}

bool disabled_state(State s) {
  return s == State::SwitchOnDisabled || s == State::ReadyToSwitchOn || s == State::SwitchedOn ||
         s == State::NotReadyToSwitchOn;
}

}  // namespace

namespace {
// 1..15 counts, different for every controller of a process and, by the random start, most
// likely for controllers of different processes (the arm's claim, claim_refused()).
int next_claim_counts() {
  static std::atomic<unsigned> n{std::random_device{}()};
  return 1 + static_cast<int>(n.fetch_add(1) % 15u);
}
}  // namespace

ControllerCore::ControllerCore(DrivesConfig cfg)
    : cfg_(std::move(cfg)), claim_counts_(next_claim_counts()) {
  for (int i = 0; i < 2; ++i) {
    auto& dc = cfg_.drives[static_cast<std::size_t>(i)];
    // Resolve "auto" once so every transport applies the same deadline.
    dc.reply_timeout_ms = cfg_.reply_timeout_s(i) * 1e3;
  }
  build_ramps();
}

// One reference for a tandem: the slower jog speed and the tighter acceleration limit, so
// neither drive is asked for more than its own limits allow, nor either crane (set_crane) more
// hook load than its rating allows.
void ControllerCore::build_ramps() {
  const auto& a = cfg_.drives[0].limits;
  const auto& b = cfg_.drives[1].limits;
  double accel = std::min(a.max_acceleration_m_s2, b.max_acceleration_m_s2);
  if (jog_load_.limited && jog_load_.acceleration_m_s2 > 0)
    accel = std::min(accel, jog_load_.acceleration_m_s2);
  for (auto& r : ramp_) r.emplace(std::min(a.jog_speed(), b.jog_speed()), accel);
}

bool ControllerCore::enabled() const {
  return state_ == ControllerState::Armed || state_ == ControllerState::Running ||
         state_ == ControllerState::Jogging || state_ == ControllerState::Decelerating;
}

// ---- output -------------------------------------------------------------------------------

CoreOutput ControllerCore::take_output() {
  CoreOutput o = std::move(out_);
  out_ = CoreOutput{};
  return o;
}

void ControllerCore::emit(double now, EventKind k, int drive, Text text) {
  out_.events.push_back(make_event(now, k, drive, std::move(text)));
  if (!row_events_.empty()) row_events_ += "; ";
  row_events_ += std::string(to_string(k)) + ": " + out_.events.back().message;
}

void ControllerCore::set_state(double now, ControllerState s) {
  if (s == state_) return;
  state_ = s;
  out_.snapshot_changed = true;
  emit(now, EventKind::StateChange, -1, Text(texts::kControllerState, {Text::state(s)}));
}

void ControllerCore::finish(std::uint64_t& ticket, Command c, bool ok, const Text& msg) {
  out_.done.push_back({ticket, c, {ok, msg.str(), {}, msg}});
  ticket = 0;
}

DriveRequest& ControllerCore::request(int i, RequestKind kind) {
  auto& r = d_[static_cast<std::size_t>(i)];
  DriveRequest q;
  q.drive = i;
  q.kind = kind;
  if (kind != RequestKind::Close) {
    q.id = next_id_++;
    pending_[q.id] = {i, kind, ++r.seq};
  }
  out_.requests.push_back(q);
  return out_.requests.back();
}

void ControllerCore::control(int i, std::uint16_t cw, bool urgent) {
  auto& r = d_[static_cast<std::size_t>(i)];
  if (!r.link_up) return;
  auto& q = request(i, RequestKind::WriteControl);
  q.control_word = cw;
  q.urgent = urgent;
  r.control_written = cw;
  ++r.writes_pending;
  r.last_step_seq = r.seq;
  if (cw == cia402::kQuickStop) {
    r.qs_seq = r.seq;
    ++r.qs_pending;
    pending_[q.id].quick_stop = true;
  }
}

void ControllerCore::setpoint(int i, double x, double v) {
  auto& r = d_[static_cast<std::size_t>(i)];
  if (!r.link_up) return;
  auto& q = request(i, RequestKind::WriteSetpoint);
  q.position_m = x;
  q.velocity_m_s = v;
  ++r.writes_pending;
  r.recent_targets.push_back(x);
  while (r.recent_targets.size() > kRecentTargets) r.recent_targets.pop_front();
}

void ControllerCore::read(int i) {
  auto& r = d_[static_cast<std::size_t>(i)];
  // A read still outstanding from an earlier cycle: do not pile up more behind it.
  if (!r.link_up || r.read_pending) return;
  r.read_pending = true;
  const auto& q = request(i, RequestKind::Read);
  pending_[q.id].cycle = total_cycles_;
}

void ControllerCore::close_links() {
  for (int i = 0; i < 2; ++i) {
    auto& r = d_[static_cast<std::size_t>(i)];
    request(i, RequestKind::Close);
    r.link_up = false;
    r.have_fb = false;
    r.read_pending = false;
    r.writes_pending = 0;
    r.qs_pending = 0;
    r.missed = 0;
  }
  // Replies still on their way belong to the closed links.
  pending_.clear();
}

bool ControllerCore::reachable(int i) const {
  const auto& r = d_[static_cast<std::size_t>(i)];
  return r.link_up && r.missed < cfg_.missed_reply_cycles;
}

bool ControllerCore::quick_stop_in_flight() const {
  return d_[0].qs_pending > 0 || d_[1].qs_pending > 0;
}

// ---- snapshot ------------------------------------------------------------------------------

// Why drive `i` cannot be armed now ("" = it can); `answered` is false when it has not yet
// sent a fresh reply, which arm() waits for rather than refuses.
Text ControllerCore::drive_not_ready(int i, bool* answered) const {
  const auto& r = d_[static_cast<std::size_t>(i)];
  if (answered) *answered = true;
  if (!r.link_up) return Text(texts::kLinkIsDown, {who(i)});
  if (!r.have_fb || r.missed > 0) {
    if (answered) *answered = false;
    return Text(texts::kNoFreshReply, {who(i)});
  }
  if (r.fb.state == State::OperationEnabled && phase_ != Phase::Disarming) {
    return Text(texts::kEnabledByOther, {who(i)});
  }
  if (latched_state(r.fb.state)) {
    return Text(texts::kReportsResetFirst, {who(i), Text::status(r.fb.status_word)});
  }
  if (!disabled_state(r.fb.state)) {
    return Text(texts::kReports, {who(i), Text::status(r.fb.status_word)});
  }
  if (std::fabs(r.fb.velocity_m_s) > cfg_.standstill_speed_m_s) {
    return Text(texts::kMovingArmAtStandstill, {who(i), number_text(r.fb.velocity_m_s) + " m/s"});
  }
  return {};
}

Text ControllerCore::not_ready_to_arm() const {
  const auto p = allowed(state_, latched_, Command::Arm);
  if (!p.ok) return Text::permission(p.why);
  if (phase_ != Phase::None) return Text(texts::kDisarmOrResetInProgress);
  for (int i = 0; i < 2; ++i) {
    if (auto why = drive_not_ready(i, nullptr); !why.empty()) return why;
  }
  return {};
}

Snapshot ControllerCore::snapshot() const {
  Snapshot s;
  const LiveState live = live_state();
  s.state = state_;
  for (std::size_t i = 0; i < 2; ++i) {
    auto& o = s.drives[i];
    const auto& r = d_[i];
    o.name = cfg_.drives[i].name;
    o.link_up = r.link_up;
    o.status_word = r.have_fb ? r.fb.status_word : 0;
    o.state = r.have_fb ? r.fb.state : State::Unknown;
    o.state_text = r.have_fb ? cia402::describe_status(r.fb.status_word) : "no reply yet";
    o.fault_code = r.have_fb ? r.fb.fault_code : 0;
    o.fault_text = cia402::fault_code_name(o.fault_code);
    o.commanded_position_m = r.cmd_x;
    o.commanded_velocity_m_s = r.cmd_v;
    o.actual_position_m = r.fb.position_m;
    o.actual_velocity_m_s = r.fb.velocity_m_s;
    o.tracking_error_m = tracking_valid_ ? r.err : 0;
    o.missed_replies = r.missed;
    o.setpoint_writes = r.setpoint_writes;
    if (r.theta_meas_rad) o.theta_meas_deg = *r.theta_meas_rad * kDegPerRad;
    o.swing = live.swing[i];
    if (r.have_fb) o.hook_load_n = r.fb.hook_load_n;
    if (state_ == ControllerState::Jogging || state_ == ControllerState::Decelerating) {
      o.predicted_rest_m = rest_x_[i];
    }
  }
  s.plan_time_s = plan_t_;
  s.plan_duration_s = plan_ && !jog_run_ ? plan_->duration_s() : 0;
  s.jog_command = state_ == ControllerState::Jogging ? jog_cmd_ : 0.0;
  s.jog_at_travel_limit = jog_limited_;
  s.spacing_error_m = tracking_valid_ ? spacing_err_ : 0;
  s.max_tracking_error_m = max_track_;
  s.max_spacing_error_m = max_spacing_;
  s.cycles = run_cycles_;
  s.late_cycles = late_cycles_;
  s.stop_reason = stop_reason_;
  s.stop_message = stop_text_.str();
  s.stop_text = stop_text_;
  s.stop_latched = latched_;
  s.estop_latched = estop_latched_;
  s.tracking_valid = tracking_valid_;
  s.not_ready_text = not_ready_to_arm();
  s.not_ready_to_arm = s.not_ready_text.str();
  s.cycle_lateness_ms = lateness_ms_;
  s.total_cycles = total_cycles_;
  return s;
}

std::vector<Violation> ControllerCore::violations_for(const CheckedPlan& checked) const {
  auto v = checked.violations();
  if (d_[0].have_fb && d_[1].have_fb && d_[0].link_up && d_[1].link_up) {
    for (auto& s : check_live(cfg_, checked.plan(), live_state())) v.push_back(s);
  }
  return v;
}

ControllerCore::StartVerdict ControllerCore::start_verdict(const CheckedPlan& plan) const {
  StartVerdict v;
  v.violations = violations_for(plan);
  // A jog run holding at rest is ended by the start (end_jog_hold), it does not refuse it.
  const bool held_jog = run_active_ && jog_run_ && state_ == ControllerState::Armed;
  if (const auto p = allowed(state_, latched_, Command::Start); !p.ok) {
    v.state = Text::permission(p.why);
  } else if (run_active_ && !held_jog) {
    v.state = Text(texts::kMoveRunning);
  }
  return v;
}

// ---- the swing the load has now ------------------------------------------------------------

LiveState ControllerCore::live_state() const {
  LiveState s;
  for (std::size_t i = 0; i < 2; ++i) {
    s.position_m[i] = d_[i].fb.position_m;
    s.swing[i] = d_[i].swing.window();
  }
  return s;
}

// ---- commands ------------------------------------------------------------------------------

void ControllerCore::connect(double now, std::uint64_t ticket) {
  if (const auto p = allowed(state_, latched_, Command::Connect); !p.ok) {
    return finish(ticket, Command::Connect, false,
                  Text(texts::kCannotConnect, {Text::permission(p.why)}));
  }
  if (d_[0].link_up && d_[1].link_up) {
    return finish(ticket, Command::Connect, true, Text(texts::kAlreadyConnected));
  }
  if (connect_ticket_) return finish(ticket, Command::Connect, false, Text(texts::kConnectRunning));
  connect_ticket_ = ticket;
  connect_errors_.clear();
  connect_remaining_ = 0;
  set_state(now, ControllerState::Connecting);
  for (int i = 0; i < 2; ++i) {
    auto& r = d_[static_cast<std::size_t>(i)];
    if (r.link_up) continue;
    ++connect_remaining_;
    request(i, RequestKind::Connect);
  }
}

void ControllerCore::disconnect(double now, std::uint64_t ticket) {
  if (const auto p = allowed(state_, latched_, Command::Disconnect); !p.ok) {
    return finish(ticket, Command::Disconnect, false,
                  Text(texts::kCannotDisconnect, {Text::permission(p.why)}));
  }
  if (connect_ticket_) finish(connect_ticket_, Command::Connect, false, Text(texts::kDisconnected));
  if (reset_ticket_) finish(reset_ticket_, Command::FaultReset, false, Text(texts::kDisconnected));
  phase_ = Phase::None;
  close_links();
  tracking_valid_ = false;
  set_state(now, ControllerState::Disconnected);
  out_.snapshot_changed = true;
  finish(ticket, Command::Disconnect, true, {});
}

void ControllerCore::arm(double now, std::uint64_t ticket) {
  if (arm_ticket_) return finish(ticket, Command::Arm, false, Text(texts::kArmRunning));
  if (const auto p = allowed(state_, latched_, Command::Arm); !p.ok) {
    Text why = Text::permission(p.why);
    if (latched_) {
      why = stop_text_.empty()
                ? Text(texts::kLatchedBy, {why, Text::reason(stop_reason_)})
                : Text(texts::kLatchedByBecause, {why, Text::reason(stop_reason_), stop_text_});
    }
    return finish(ticket, Command::Arm, false, Text(texts::kNotReadyToArm, {why}));
  }
  if (phase_ != Phase::None) {
    return finish(ticket, Command::Arm, false,
                  Text(texts::kNotReadyToArm, {Text(texts::kDisarmOrResetInProgress)}));
  }
  for (int i = 0; i < 2; ++i) {
    bool answered = true;
    // Right after connecting the first replies may still be on their way: wait for them
    // (within arm_timeout_ms) rather than refuse.
    if (auto why = drive_not_ready(i, &answered); !why.empty() && answered) {
      return finish(ticket, Command::Arm, false, Text(texts::kNotReadyToArm, {why}));
    }
  }
  arm_ticket_ = ticket;
  arm_checked_ = false;
  phase_ = Phase::Arming;
  phase_deadline_ = now + cfg_.arm_timeout_ms * 1e-3;
  phase_error_ = {};
  for (auto& r : d_) {
    r.arm_done = false;
    r.recent_targets.clear();
  }
  stop_reason_ = StopReason::None;
  stop_text_ = {};
  set_state(now, ControllerState::Arming);
  step_arming(now);
}

void ControllerCore::disarm(double now, std::uint64_t ticket) {
  if (const auto p = allowed(state_, latched_, Command::Disarm); !p.ok) {
    return finish(ticket, Command::Disarm, false,
                  Text(texts::kCannotDisarm, {Text::permission(p.why)}));
  }
  if (run_active_ && jog_run_) finish_run(now, true);  // a jog run holding at rest
  disarm_ticket_ = ticket;
  phase_ = Phase::Disarming;
  phase_deadline_ = now + kDisableConfirm_s;
  tracking_valid_ = false;
  // Shutdown (0x06), no quick stop: the trolleys stand still, the drives hold them on their
  // brakes in ready to switch on.
  for (int i = 0; i < 2; ++i) control(i, cia402::kShutdown);
  for (int i = 0; i < 2; ++i) read(i);
  set_state(now, ControllerState::Connected);
}

void ControllerCore::fault_reset(double now, std::uint64_t ticket) {
  if (reset_ticket_) return finish(ticket, Command::FaultReset, false, Text(texts::kResetRunning));
  if (const auto p = allowed(state_, latched_, Command::FaultReset); !p.ok) {
    return finish(ticket, Command::FaultReset, false,
                  Text(texts::kCannotReset, {Text::permission(p.why)}));
  }
  if (phase_ != Phase::None) {
    return finish(ticket, Command::FaultReset, false,
                  Text(texts::kCannotReset, {Text(texts::kDisarmInProgress)}));
  }
  for (int i = 0; i < 2; ++i) {
    if (!reachable(i)) {
      return finish(ticket, Command::FaultReset, false,
                    Text(texts::kCannotReset, {Text(texts::kResetNeedsBoth, {who(i)})}));
    }
  }
  reset_ticket_ = ticket;
  phase_ = Phase::Resetting;
  phase_deadline_ = now + std::max(1.0, cfg_.arm_timeout_ms * 1e-3);
  phase_error_ = {};
  for (auto& r : d_) r.reset_step = 0;
  step_reset(now);
}

void ControllerCore::end_jog_hold(double now) {
  if (run_active_ && jog_run_ && state_ == ControllerState::Armed) finish_run(now, true);
}

void ControllerCore::start(double now, const CheckedPlan& checked) {
  const StartVerdict verdict = start_verdict(checked);
  RunSummary refused;
  refused.violations = verdict.violations;
  if (!refused.violations.empty()) {
    // The violation's own sentence stays English here; the studio shows each violation from
    // its fields (widgets' violation_text).
    const std::string& first = refused.violations.front().message;
    refused.stop_text =
        refused.violations.size() > 1
            ? Text(texts::kPlanRefusedMore, {first, std::to_string(refused.violations.size() - 1)})
            : Text(texts::kPlanRefused, {first});
    refused.stop_message = refused.stop_text.str();
    emit(now, EventKind::Warning, -1, refused.stop_text);
    out_.run_done = refused;
    return;
  }
  if (!verdict.state.empty()) {
    refused.stop_text = Text(texts::kCannotStart, {verdict.state});
    refused.stop_message = refused.stop_text.str();
    out_.run_done = refused;
    return;
  }
  // A jog run recording the swing at rest ends where a move begins.
  end_jog_hold(now);
  plan_ = checked.plan();
  begin_run(now);
  plan_started_ = false;  // the move starts on the next cycle, so it shares the schedule
  plan_done_ = false;
  emit(now, EventKind::Info, -1, Text(texts::kMoveStarted, {plan_->describe()}));
  set_state(now, ControllerState::Running);
}

void ControllerCore::begin_run(double /*now*/) {
  run_active_ = true;
  jog_run_ = false;
  plan_t_ = 0;
  run_cycles_ = late_cycles_ = 0;
  max_track_ = max_spacing_ = 0;
  swing_ = {};
  stop_reason_ = StopReason::None;
  stop_text_ = {};
  row_events_.clear();
  for (std::size_t i = 0; i < 2; ++i) run_start_x_[i] = d_[i].fb.position_m;
}

void ControllerCore::stop(double now, StopReason reason, const Text& why) {
  trigger_stop(now, reason, why, -1);
}

// ---- jog and shaped stop -------------------------------------------------------------------

void ControllerCore::set_shaper(const Shaper& s) {
  shaper_ = s;
  shapers_stale_ = true;  // rebuilt when the next jog or stop begins, never mid-way
}

void ControllerCore::set_crane(const CraneParams& crane, const JogLoadLimit& limit) {
  jog_crane_ = crane;
  jog_load_ = limit;
  shapers_stale_ = true;  // the ramps too, from the next jog or stop
}

void ControllerCore::build_shapers() {
  if (!shapers_stale_ && rt_[0] && rt_[1]) return;
  for (auto& r : rt_) r.emplace(shaper_, cfg_.cycle_period_s());
  build_ramps();
  shapers_stale_ = false;
}

// Why resting at `rest` would be outside a trolley's travel limits ("" when inside).
Text ControllerCore::travel_problem(const std::array<double, 2>& rest) const {
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& l = cfg_.drives[i].limits;
    if (rest[i] < l.travel_min_m || rest[i] > l.travel_max_m) {
      const bool low = rest[i] < l.travel_min_m;
      return Text(low ? texts::kRestBeyondMin : texts::kRestBeyondMax,
                  {who(static_cast<int>(i)), number_text(rest[i]) + " m", std::to_string(i),
                   number_text(low ? l.travel_min_m : l.travel_max_m) + " m"});
    }
  }
  return {};
}

Permission ControllerCore::jog(double now, double command, const JogOptions& opt) {
  Permission p = allowed(state_, latched_, Command::Jog);
  Text why = Text::permission(p.why);
  if (p.ok && !std::isfinite(command)) {
    why = Text(texts::kJogNotANumber, {number_text(command)});
    p = {false, why.str()};
  }
  // No acceleration keeps both hook loads within their limits: no jog at all.
  if (p.ok && command != 0 && state_ == ControllerState::Armed && jog_load_.limited &&
      jog_load_.acceleration_m_s2 <= 0) {
    why = jog_load_.message;
    p = {false, why.str()};
  }
  // A jog is a motion too: it does not start while the load swings (check_swing_now).
  if (p.ok && command != 0 && state_ == ControllerState::Armed && jog_crane_) {
    if (const auto v = check_swing_now(cfg_, *jog_crane_, live_state())) {
      why = Text(v->message);
      p = {false, v->message};
    }
  }
  if (!p.ok) {
    // A held jog key repeats jog() every cycle or so: the log says why once per reason, the
    // caller still gets the reason with every refusal.
    const std::string reason = why.str();
    if (reason != last_jog_refusal_)
      emit(now, EventKind::Warning, -1, Text(texts::kJogRefused, {why}));
    last_jog_refusal_ = reason;
    return p;
  }
  if (command != 0) last_jog_refusal_.clear();  // a jog that moves: the next refusal is news
  command = std::clamp(command, -1.0, 1.0);
  if (state_ == ControllerState::Armed) {
    if (command == 0) return p;  // a release with nothing jogging
    begin_jog(now, opt);
  }
  jog_cmd_ = command;
  jog_last_cmd_t_ = now;
  out_.snapshot_changed = true;
  return p;
}

void ControllerCore::begin_jog(double now, const JogOptions& opt) {
  if (!(run_active_ && jog_run_)) {
    begin_run(now);
    jog_run_ = true;
    jog_opt_ = opt;
    plan_started_ = true;
    plan_t0_ = now;
    emit(
        now, EventKind::Info, -1,
        Text(texts::kJogStarted,
             {std::string(to_string(shaper_.type)), std::to_string(shaper_.impulses.size()),
              number_text(std::round(shaper_.duration() * 1000) / 1000) + " s",
              number_text(ramp_[0]->v_max()) + " m/s", number_text(ramp_[0]->a_max()) + " m/s^2"}));
    if (jog_load_.limited) emit(now, EventKind::Info, -1, jog_load_.message);
  }
  jog_rest_since_ = -1;
  build_shapers();
  for (std::size_t i = 0; i < 2; ++i) {
    jog_base_x_[i] = d_[i].hold_x;
    rest_x_[i] = d_[i].hold_x;
    ramp_[i]->reset(0);
    rt_[i]->reset(now, 0);
  }
  jog_prev_t_ = now;
  jog_limited_ = false;
  shaped_stop_latches_ = false;
  set_state(now, ControllerState::Jogging);
}

// The operator's Stop while the trolleys move: the reference ramps down from where it is (a
// jog's, or each trolley's current setpoint velocity in a move) through the shaper. False when
// that stop could not end inside the travel limits: the caller quick-stops instead.
bool ControllerCore::begin_shaped_stop(double now, StopReason reason, const Text& why) {
  const double dt = cfg_.cycle_period_s();
  if (state_ == ControllerState::Running) {
    build_shapers();
    std::array<double, 2> rest{};
    for (std::size_t i = 0; i < 2; ++i) {
      // From the last setpoint sent: the reference has stood at its velocity (see docs).
      jog_base_x_[i] = d_[i].cmd_x;
      ramp_[i]->reset(d_[i].cmd_v);
      rt_[i]->reset(last_tick_, d_[i].cmd_v);
      rest[i] = jog_base_x_[i] + rt_[i]->rest_position(*ramp_[i], dt);
    }
    if (const auto problem = travel_problem(rest); !problem.empty()) {
      emit(now, EventKind::Warning, -1, Text(texts::kNoShapedStop, {problem}));
      return false;
    }
    rest_x_ = rest;
    jog_prev_t_ = last_tick_;
    jog_limited_ = false;
  }
  jog_cmd_ = 0;
  shaped_stop_latches_ = true;
  latched_ = true;
  stop_reason_ = reason;
  stop_text_ = why;
  emit(now, EventKind::Stop, -1,
       Text(texts::kShapedStopTo, {Text::reason(reason), why,
                                   Text(texts::kPositions, {number_text(rest_x_[0]) + " m",
                                                            number_text(rest_x_[1]) + " m"})}));
  set_state(now, ControllerState::Decelerating);
  out_.sync_log = true;
  return true;
}

void ControllerCore::step_jog(double now) {
  const double dt = now - jog_prev_t_;
  if (!(dt > 0)) return;
  jog_prev_t_ = now;
  ++run_cycles_;
  if (cycle_late_) ++late_cycles_;
  plan_t_ = std::max(0.0, now - plan_t0_);
  const double nominal = cfg_.cycle_period_s();
  if (state_ == ControllerState::Jogging && jog_cmd_ != 0 &&
      now - jog_last_cmd_t_ > cfg_.jog_heartbeat_ms * 1e-3) {
    stop_reason_ = StopReason::JogTimeout;
    stop_text_ = Text(texts::kNoJogCommand,
                      {ms(now - jog_last_cmd_t_), number_text(cfg_.jog_heartbeat_ms) + " ms"});
    emit(now, EventKind::Stop, -1,
         Text(texts::kShapedStop, {Text::reason(StopReason::JogTimeout), stop_text_}));
    jog_cmd_ = 0;
    shaped_stop_latches_ = false;
    set_state(now, ControllerState::Decelerating);
  }
  double c = state_ == ControllerState::Jogging ? jog_cmd_ : 0.0;
  if (c != 0) {
    // Go on with this command only where both could still stop inside their travel limits.
    std::array<double, 2> rest{};
    for (std::size_t i = 0; i < 2; ++i) {
      RampLimiter next = *ramp_[i];
      const double v = next.step(c, dt);
      rest[i] = jog_base_x_[i] + rt_[i]->rest_position_after(now, v, next, nominal);
    }
    const auto problem = travel_problem(rest);
    if (!problem.empty() && !jog_limited_) {
      emit(now, EventKind::Info, -1, Text(texts::kJogHeldBack, {problem}));
    }
    jog_limited_ = !problem.empty();
    if (jog_limited_) c = 0;
  } else {
    jog_limited_ = false;
  }
  for (std::size_t i = 0; i < 2; ++i) {
    auto& r = d_[i];
    const double v = ramp_[i]->step(c, dt);
    rt_[i]->step(now, v);
    r.cmd_x = jog_base_x_[i] + rt_[i]->position();
    r.cmd_v = rt_[i]->velocity();
    rest_x_[i] = jog_base_x_[i] + rt_[i]->rest_position(*ramp_[i], nominal);
  }
  // At rest held back by a travel limit, with the key still held, the jog goes on (the
  // operator may reverse); a release or a shaped stop ends it.
  const bool ending = state_ == ControllerState::Decelerating || jog_cmd_ == 0;
  if (c == 0 && ending && rt_[0]->at_rest() && rt_[1]->at_rest()) jog_at_rest(now);
}

void ControllerCore::jog_at_rest(double now) {
  for (auto& r : d_) {
    r.hold_x = r.cmd_x;
    r.cmd_v = 0;
  }
  const Text where(texts::kPositions,
                   {number_text(d_[0].hold_x) + " m", number_text(d_[1].hold_x) + " m"});
  if (state_ == ControllerState::Decelerating && shaped_stop_latches_) {
    // At rest now: the quick stop that latches the operator's Stop in the drives too, as any
    // other stop (it moves nothing any more).
    emit(now, EventKind::Stop, -1, Text(texts::kAtRestLatched, {where}));
    for (int i = 0; i < 2; ++i) control(i, cia402::kQuickStop, true);
    stop_deadline_ = now + cfg_.stop_timeout_ms * 1e-3;
    set_state(now, ControllerState::Stopping);
    out_.sync_log = true;
    return;
  }
  const bool timed_out = state_ == ControllerState::Decelerating;
  set_state(now, ControllerState::Armed);
  emit(now, EventKind::Info, -1, Text(texts::kJogAtRest, {where}));
  if (!(run_active_ && jog_run_)) return;
  if (timed_out) {
    finish_run(now, false);
  } else if (jog_opt_.hold_s <= 0) {
    finish_run(now, true);
  } else {
    jog_rest_since_ = now;
  }
}

void ControllerCore::log_failed(double now, const std::string& why) {
  emit(now, EventKind::Fault, -1, Text(texts::kRunLog, {why}));
  if (enabled()) {
    trigger_stop(now, StopReason::LogFailed, Text(texts::kRunLogFailed, {why}), -1);
  }
}

// ---- stopping ------------------------------------------------------------------------------

void ControllerCore::trigger_stop(double now, StopReason reason, const Text& why, int drive) {
  // The operator's Stop and a hook overload come to a shaped stop while the trolleys move (see
  // check_hook_load for why an overload must not be a quick stop); every other reason is one.
  if (reason == StopReason::OperatorStop || reason == StopReason::HookOverload) {
    if (state_ == ControllerState::Decelerating) {
      // Already on its way to rest, shaped; a jog timeout's stop now ends latched.
      if (!shaped_stop_latches_) {
        shaped_stop_latches_ = true;
        latched_ = true;
        stop_reason_ = reason;
        stop_text_ = why;
      }
      emit(now, reason == StopReason::HookOverload ? EventKind::Stop : EventKind::Info, drive,
           Text(texts::kShapedStopContinues, {why}));
      return;
    }
    const bool moving =
        (state_ == ControllerState::Running && plan_started_) || state_ == ControllerState::Jogging;
    if (moving && begin_shaped_stop(now, reason, why)) return;
  }
  if (reason == StopReason::EStop) {
    estop_latched_ = true;
    latched_ = true;
  }
  // Both trolleys, always, whichever one misbehaved: a tandem lift cannot continue on one.
  const bool any_link = d_[0].link_up || d_[1].link_up;
  for (int i = 0; i < 2; ++i) control(i, cia402::kQuickStop, true);
  for (int i = 0; i < 2; ++i) read(i);
  switch (state_) {
    case ControllerState::Stopping:
    case ControllerState::Stopped:
      emit(now, EventKind::Stop, drive,
           Text(texts::kQuickStopRepeated, {Text::reason(reason), why}));
      out_.snapshot_changed = true;
      return;
    case ControllerState::Disconnected:
      emit(now, reason == StopReason::EStop ? EventKind::Stop : EventKind::Info, drive,
           Text(reason == StopReason::EStop ? texts::kEStopNothingConnected
                                            : texts::kStopNothingConnected,
                {why}));
      if (reason == StopReason::EStop) {
        stop_reason_ = reason;
        stop_text_ = why;
      }
      out_.snapshot_changed = true;
      return;
    case ControllerState::Connecting:
      // Cancelled at once: nothing is enabled yet, so closing the links is the whole stop.
      emit(now, EventKind::Stop, drive,
           Text(texts::kConnectCancelledBy, {Text::reason(reason), why}));
      if (reason == StopReason::EStop) {
        stop_reason_ = reason;
        stop_text_ = why;
      }
      close_links();
      if (connect_ticket_) {
        finish(connect_ticket_, Command::Connect, false, Text(texts::kConnectCancelled, {why}));
      }
      set_state(now, ControllerState::Disconnected);
      return;
    case ControllerState::Connected:
      emit(now, EventKind::Stop, drive,
           Text(any_link ? texts::kQuickStop : texts::kQuickStopNoLink,
                {Text::reason(reason), why}));
      if (phase_ == Phase::Disarming && disarm_ticket_) {
        finish(disarm_ticket_, Command::Disarm, false, Text(texts::kDisarmInterrupted, {why}));
      }
      if (phase_ == Phase::Resetting && reset_ticket_) {
        finish(reset_ticket_, Command::FaultReset, false, Text(texts::kResetInterrupted, {why}));
      }
      phase_ = Phase::None;
      if (reason == StopReason::EStop) {
        stop_reason_ = reason;
        stop_text_ = why;
        set_state(now, ControllerState::Stopped);
      }
      out_.snapshot_changed = true;
      return;
    case ControllerState::Arming:
    case ControllerState::Armed:
    case ControllerState::Running:
    case ControllerState::Jogging:
    case ControllerState::Decelerating:
      break;
  }
  // Armed, arming or moving: this stop latches.
  emit(now, EventKind::Stop, drive, Text(texts::kQuickStop, {Text::reason(reason), why}));
  if (state_ == ControllerState::Arming && arm_ticket_) {
    finish(arm_ticket_, Command::Arm, false, Text(texts::kArmingInterrupted, {why}));
  }
  phase_ = Phase::None;
  latched_ = true;
  stop_reason_ = reason;
  stop_text_ = why;
  stop_deadline_ = now + cfg_.stop_timeout_ms * 1e-3;
  set_state(now, ControllerState::Stopping);
  out_.sync_log = true;
  check_stopped(now);
}

void ControllerCore::check_stopped(double now) {
  if (state_ != ControllerState::Stopping) return;
  for (int i = 0; i < 2; ++i) {
    const auto& r = d_[static_cast<std::size_t>(i)];
    // A drive we cannot hear from is left to its own watchdog; waiting longer helps nobody.
    if (!reachable(i)) continue;
    // Standstill only counts from a reply to a read issued after our latest quick stop.
    if (!r.have_fb || r.fb_seq < r.qs_seq) return;
    if (r.fb.state == State::OperationEnabled ||
        std::fabs(r.fb.velocity_m_s) > cfg_.standstill_speed_m_s)
      return;
  }
  finish_stop(now, false);
}

void ControllerCore::finish_stop(double now, bool timed_out) {
  if (state_ != ControllerState::Stopping) return;
  if (timed_out) {
    emit(now, EventKind::Warning, -1,
         Text(texts::kStandstillNotConfirmed, {number_text(cfg_.stop_timeout_ms) + " ms"}));
  }
  for (int i = 0; i < 2; ++i) {
    if (!reachable(i)) {
      emit(now, EventKind::Warning, i, Text(texts::kNoStandstillReply, {who(i)}));
    }
  }
  if (run_active_) log_row();
  // Stopped, the frozen setpoints are no reference: a coasting trolley is not a tracking error.
  tracking_valid_ = false;
  set_state(now, ControllerState::Stopped);
  if (run_active_) finish_run(now, false);
}

void ControllerCore::finish_run(double /*now*/, bool completed) {
  if (!run_active_) return;
  run_active_ = false;
  out_.run_done = summary(completed);
  out_.close_log = true;
  out_.snapshot_changed = true;
}

RunSummary ControllerCore::summary(bool completed) const {
  RunSummary s;
  s.completed = completed;
  s.stop_reason = completed ? StopReason::None : stop_reason_;
  s.stop_text = completed ? Text() : stop_text_;
  s.stop_message = s.stop_text.str();
  s.max_tracking_error_m = max_track_;
  s.max_spacing_error_m = max_spacing_;
  s.cycles = run_cycles_;
  s.late_cycles = late_cycles_;
  s.duration_s = plan_t_;
  s.travel_m = d_[0].fb.position_m - run_start_x_[0];
  for (const SwingMeter& m : swing_) {
    if (m.readings() == 0) continue;
    s.max_swing_deg = std::max(s.max_swing_deg.value_or(0.0), m.max_swing_deg());
    const double res = m.residual_swing_deg();
    if (std::isfinite(res)) {
      s.residual_swing_deg = std::max(s.residual_swing_deg.value_or(0.0), res);
      s.residual_window_s = m.residual_window_s();
    }
  }
  return s;
}

void ControllerCore::log_row() {
  LogRow row;
  row.t_s = plan_t_;
  row.cycle = run_cycles_;
  for (std::size_t i = 0; i < 2; ++i) {
    row.cmd_m[i] = d_[i].cmd_x;
    row.act_m[i] = d_[i].fb.position_m;
    row.cmd_v_m_s[i] = d_[i].cmd_v;
    row.act_v_m_s[i] = d_[i].fb.velocity_m_s;
    row.status[i] = d_[i].fb.status_word;
    if (d_[i].have_fb && d_[i].fb.swing_rad)
      row.theta_meas_deg[i] = *d_[i].fb.swing_rad * kDegPerRad;
    if (d_[i].have_fb) row.hook_load_n[i] = d_[i].fb.hook_load_n;
  }
  // The swing the run leaves, from the readings alone (SwingMeter: no model, bias cancels).
  const bool moving = std::fabs(d_[0].fb.velocity_m_s) > cfg_.standstill_speed_m_s ||
                      std::fabs(d_[1].fb.velocity_m_s) > cfg_.standstill_speed_m_s;
  for (std::size_t i = 0; i < 2; ++i) {
    if (row.theta_meas_deg[i]) swing_[i].add(plan_t_, *row.theta_meas_deg[i], moving);
  }
  row.spacing_error_m = spacing_err_;
  row.late = cycle_late_;
  row.events = std::move(row_events_);
  row_events_.clear();
  out_.log_rows.push_back(std::move(row));
}

// ---- cycle ---------------------------------------------------------------------------------

void ControllerCore::warn_late(double now, double lateness_s) {
  const double period = cfg_.cycle_period_s();
  Text why;
  if (lateness_s > period) {
    why = Text(texts::kCycleLate, {ms(lateness_s), number_text(cfg_.cycle_period_ms) + " ms"});
  }
  for (int i = 0; i < 2; ++i) {
    const auto& r = d_[static_cast<std::size_t>(i)];
    const double wd = cfg_.drives[static_cast<std::size_t>(i)].comm_loss_timeout_ms * 1e-3;
    if (wd > 0 && r.last_write_ok_t >= 0 && now - r.last_write_ok_t > 0.5 * wd) {
      const Text late(texts::kNoSetpointAck, {who(i), ms(now - r.last_write_ok_t), ms(wd)});
      why = why.empty() ? late : Text(texts::kBoth, {why, late});
    }
  }
  if (why.empty() || now - last_late_warning_t_ < kLateWarningInterval_s) return;
  last_late_warning_t_ = now;
  emit(now, EventKind::Warning, -1, why);
}

void ControllerCore::tick(double now, double scheduled) {
  const double lateness = std::max(0.0, now - scheduled);
  lateness_ms_ = lateness * 1e3;
  if (state_ == ControllerState::Disconnected || state_ == ControllerState::Connecting) return;
  ++total_cycles_;
  out_.snapshot_changed = true;
  if (enabled()) warn_late(now, lateness);

  // The previous cycle goes to the log before this one starts (a move, its stop, a jog and a
  // jog run's hold at rest).
  if (run_active_ && plan_started_) log_row();
  const double period = cfg_.cycle_period_s();
  cycle_late_ = lateness > std::max(1e-3, 0.1 * period) || d_[0].read_pending ||
                d_[1].read_pending || d_[0].writes_pending > 0 || d_[1].writes_pending > 0;

  switch (state_) {
    case ControllerState::Running: {
      if (!plan_started_) {
        plan_started_ = true;
        plan_t0_ = scheduled;
      }
      // The setpoint is for the instant it is sent: a cycle that wakes late commands where the
      // trolleys should be now, which the drives (extrapolating meanwhile) already are.
      plan_t_ = std::max(0.0, now - plan_t0_);
      ++run_cycles_;
      if (cycle_late_) ++late_cycles_;
      for (int i = 0; i < 2; ++i) {
        auto& r = d_[static_cast<std::size_t>(i)];
        r.cmd_x = plan_->commanded_position(i, plan_t_);
        r.cmd_v = plan_t_ >= plan_->duration_s() ? 0.0 : plan_->commanded_velocity(i, plan_t_);
      }
      last_tick_ = now;
      break;
    }
    case ControllerState::Jogging:
    case ControllerState::Decelerating:
      step_jog(now);
      last_tick_ = now;
      break;
    case ControllerState::Armed:
      for (auto& r : d_) {
        r.cmd_x = r.hold_x;
        r.cmd_v = 0;
      }
      if (run_active_ && jog_run_) {
        // The jog run records the swing at rest for its hold, then completes.
        ++run_cycles_;
        plan_t_ = std::max(0.0, now - plan_t0_);
        if (jog_rest_since_ >= 0 && now - jog_rest_since_ >= jog_opt_.hold_s) {
          finish_run(now, true);
        }
      }
      break;
    case ControllerState::Stopping:
      if (run_active_) {
        ++run_cycles_;
        // The log's clock keeps running through the stop; the commanded positions stay frozen.
        plan_t_ = std::max(0.0, now - plan_t0_);
      }
      if (now >= stop_deadline_) finish_stop(now, true);
      break;
    case ControllerState::Arming:
      if (now >= phase_deadline_) {
        phase_error_ = Text(texts::kArmTimeout, {number_text(cfg_.arm_timeout_ms) + " ms"});
        for (int i = 0; i < 2; ++i) {
          const auto& r = d_[static_cast<std::size_t>(i)];
          if (!r.arm_done) {
            phase_error_ =
                Text(texts::kBoth,
                     {phase_error_,
                      r.have_fb ? Text(texts::kReports, {who(i), Text::status(r.fb.status_word)})
                                : Text(texts::kReportsNothing, {who(i)})});
          }
        }
        step_back_out(now, Phase::ArmBackingOut);
      } else {
        step_arming(now);
      }
      break;
    default:
      break;
  }
  if (state_ == ControllerState::Connected && phase_ == Phase::Disarming) {
    step_back_out(now, Phase::Disarming);
  }
  if (state_ == ControllerState::Arming && phase_ == Phase::ArmBackingOut) {
    step_back_out(now, Phase::ArmBackingOut);
  }
  if (phase_ == Phase::Resetting) step_reset(now);

  // Both reads first, then both setpoints back to back (the two writes leave within
  // microseconds of each other on separate links, and one right after the other on a shared
  // bus). Reading before writing makes the target read back the one this controller wrote a
  // whole cycle earlier, so another master writing in between is seen, not just one that hits
  // the microseconds between our write and our read.
  std::array<bool, 2> busy{};
  for (int i = 0; i < 2; ++i) {
    auto& r = d_[static_cast<std::size_t>(i)];
    // Still outstanding from an earlier cycle: send no more behind it (the drive extrapolates).
    busy[static_cast<std::size_t>(i)] = r.read_pending || r.writes_pending > 0;
    if (state_ == ControllerState::Stopping && r.link_up && r.qs_pending == 0 && r.have_fb &&
        r.fb_seq > r.qs_seq && r.fb.state == State::OperationEnabled) {
      // The drive answered after the quick stop and is still enabled: say it again.
      control(i, cia402::kQuickStop, true);
    }
    read(i);
  }
  if (enabled()) {
    for (int i = 0; i < 2; ++i) {
      auto& r = d_[static_cast<std::size_t>(i)];
      if (!busy[static_cast<std::size_t>(i)]) setpoint(i, r.cmd_x, r.cmd_v);
    }
  }
}

// A step of the enable sequence for each drive that answered since its previous step.
void ControllerCore::step_arming(double now) {
  if (!arm_checked_) {
    for (int i = 0; i < 2; ++i) {
      bool answered = true;
      const auto why = drive_not_ready(i, &answered);
      if (!answered) return;                          // the next reply, or the arm timeout
      if (!why.empty()) return refuse_arm(now, why);  // nothing written yet, as arm() would
    }
    arm_checked_ = true;
    for (int i = 0; i < 2; ++i) {
      auto& r = d_[static_cast<std::size_t>(i)];
      // The watchdog first, then the target the drive will follow the instant it is enabled:
      // where it stands now. The first state step follows on the next fresh reply.
      auto& q = request(i, RequestKind::WriteCommTimeout);
      q.timeout_s = cfg_.drives[static_cast<std::size_t>(i)].comm_loss_timeout_ms * 1e-3;
      ++r.writes_pending;
      const double count = cfg_.drives[static_cast<std::size_t>(i)].registers.target_position.scale;
      setpoint(i, r.fb.position_m + static_cast<double>(claim_counts_) * count, 0.0);
      r.last_step_seq = r.seq;
    }
    claim_checked_ = false;
    return;
  }
  if (!claim_checked_) {
    if (!fresh(0) || !fresh(1)) return;
    if (claim_refused(now)) return;
    claim_checked_ = true;
  }
  for (int i = 0; i < 2; ++i) {
    auto& r = d_[static_cast<std::size_t>(i)];
    if (r.arm_done || !fresh(i)) continue;
    switch (r.fb.state) {
      case State::OperationEnabled:
        r.arm_done = true;
        break;
      case State::Fault:
      case State::FaultReactionActive:
      case State::QuickStopActive:
        phase_error_ = Text(texts::kReportsWhileArming, {who(i), Text::status(r.fb.status_word)});
        return step_back_out(now, Phase::ArmBackingOut);
      case State::ReadyToSwitchOn:
        control(i, cia402::kSwitchOn);
        break;
      case State::SwitchedOn:
        // The target it follows the instant it is enabled: where it stands now.
        setpoint(i, r.fb.position_m, 0.0);
        control(i, cia402::kEnableOperation);
        break;
      default:
        control(i, cia402::kShutdown);
        break;
    }
  }
  if (!d_[0].arm_done || !d_[1].arm_done) return;
  for (auto& r : d_) {
    r.hold_x = r.fb.position_m;
    r.cmd_x = r.hold_x;
    r.cmd_v = 0;
    r.err = 0;
    r.last_write_ok_t = now;
  }
  spacing_err_ = 0;
  tracking_valid_ = true;
  phase_ = Phase::None;
  set_state(now, ControllerState::Armed);
  emit(now, EventKind::Info, -1,
       Text(texts::kArmedHolding, {Text(texts::kPositions, {number_text(d_[0].hold_x) + " m",
                                                            number_text(d_[1].hold_x) + " m"})}));
  if (arm_ticket_) finish(arm_ticket_, Command::Arm, true, {});
}

// Both drives back to ready to switch on (shutdown), confirmed by fresh status words: the
// back-out of a failed arm ("both or neither") and the operator's disarm.
void ControllerCore::step_back_out(double now, Phase phase) {
  if (phase_ != phase) {
    phase_ = phase;
    phase_deadline_ = now + kDisableConfirm_s;
    for (int i = 0; i < 2; ++i) control(i, cia402::kShutdown);
    return;
  }
  bool confirmed = true;
  for (int i = 0; i < 2; ++i) {
    const auto& r = d_[static_cast<std::size_t>(i)];
    if (!reachable(i)) continue;  // its link loss is reported; its watchdog disables it
    if (!fresh(i)) {
      confirmed = false;
    } else if (r.fb.state == State::OperationEnabled) {
      control(i, cia402::kShutdown);  // not yet: say it again
      confirmed = false;
    }
  }
  const bool arm = phase == Phase::ArmBackingOut;
  if (confirmed) {
    phase_ = Phase::None;
    tracking_valid_ = false;
    if (arm) {
      set_state(now, ControllerState::Connected);
      emit(now, EventKind::Fault, -1, Text(texts::kArmFailed, {phase_error_}));
      if (arm_ticket_) finish(arm_ticket_, Command::Arm, false, phase_error_);
    } else {
      emit(now, EventKind::Info, -1, Text(texts::kDisarmed));
      if (disarm_ticket_) finish(disarm_ticket_, Command::Disarm, true, {});
    }
    return;
  }
  if (now < phase_deadline_) return;
  // A drive that will not disable on request is stopped the hard way.
  const Text why =
      arm ? Text(texts::kStayedEnabledArm, {phase_error_}) : Text(texts::kStayedEnabledDisarm);
  if (arm) {
    if (arm_ticket_) finish(arm_ticket_, Command::Arm, false, why);
    state_ = ControllerState::Armed;  // so the stop below latches and waits for standstill
  } else if (disarm_ticket_) {
    finish(disarm_ticket_, Command::Disarm, false, why);
  }
  phase_ = Phase::None;
  if (!arm) state_ = ControllerState::Armed;
  trigger_stop(now, StopReason::DriveStateLost, why, -1);
}

// A reset writes control words, 0x00 first: sent to a drive that another master (another
// console, another process) runs, it drops that drive out of operation under its load. So
// before the first word both drives must have answered, and neither may report operation
// enabled or move; otherwise the reset is refused, naming the drive, and nothing is written.
// True when the reset ends here (refused) or must wait for the drives' first replies.
bool ControllerCore::refuse_reset_while_moving(double now) {
  if (d_[0].reset_step > 0 || d_[1].reset_step > 0) return false;
  if (!d_[0].have_fb || !d_[1].have_fb) return true;  // wait (within phase_deadline_)
  for (int i = 0; i < 2; ++i) {
    const auto& fb = d_[static_cast<std::size_t>(i)].fb;
    const bool moving = std::fabs(fb.velocity_m_s) > cfg_.standstill_speed_m_s;
    if (fb.state != State::OperationEnabled && !moving) continue;
    phase_ = Phase::None;
    const Text why =
        moving ? Text(texts::kResetWhileMoving, {who(i), number_text(fb.velocity_m_s) + " m/s"})
               : Text(texts::kResetWhileEnabled, {who(i)});
    emit(now, EventKind::Warning, i, Text(texts::kCannotReset, {why}));
    if (reset_ticket_) finish(reset_ticket_, Command::FaultReset, false, why);
    return true;
  }
  return false;
}

// Fault reset, one step per drive per fresh reply: 0x00, then the 0x80 edge, then 0x00, then
// the confirmation that neither drive is in fault, quick stop active or enabled.
void ControllerCore::step_reset(double now) {
  if (refuse_reset_while_moving(now)) return;
  bool all_confirmed = true;
  for (int i = 0; i < 2; ++i) {
    auto& r = d_[static_cast<std::size_t>(i)];
    if (!r.link_up) {
      phase_error_ = Text(texts::kLinkLostInReset, {who(i)});
      all_confirmed = false;
      phase_deadline_ = now;
      continue;
    }
    if (r.reset_step < 3) {
      if (r.reset_step > 0 && !fresh(i)) {
        all_confirmed = false;
        continue;
      }
      control(i, r.reset_step == 1 ? cia402::kFaultReset : cia402::kDisableVoltage);
      ++r.reset_step;
      all_confirmed = false;
      continue;
    }
    if (!fresh(i)) {
      all_confirmed = false;
      continue;
    }
    if (latched_state(r.fb.state) || r.fb.state == State::OperationEnabled) {
      phase_error_ = in_fault(r.fb.state)
                         ? Text(texts::kStillReportsFault, {who(i), Text::status(r.fb.status_word),
                                                            Text::fault(r.fb.fault_code)})
                         : Text(texts::kStillReports, {who(i), Text::status(r.fb.status_word)});
      all_confirmed = false;
      // Another edge: some drives clear a fault only once its cause has gone.
      if (in_fault(r.fb.state)) r.reset_step = 1;
    }
  }
  if (all_confirmed) {
    phase_ = Phase::None;
    const bool was = latched_;
    latched_ = false;
    estop_latched_ = false;
    stop_reason_ = StopReason::None;
    stop_text_ = {};
    if (state_ == ControllerState::Stopped) set_state(now, ControllerState::Connected);
    emit(now, EventKind::Info, -1,
         Text(was ? texts::kLatchCleared : texts::kResetConfirmed,
              {Text::status(d_[0].fb.status_word), Text::status(d_[1].fb.status_word)}));
    out_.snapshot_changed = true;
    if (reset_ticket_) finish(reset_ticket_, Command::FaultReset, true, {});
    return;
  }
  if (now < phase_deadline_) return;
  phase_ = Phase::None;
  const Text why = phase_error_.empty() ? Text(texts::kResetNotConfirmed)
                                        : Text(texts::kResetNotConfirmedBecause, {phase_error_});
  emit(now, EventKind::Fault, -1, Text(texts::kStaysLatched, {why}));
  if (reset_ticket_) finish(reset_ticket_, Command::FaultReset, false, why);
}

// ---- replies -------------------------------------------------------------------------------

void ControllerCore::reply(double now, const DriveReply& rep) {
  const auto it = pending_.find(rep.id);
  if (it == pending_.end()) return;  // for a link closed since
  const Pending p = it->second;
  pending_.erase(it);
  auto& r = d_[static_cast<std::size_t>(p.drive)];
  switch (p.kind) {
    case RequestKind::Connect:
      return on_connect_reply(now, p.drive, rep.result);
    case RequestKind::Read:
      r.read_pending = false;
      if (!rep.result.ok()) return on_failure(now, p.drive, p.kind, rep.result);
      r.fb_seq = p.seq;
      r.fb_cycle = p.cycle;
      return on_read(now, p.drive, rep.feedback);
    case RequestKind::WriteControl:
    case RequestKind::WriteSetpoint:
    case RequestKind::WriteCommTimeout:
      r.writes_pending = std::max(0, r.writes_pending - 1);
      if (p.quick_stop) r.qs_pending = std::max(0, r.qs_pending - 1);
      if (!rep.result.ok()) return on_failure(now, p.drive, p.kind, rep.result);
      if (p.kind == RequestKind::WriteSetpoint) {
        ++r.setpoint_writes;
        r.last_write_ok_t = now;
      }
      return;
    case RequestKind::Close:
      return;
  }
}

void ControllerCore::on_connect_reply(double now, int i, const DriveResult& res) {
  auto& r = d_[static_cast<std::size_t>(i)];
  if (res.ok()) {
    r.link_up = true;
    r.missed = 0;
    r.have_fb = false;
    // Readings from before the link went down say nothing about the swing now.
    r.swing.clear();
    emit(now, EventKind::Info, i, Text(texts::kLinkUp, {who(i)}));
  } else {
    connect_errors_ += (connect_errors_.empty() ? "" : "; ") + res.message;
    emit(now, EventKind::Fault, i, res.message);
  }
  if (--connect_remaining_ > 0) return;
  if (state_ != ControllerState::Connecting) return;
  if (!connect_errors_.empty()) {
    close_links();
    set_state(now, ControllerState::Disconnected);
    if (connect_ticket_) finish(connect_ticket_, Command::Connect, false, Text(connect_errors_));
    return;
  }
  // A stop latched before (or across) the disconnect still holds.
  set_state(now, latched_ ? ControllerState::Stopped : ControllerState::Connected);
  for (int k = 0; k < 2; ++k) read(k);
  if (connect_ticket_) finish(connect_ticket_, Command::Connect, true, {});
}

void ControllerCore::on_failure(double now, int i, RequestKind kind, const DriveResult& res) {
  auto& r = d_[static_cast<std::size_t>(i)];
  const bool active = enabled();
  if (res.code == DriveErrc::Cancelled) return;
  if (res.code == DriveErrc::LinkDown || res.code == DriveErrc::NotConnected) {
    if (!r.link_up) return;
    r.link_up = false;
    r.read_pending = false;
    r.writes_pending = 0;
    r.qs_pending = 0;
    emit(now, EventKind::Fault, i, Text(texts::kLinkLost, {who(i), res.message}));
    if (active || state_ == ControllerState::Arming) {
      trigger_stop(now, StopReason::LinkLost, Text(texts::kLinkLostStop, {who(i), res.message}), i);
    }
    // Nothing reconnects by itself: the operator asks for it with connect().
    check_stopped(now);
    out_.snapshot_changed = true;
    return;
  }
  if (kind != RequestKind::Read) {
    // A late write shows up as a late read of the same cycle; count cycles once, by reads.
    if (res.code == DriveErrc::Timeout) return;
    emit(now, EventKind::Warning, i, Text(texts::kWriteFailed, {who(i), res.message}));
    if (active || state_ == ControllerState::Arming) {
      trigger_stop(now, StopReason::DriveFault, Text(texts::kRejectedWrite, {who(i), res.message}),
                   i);
    }
    return;
  }
  ++r.missed;
  if (res.code != DriveErrc::Timeout)
    emit(now, EventKind::Warning, i, Text(texts::kDriveSays, {who(i), res.message}));
  if (r.missed < cfg_.missed_reply_cycles) return;
  if (!r.reported_silent) {
    r.reported_silent = true;
    emit(now, EventKind::Fault, i,
         Text(texts::kNoValidReply,
              {who(i), std::to_string(r.missed), std::to_string(cfg_.missed_reply_cycles)}));
  }
  if (active || state_ == ControllerState::Arming) {
    trigger_stop(
        now, StopReason::ReplyTimeout,
        Text(texts::kMissedDeadline,
             {who(i), number_text(cfg_.reply_timeout_s(i) * 1e3) + " ms", std::to_string(r.missed),
              std::to_string(cfg_.missed_reply_cycles), res.message}),
        i);
  }
  check_stopped(now);
}

void ControllerCore::on_read(double now, int i, const DriveFeedback& fb) {
  auto& r = d_[static_cast<std::size_t>(i)];
  if (r.missed >= cfg_.missed_reply_cycles)
    emit(now, EventKind::Info, i, Text(texts::kAnswersAgain, {who(i)}));
  r.missed = 0;
  r.reported_silent = false;
  const bool first = !r.have_fb;
  r.fb = fb;
  r.have_fb = true;
  if (fb.swing_rad) {
    r.theta_meas_rad = fb.swing_rad;
    r.swing.add(now, *fb.swing_rad * kDegPerRad);
  }
  if (state_ == ControllerState::Running && plan_ && plan_started_) {
    // Against where the plan is now: on a slow bus the reply comes well after the tick and
    // the trolley has moved on by v * delay meanwhile.
    r.err =
        fb.position_m - plan_->commanded_position(i, std::min(now - plan_t0_, plan_->duration_s()));
  } else if (state_ == ControllerState::Jogging || state_ == ControllerState::Decelerating) {
    // Likewise against the setpoint carried on to now (the drive extrapolates it).
    r.err = fb.position_m - (r.cmd_x + r.cmd_v * std::max(0.0, now - last_tick_));
  } else {
    r.err = fb.position_m - r.cmd_x;
  }
  if (first) latch_from_drives(now);
  supervise(now, i);
  if (state_ == ControllerState::Arming && phase_ == Phase::Arming) step_arming(now);
  if (d_[0].have_fb && d_[1].have_fb && d_[0].fb_seq > 0 && d_[1].fb_seq > 0) after_both_read(now);
  check_stopped(now);
}

// A drive found in fault or still in quick stop active when we (re)connect means a stop nobody
// reset: it latches, whoever stopped it (another session, the drive itself).
void ControllerCore::latch_from_drives(double now) {
  if (state_ != ControllerState::Connected && state_ != ControllerState::Stopped) return;
  for (int i = 0; i < 2; ++i) {
    const auto& r = d_[static_cast<std::size_t>(i)];
    if (!r.have_fb || !latched_state(r.fb.state)) continue;
    if (!latched_) {
      latched_ = true;
      stop_reason_ = in_fault(r.fb.state) ? StopReason::DriveFault : StopReason::OperatorStop;
      stop_text_ = in_fault(r.fb.state)
                       ? Text(texts::kReportsFault, {who(i), Text::status(r.fb.status_word),
                                                     Text::fault(r.fb.fault_code)})
                       : Text(texts::kReportsNotReset, {who(i), Text::status(r.fb.status_word)});
      emit(now, EventKind::Stop, i, Text(texts::kStopLatched, {stop_text_}));
    }
    set_state(now, ControllerState::Stopped);
  }
}

// The target drive i holds, read back, when it is none of the last targets this controller
// wrote: how far it is from the nearest of them. Compared in the register's own counts, as the
// drive holds it: a metre tolerance would be finer than a coarse register's count (1 mm per
// count) and coarser than a fine one's.
std::optional<double> ControllerCore::foreign_target(int i) const {
  const auto& r = d_[static_cast<std::size_t>(i)];
  if (!r.fb.target_position_m || r.recent_targets.empty()) return std::nullopt;
  const double held = *r.fb.target_position_m;
  const double scale = cfg_.drives[static_cast<std::size_t>(i)].registers.target_position.scale;
  double nearest = 1e300;
  for (double x : r.recent_targets) {
    if (std::llround(x / scale) == std::llround(held / scale)) return std::nullopt;
    nearest = std::min(nearest, std::fabs(held - x));
  }
  return nearest;
}

// An arm that ends before its first control word: nothing to back out of.
void ControllerCore::refuse_arm(double now, const Text& why) {
  phase_ = Phase::None;
  set_state(now, ControllerState::Connected);
  if (arm_ticket_) finish(arm_ticket_, Command::Arm, false, Text(texts::kNotReadyToArm, {why}));
}

// Two masters arming at once must not both enable: before its first control word, each writes
// a target of its own (where the trolley stands, plus a few counts that differ between
// controllers; the drive does not follow a target while disabled) and reads it back. A master
// that reads back another's target has written no control word yet and refuses to arm.
bool ControllerCore::claim_refused(double now) {
  for (int i = 0; i < 2; ++i) {
    const auto nearest = foreign_target(i);
    if (!nearest) continue;
    const Text why(
        texts::kClaimedByOther,
        {who(i), number_text(*d_[static_cast<std::size_t>(i)].fb.target_position_m) + " m"});
    emit(now, EventKind::Warning, i, Text(texts::kNotReadyToArm, {why}));
    refuse_arm(now, why);
    return true;
  }
  return false;
}

// The watchdog register as read back, in its own counts, against what arming wrote: the drive's
// only protection should this process die must not be switched off or stretched by anyone else.
bool ControllerCore::watchdog_changed(int i) const {
  const auto& dc = cfg_.drives[static_cast<std::size_t>(i)];
  const auto& fb = d_[static_cast<std::size_t>(i)].fb;
  if (!fb.comm_timeout_s || !dc.registers.comm_timeout) return false;
  const double scale = dc.registers.comm_timeout->scale;
  return std::llround(*fb.comm_timeout_s / scale) !=
         std::llround(dc.comm_loss_timeout_ms * 1e-3 / scale);
}

// Read back after our last control step (fresh), a control word other than that one was
// written by someone else: a halt or a fault-reset bit can change what the drive does without
// its state changing at once.
bool ControllerCore::control_changed(int i) const {
  const auto& r = d_[static_cast<std::size_t>(i)];
  return r.fb.control_word && r.control_written && fresh(i) &&
         *r.fb.control_word != *r.control_written;
}

void ControllerCore::supervise(double now, int i) {
  auto& r = d_[static_cast<std::size_t>(i)];
  const auto& fb = r.fb;
  const bool active = enabled();
  if (in_fault(fb.state)) {
    // Before the arm's first write, its check refuses instead: nothing was enabled to stop.
    if (active || (state_ == ControllerState::Arming && arm_checked_)) {
      return trigger_stop(now, StopReason::DriveFault,
                          Text(texts::kFaultStop,
                               {who(i), Text::fault(fb.fault_code), Text::status(fb.status_word)}),
                          i);
    }
    if (state_ == ControllerState::Connected && phase_ != Phase::Resetting) {
      // A fault while idle latches too: it must be seen and reset before the next arm.
      latch_from_drives(now);
    }
    return;
  }
  if (active && fb.state != State::OperationEnabled) {
    return trigger_stop(now, StopReason::DriveStateLost,
                        Text(texts::kLeftOperation, {who(i), Text::status(fb.status_word)}), i);
  }
  if (state_ == ControllerState::Connected && phase_ == Phase::None &&
      fb.state == State::OperationEnabled && !r.foreign_warned) {
    r.foreign_warned = true;
    emit(now, EventKind::Warning, i, Text(texts::kEnabledByOther, {who(i)}));
  }
  if (fb.state != State::OperationEnabled) r.foreign_warned = false;
  if (!active) return;
  if (const auto nearest = foreign_target(i)) {
    return trigger_stop(now, StopReason::ForeignMaster,
                        Text(texts::kForeignTarget,
                             {who(i), number_text(*fb.target_position_m) + " m", mm(*nearest)}),
                        i);
  }
  if (watchdog_changed(i)) {
    const double wrote = cfg_.drives[static_cast<std::size_t>(i)].comm_loss_timeout_ms;
    return trigger_stop(
        now, StopReason::ForeignMaster,
        Text(texts::kForeignWatchdog, {who(i), ms(*fb.comm_timeout_s), number_text(wrote) + " ms"}),
        i);
  }
  if (control_changed(i)) {
    return trigger_stop(now, StopReason::ForeignMaster,
                        Text(texts::kForeignControl,
                             {who(i), hex_word(*fb.control_word), hex_word(*r.control_written)}),
                        i);
  }
  const double lim = cfg_.drives[static_cast<std::size_t>(i)].limits.tracking_error_limit_m;
  if (state_ != ControllerState::Armed) max_track_ = std::max(max_track_, std::fabs(r.err));
  if (std::fabs(r.err) > lim) {
    return trigger_stop(
        now, StopReason::TrackingError,
        Text(texts::kTrackingError, {who(i), mm(r.err), number_text(fb.position_m) + " m",
                                     number_text(r.cmd_x) + " m", std::to_string(i), mm(lim)}),
        i);
  }
  check_swing(now, i);
  check_hook_load(now, i);
}

// The measured hook load against its crane's limit (the plan's crane: rated load x tandem
// derating) while the trolleys move. The stop is the shaped one, not the quick stop: with the
// payload's weight itself within rating, what lifts a hook load above it during a trolley move
// is the payload's acceleration and swing (the rope carries m (g + a) and the centripetal
// m l theta'^2 of the swing). A quick stop decelerates at the drives' quick-stop rate, above
// the plan's, and leaves the load swinging at about a / g rad, which loads the hook further
// for every swing period that follows; the shaped stop decelerates within the acceleration
// limit through the shaper and leaves no swing. It ends in a latched quick stop at rest as
// every stop does, and it is a quick stop at once where it could not end inside the travel
// limits (begin_shaped_stop) or when any other fault comes meanwhile.
// The crane the swing and hook-load limits are measured against: a move's plan carries it; a
// jog has no plan, so set_crane's (without one, the last plan's, if any).
const std::optional<CraneParams>& ControllerCore::supervised_crane() const {
  static const std::optional<CraneParams> none;
  const std::optional<CraneParams>& planned = plan_ ? plan_->crane : none;
  return (jog_run_ && jog_crane_) || !planned ? jog_crane_ : planned;
}

void ControllerCore::check_hook_load(double now, int i) {
  const auto& r = d_[static_cast<std::size_t>(i)];
  const std::optional<CraneParams>& crane = supervised_crane();
  if (!r.fb.hook_load_n || !crane) return;
  const bool moving = (state_ == ControllerState::Running && plan_started_) ||
                      state_ == ControllerState::Jogging ||
                      (state_ == ControllerState::Decelerating && !shaped_stop_latches_);
  if (!moving) return;
  const CraneRating& rating = crane->rating;
  const auto limit = hook_load_limit(rating, i);
  const double load = *r.fb.hook_load_n;
  if (!limit || load <= *limit) return;
  const auto kn = [](double n) { return figure_text(n * 1e-3, 4) + " kN"; };
  trigger_stop(now, StopReason::HookOverload,
               Text(texts::kHookOverload, {who(i), kn(load), kn(*limit), std::to_string(i),
                                           kn((*rating.rated_loads)[static_cast<std::size_t>(i)]),
                                           figure_text(rating.tandem_derating), kn(load - *limit)}),
               i);
}

// The swing is the measured rope angle minus where that rope hangs at rest for the trolleys'
// actual spacing (the plan's crane; rope 2 leans the other way, theta2_eq = -theta1_eq), so a
// tandem lift at a wide spacing is not mistaken for a swinging one.
void ControllerCore::check_swing(double now, int i) {
  const auto& r = d_[static_cast<std::size_t>(i)];
  const std::optional<CraneParams>& crane = supervised_crane();
  if (!cfg_.swing_limit_deg || !r.fb.swing_rad || !crane) return;
  if (!d_[0].have_fb || !d_[1].have_fb) return;
  CraneParams p = *crane;
  p.trolley_spacing = d_[1].fb.position_m - d_[0].fb.position_m;
  const Angles eq = Linkage::equilibrium(p);
  const double rest = i == 0 ? eq.theta1 : eq.theta2;
  if (!std::isfinite(rest)) return;  // no assembly at this spacing: the spacing error says so
  const double swing = *r.fb.swing_rad - rest;
  const double limit = *cfg_.swing_limit_deg / kDegPerRad;
  if (std::fabs(swing) <= limit) return;
  trigger_stop(now, StopReason::SwingLimit,
               Text(texts::kSwingLimit, {who(i), deg(swing), deg(*r.fb.swing_rad), deg(rest),
                                         number_text(p.trolley_spacing) + " m",
                                         number_text(*cfg_.swing_limit_deg) + " deg"}),
               i);
}

void ControllerCore::after_both_read(double now) {
  if (!tracking_valid_) return;
  // Only two readings of the same cycle make a spacing: a silent drive's last reading against
  // the other's fresh one would report its silence as a spacing error (its own reason,
  // reply_timeout, follows after missed_reply_cycles).
  if (d_[0].fb_cycle != d_[1].fb_cycle) return;
  // (x2 - x1) - (x2_cmd - x1_cmd), each side at its own sampling instant.
  spacing_err_ = d_[1].err - d_[0].err;
  if (!enabled()) return;
  if (state_ != ControllerState::Armed)
    max_spacing_ = std::max(max_spacing_, std::fabs(spacing_err_));
  if (std::fabs(spacing_err_) > cfg_.spacing_error_limit_m) {
    const double act = d_[1].fb.position_m - d_[0].fb.position_m;
    return trigger_stop(now, StopReason::SpacingError,
                        Text(texts::kSpacingError, {mm(spacing_err_), number_text(act) + " m",
                                                    mm(cfg_.spacing_error_limit_m)}),
                        -1);
  }
  if (state_ == ControllerState::Running && plan_started_) check_completed(now);
}

void ControllerCore::check_completed(double now) {
  if (plan_t_ < plan_->duration_s()) return;
  if (!plan_done_) {
    plan_done_ = true;
    settle_deadline_ = now + cfg_.settle_timeout_ms * 1e-3;
  }
  bool settled = true;
  for (std::size_t i = 0; i < 2; ++i) {
    settled = settled && std::fabs(d_[i].fb.velocity_m_s) <= cfg_.standstill_speed_m_s &&
              std::fabs(d_[i].fb.position_m - d_[i].cmd_x) <=
                  std::min(cfg_.drives[i].limits.tracking_error_limit_m, 0.005);
  }
  if (settled) {
    for (auto& r : d_) r.hold_x = r.cmd_x;
    log_row();
    emit(now, EventKind::MoveCompleted, -1,
         Text(texts::kMoveCompleted, {number_text(std::round(plan_t_ * 1000) / 1000) + " s",
                                      mm(max_track_), mm(max_spacing_)}));
    set_state(now, ControllerState::Armed);
    finish_run(now, true);
    return;
  }
  if (now >= settle_deadline_) {
    trigger_stop(now, StopReason::SettleTimeout,
                 Text(texts::kSettleTimeout, {number_text(cfg_.settle_timeout_ms) + " ms"}), -1);
  }
}

}  // namespace dualcrane::drivers
