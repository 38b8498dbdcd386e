// SPDX-License-Identifier: GPL-3.0-or-later
// The stepped core of the dual-drive controller: construction, the requests and output it
// produces, the snapshot, the commands that are no sequence of their own, and the cycle (tick)
// with its dispatch on the state. The state diagram and the state types head
// controller_core.hpp; the rest of the core is in controller_core_*.cpp.
#include "dualcrane/drivers/controller_core.hpp"

#include <atomic>
#include <random>

#include "controller_core_detail.hpp"

namespace dualcrane::drivers {

using namespace core_detail;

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
  n_ = cfg_.drive_count();
  for (int i = 0; i < n_; ++i) {
    auto& dc = cfg_.drive(i);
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
  for (auto& r : ref_.ramp) r.emplace(std::min(a.jog_speed(), b.jog_speed()), accel);
  if (!cfg_.hoists) return;
  // Each hoist alone on its own limits; both together on the tighter ones (ropes kept equal).
  const auto& h1 = cfg_.drive(2).limits;
  const auto& h2 = cfg_.drive(3).limits;
  for (int k = 0; k < 2; ++k) {
    const auto& l = cfg_.drive(k + 2).limits;
    ref_.hoist[static_cast<std::size_t>(k)].ramp.emplace(l.jog_speed(), l.max_acceleration_m_s2);
  }
  ref_.hoist_joint.emplace(std::min(h1.jog_speed(), h2.jog_speed()),
                           std::min(h1.max_acceleration_m_s2, h2.max_acceleration_m_s2));
}

bool ControllerCore::enabled() const {
  return drives_enabled(state_);
}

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

// The command in the drive's own words (its profile's control word); the state machine above
// speaks only in DriveCommands.
void ControllerCore::control(int i, DriveCommand c, bool urgent, bool stop) {
  auto& r = d_[static_cast<std::size_t>(i)];
  if (!r.link_up) return;
  const std::uint16_t cw = cfg_.drive(i).drive_profile().word(c);
  auto& q = request(i, RequestKind::WriteControl);
  q.control_word = cw;
  q.urgent = urgent;
  r.control_written = cw;
  ++r.writes_pending;
  r.last_step_seq = r.seq;
  if (stop || c == DriveCommand::QuickStop) {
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
  r.recent_targets.emplace_back(x, v);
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
  for (int i = 0; i < n_; ++i) {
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
  for (int i = 0; i < n_; ++i)
    if (d_[static_cast<std::size_t>(i)].qs_pending > 0) return true;
  return false;
}

bool ControllerCore::all_links_up() const {
  for (int i = 0; i < n_; ++i)
    if (!d_[static_cast<std::size_t>(i)].link_up) return false;
  return true;
}

std::optional<double> ControllerCore::rope_length(int k) const {
  const auto kk = static_cast<std::size_t>(k);
  if (cfg_.hoists) {
    const DriveRt& h = d_[kk + 2];
    if (!h.have_fb) return std::nullopt;
    return (*cfg_.hoists)[kk].rope.rope(h.fb.position_m);
  }
  return d_[kk].have_fb ? d_[kk].fb.rope_length_m : std::nullopt;
}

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
  if (!cfg_.drive(i).drive_profile().remote(r.fb.status_word)) {
    return Text(texts::kLocalControl, {who(i), Text::status(r.fb.status_word)});
  }
  if (auto why = comm_loss_not_set(i); !why.empty()) return why;
  if (r.fb.state == State::OperationEnabled && seq_.phase != Phase::Disarming) {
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
  const auto p = allowed(state_, latch_.latched, Command::Arm);
  if (!p.ok) return Text::permission(p.why);
  if (seq_.phase != Phase::None) return Text(texts::kDisarmOrResetInProgress);
  for (int i = 0; i < n_; ++i) {
    if (auto why = drive_not_ready(i, nullptr); !why.empty()) return why;
  }
  return {};
}

Snapshot ControllerCore::snapshot() const {
  Snapshot s;
  const LiveState live = live_state();
  s.state = state_;
  for (int i = 0; i < n_; ++i) {
    DriveSnapshot o = drive_snapshot(i, live);
    if (DrivesConfig::is_hoist(i))
      s.hoists.push_back(std::move(o));
    else
      s.drives[static_cast<std::size_t>(i)] = std::move(o);
  }
  s.plan_time_s = figures_.t;
  s.plan_duration_s = plan_ && !figures_.jog ? plan_->duration_s() : 0;
  const auto* jog = std::get_if<JogRun>(&run_);
  s.jog_command = state_ == ControllerState::Jogging && jog ? jog->cmd : 0.0;
  if (state_ == ControllerState::Jogging && jog) s.hoist_jog_command = jog->hoist_cmd;
  s.jog_at_travel_limit = ref_.limited || ref_.hoist_limited;
  s.spacing_error_m = tracking_valid_ ? spacing_err_ : 0;
  s.max_tracking_error_m = figures_.max_track;
  s.max_spacing_error_m = figures_.max_spacing;
  s.cycles = figures_.cycles;
  s.late_cycles = figures_.late_cycles;
  s.stop_reason = latch_.reason;
  s.stop_message = latch_.text.str();
  s.stop_text = latch_.text;
  s.stop_latched = latch_.latched;
  s.estop_latched = latch_.estop;
  s.tracking_valid = tracking_valid_;
  s.not_ready_text = not_ready_to_arm();
  s.not_ready_to_arm = s.not_ready_text.str();
  s.cycle_lateness_ms = lateness_ms_;
  s.total_cycles = total_cycles_;
  return s;
}

// Drive i as the snapshot shows it (a hoist's crane readings are its trolley's).
DriveSnapshot ControllerCore::drive_snapshot(int i, const LiveState& live) const {
  DriveSnapshot o;
  const auto& r = d_[static_cast<std::size_t>(i)];
  const bool trolley = !DrivesConfig::is_hoist(i);
  const auto k = static_cast<std::size_t>(trolley ? i : i - 2);
  o.name = cfg_.drive(i).name;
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
  if (r.have_fb) o.hook_load_n = r.fb.hook_load_n;
  o.rope_length_m = rope_length(static_cast<int>(k));  // a hoist's too: its crane's rope
  o.profile = cfg_.drive(i).profile;
  if (cfg_.drive(i).speed_reference() && enabled()) o.speed_reference_m_s = r.last_reference;
  if (!trolley) {
    if (r.have_fb) o.ramp_time_s = r.fb.ramp_time_s;
    // A hoist's rest as its position (the rope's through the mapping), as a trolley's is.
    if (std::holds_alternative<JogRun>(run_) &&
        (state_ == ControllerState::Jogging || state_ == ControllerState::Decelerating))
      o.predicted_rest_m = (*cfg_.hoists)[k].rope.position(ref_.hoist[k].rest_l);
    return o;
  }
  o.swing = live.swing[k];
  o.ramp_time_s = live.ramp_time_s[k];
  if (state_ == ControllerState::Jogging || state_ == ControllerState::Decelerating) {
    o.predicted_rest_m = ref_.rest_x[k];
  }
  return o;
}

std::vector<Violation> ControllerCore::violations_for(const CheckedPlan& checked) const {
  auto v = checked.violations();
  bool heard = all_links_up();
  for (int i = 0; i < n_; ++i) heard = heard && d_[static_cast<std::size_t>(i)].have_fb;
  if (heard) {
    for (auto& s : check_live(cfg_, checked.plan(), live_state())) v.push_back(s);
  }
  return v;
}

ControllerCore::StartVerdict ControllerCore::start_verdict(const CheckedPlan& plan) const {
  StartVerdict v;
  v.violations = violations_for(plan);
  // A jog run holding at rest is ended by the start (end_jog_hold), it does not refuse it.
  const bool held_jog = std::holds_alternative<JogRun>(run_) && state_ == ControllerState::Armed;
  if (const auto p = allowed(state_, latch_.latched, Command::Start); !p.ok) {
    v.state = latched_why(Text::permission(p.why));
  } else if (run_active() && !held_jog) {
    v.state = Text(texts::kMoveRunning);
  }
  return v;
}

// A refusal while a stop is latched says which stop, and why, as far as it is known: a second
// console refused a start must be able to tell that it was stopped by another master.
Text ControllerCore::latched_why(const Text& why) const {
  if (!latch_.latched || latch_.reason == StopReason::None) return why;
  return latch_.text.empty()
             ? Text(texts::kLatchedBy, {why, Text::reason(latch_.reason)})
             : Text(texts::kLatchedByBecause, {why, Text::reason(latch_.reason), latch_.text});
}

LiveState ControllerCore::live_state() const {
  LiveState s;
  for (std::size_t i = 0; i < 2; ++i) {
    s.position_m[i] = d_[i].fb.position_m;
    s.swing[i] = d_[i].swing.window();
    if (d_[i].have_fb) s.ramp_time_s[i] = d_[i].fb.ramp_time_s;
    s.rope_length_m[i] = rope_length(static_cast<int>(i));
  }
  return s;
}

void ControllerCore::connect(double now, std::uint64_t ticket) {
  if (const auto p = allowed(state_, latch_.latched, Command::Connect); !p.ok) {
    return finish(ticket, Command::Connect, false,
                  Text(texts::kCannotConnect, {Text::permission(p.why)}));
  }
  if (all_links_up()) {
    return finish(ticket, Command::Connect, true, Text(texts::kAlreadyConnected));
  }
  if (connect_ticket_) return finish(ticket, Command::Connect, false, Text(texts::kConnectRunning));
  connect_ticket_ = ticket;
  connect_errors_.clear();
  connect_remaining_ = 0;
  set_state(now, ControllerState::Connecting);
  for (int i = 0; i < n_; ++i) {
    auto& r = d_[static_cast<std::size_t>(i)];
    if (r.link_up) continue;
    ++connect_remaining_;
    request(i, RequestKind::Connect);
  }
}

void ControllerCore::disconnect(double now, std::uint64_t ticket) {
  if (const auto p = allowed(state_, latch_.latched, Command::Disconnect); !p.ok) {
    return finish(ticket, Command::Disconnect, false,
                  Text(texts::kCannotDisconnect, {Text::permission(p.why)}));
  }
  if (connect_ticket_) finish(connect_ticket_, Command::Connect, false, Text(texts::kDisconnected));
  if (reset_ticket_) finish(reset_ticket_, Command::FaultReset, false, Text(texts::kDisconnected));
  seq_.phase = Phase::None;
  close_links();
  tracking_valid_ = false;
  set_state(now, ControllerState::Disconnected);
  out_.snapshot_changed = true;
  finish(ticket, Command::Disconnect, true, {});
}

void ControllerCore::stop(double now, StopReason reason, const Text& why) {
  trigger_stop(now, reason, why, -1);
}

void ControllerCore::log_failed(double now, const std::string& why) {
  emit(now, EventKind::Fault, -1, Text(texts::kRunLog, {why}));
  if (enabled()) {
    trigger_stop(now, StopReason::LogFailed, Text(texts::kRunLogFailed, {why}), -1);
  }
}

void ControllerCore::warn_late(double now, double lateness_s) {
  const double period = cfg_.cycle_period_s();
  Text why;
  if (lateness_s > period) {
    why = Text(texts::kCycleLate, {ms(lateness_s), number_text(cfg_.cycle_period_ms) + " ms"});
  }
  for (int i = 0; i < n_; ++i) {
    const auto& r = d_[static_cast<std::size_t>(i)];
    const double wd = cfg_.drive(i).comm_loss_timeout_ms * 1e-3;
    if (wd > 0 && r.last_write_ok_t >= 0 && now - r.last_write_ok_t > 0.5 * wd) {
      const Text late(texts::kNoSetpointAck, {who(i), ms(now - r.last_write_ok_t), ms(wd)});
      why = why.empty() ? late : Text(texts::kBoth, {why, late});
    }
  }
  if (why.empty() || now - last_late_warning_t_ < kLateWarningInterval_s) return;
  last_late_warning_t_ = now;
  emit(now, EventKind::Warning, -1, why);
}

// One cycle: the previous one to the log, this one's setpoints from the state's handler, the
// sequences that step on the cycle, then the reads and setpoint writes.
void ControllerCore::tick(double now, double scheduled) {
  const double lateness = std::max(0.0, now - scheduled);
  lateness_ms_ = lateness * 1e3;
  if (state_ == ControllerState::Disconnected || state_ == ControllerState::Connecting) return;
  ++total_cycles_;
  out_.snapshot_changed = true;
  if (enabled()) warn_late(now, lateness);

  // The previous cycle goes to the log before this one starts (a move, its stop, a jog and a
  // jog run's hold at rest).
  if (run_t0()) log_row();
  const double period = cfg_.cycle_period_s();
  cycle_late_ = lateness > std::max(1e-3, 0.1 * period);
  for (int i = 0; i < n_; ++i) {
    const DriveRt& r = d_[static_cast<std::size_t>(i)];
    cycle_late_ = cycle_late_ || r.read_pending || r.writes_pending > 0;
  }

  switch (state_) {
    case ControllerState::Running:  // always a move's (start() begins it with the state)
      tick_move(now, scheduled, std::get<MoveRun>(run_));
      break;
    case ControllerState::Jogging:
    case ControllerState::Decelerating:
      step_jog(now);
      last_tick_ = now;
      break;
    case ControllerState::Armed:
      tick_armed(now);
      break;
    case ControllerState::Stopping:
      tick_stopping(now);
      break;
    case ControllerState::Arming:
      tick_arming(now);
      break;
    default:
      break;
  }
  step_sequence(now);
  exchange();
}

// When the active run's clock started: a move's first cycle, a jog's first command. None
// without a run, or for a move before its first cycle.
std::optional<double> ControllerCore::run_t0() const {
  if (const auto* m = std::get_if<MoveRun>(&run_); m && m->started) return m->t0;
  if (const auto* j = std::get_if<JogRun>(&run_)) return j->t0;
  return std::nullopt;
}

bool ControllerCore::move_started() const {
  const auto* m = std::get_if<MoveRun>(&run_);
  return m && m->started;
}

void ControllerCore::tick_move(double now, double scheduled, MoveRun& m) {
  if (!m.started) {
    m.started = true;
    m.t0 = scheduled;
  }
  // The setpoint is for the instant it is sent: a cycle that wakes late commands where the
  // trolleys should be now, which the drives (extrapolating meanwhile) already are.
  figures_.t = std::max(0.0, now - m.t0);
  ++figures_.cycles;
  if (cycle_late_) ++figures_.late_cycles;
  for (int i = 0; i < 2; ++i) {
    auto& r = d_[static_cast<std::size_t>(i)];
    r.cmd_x = plan_->commanded_position(i, figures_.t);
    r.cmd_v = figures_.t >= plan_->duration_s() ? 0.0 : plan_->commanded_velocity(i, figures_.t);
  }
  // The hoists' references in the same cycle: each rope's profile as hoist position.
  for (int k = 0; k + 2 < n_; ++k) {
    auto& r = d_[static_cast<std::size_t>(k + 2)];
    std::tie(r.cmd_x, r.cmd_v) = hoist_reference(k, figures_.t);
  }
  last_tick_ = now;
}

void ControllerCore::tick_armed(double now) {
  for (auto& r : d_) {
    r.cmd_x = r.hold_x;
    r.cmd_v = 0;
  }
  auto* jog = std::get_if<JogRun>(&run_);
  if (!jog) return;
  // The jog run records the swing at rest for its hold, then completes.
  ++figures_.cycles;
  figures_.t = std::max(0.0, now - jog->t0);
  if (jog->rest_since >= 0 && now - jog->rest_since >= jog->opt.hold_s) finish_run(now, true);
}

void ControllerCore::tick_stopping(double now) {
  if (run_active()) {
    ++figures_.cycles;
    // The log's clock keeps running through the stop; the commanded positions stay frozen.
    // A move stopped before its first cycle has no clock.
    if (const auto t0 = run_t0()) figures_.t = std::max(0.0, now - *t0);
  }
  if (now >= stop_deadline_) finish_stop(now, true);
}

void ControllerCore::tick_arming(double now) {
  if (now < seq_.deadline) return step_arming(now);
  seq_.error = Text(texts::kArmTimeout, {number_text(cfg_.arm_timeout_ms) + " ms"});
  for (int i = 0; i < n_; ++i) {
    const auto& r = d_[static_cast<std::size_t>(i)];
    if (!r.arm_done) {
      seq_.error = Text(
          texts::kBoth,
          {seq_.error, r.have_fb ? Text(texts::kReports, {who(i), Text::status(r.fb.status_word)})
                                 : Text(texts::kReportsNothing, {who(i)})});
    }
  }
  step_back_out(now, Phase::ArmBackingOut);
}

// The sequences that step on the cycle as well as on replies (a back-out begun by the arm
// timeout above takes its first confirmation step in the same cycle).
void ControllerCore::step_sequence(double now) {
  if (state_ == ControllerState::Connected && seq_.phase == Phase::Disarming) {
    step_back_out(now, Phase::Disarming);
  }
  if (state_ == ControllerState::Arming && seq_.phase == Phase::ArmBackingOut) {
    step_back_out(now, Phase::ArmBackingOut);
  }
  if (seq_.phase == Phase::Resetting) step_reset(now);
}

// Both reads first, then both setpoints back to back (the two writes leave within
// microseconds of each other on separate links, and one right after the other on a shared
// bus). Reading before writing makes the target read back the one this controller wrote a
// whole cycle earlier, so another master writing in between is seen, not just one that hits
// the microseconds between our write and our read.
void ControllerCore::exchange() {
  std::array<bool, 4> busy{};
  for (int i = 0; i < n_; ++i) {
    auto& r = d_[static_cast<std::size_t>(i)];
    // Still outstanding from an earlier cycle: send no more behind it (the drive extrapolates).
    busy[static_cast<std::size_t>(i)] = r.read_pending || r.writes_pending > 0;
    if (state_ == ControllerState::Stopping && r.link_up && r.qs_pending == 0 && r.have_fb &&
        r.fb_seq > r.qs_seq && r.fb.state == State::OperationEnabled) {
      // The drive answered after the stop and is still enabled: say it again (a quick stop
      // now, whatever the first word was: the run must end).
      control(i, DriveCommand::QuickStop, true);
    }
    read(i);
  }
  if (enabled()) {
    for (int i = 0; i < n_; ++i) {
      auto& r = d_[static_cast<std::size_t>(i)];
      const double v = speed_reference(i);
      r.prev_cmd_v = r.cmd_v;
      if (busy[static_cast<std::size_t>(i)]) continue;
      r.last_reference = v;
      setpoint(i, r.cmd_x, v);
    }
  }
}

// What drive i is told to run at this cycle. A position drive: the shaped speed, its velocity
// feed-forward. A speed drive closes no position loop of its own, so its reference is the
// shaped speed led by the converter's lag and dead time (v + lead * dv/dt, so the trolley's
// speed is the shaped one when the lag has passed), plus a bounded trim toward the shaped
// position: the supervised tracking error, times the trim gain, within trim_max_m_s.
double ControllerCore::speed_reference(int i) const {
  const auto& r = d_[static_cast<std::size_t>(i)];
  const DriveConfig& dc = cfg_.drive(i);
  if (!dc.speed_reference()) return r.cmd_v;
  const double accel = (r.cmd_v - r.prev_cmd_v) / cfg_.cycle_period_s();
  const double trim = tracking_valid_ && r.have_fb
                          ? std::clamp(-dc.speed.trim_gain_per_s * r.err, -dc.speed.trim_max_m_s,
                                       dc.speed.trim_max_m_s)
                          : 0.0;
  return r.cmd_v + dc.speed.lead_s() * accel + trim;
}

}  // namespace dualcrane::drivers
