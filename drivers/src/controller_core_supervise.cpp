// SPDX-License-Identifier: GPL-3.0-or-later
// ControllerCore's feedback and fault supervision: drive replies, link and reply failures, and
// the checks of every reading (faults, foreign masters, tracking, spacing, swing, hook load).
#include "controller_core_detail.hpp"
#include "dualcrane/drivers/controller_core.hpp"
#include "dualcrane/linkage.hpp"

namespace dualcrane::drivers {

using namespace core_detail;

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
  set_state(now, latch_.latched ? ControllerState::Stopped : ControllerState::Connected);
  for (int k = 0; k < n_; ++k) read(k);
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
  const auto* move = std::get_if<MoveRun>(&run_);
  if (DrivesConfig::is_hoist(i) && state_ == ControllerState::Running && move && move->started) {
    // Against where its rope's profile is now (where it holds, without one).
    r.err = fb.position_m - hoist_reference(i - 2, now - move->t0).first;
  } else if (DrivesConfig::is_hoist(i)) {
    r.err = fb.position_m - (r.cmd_x + r.cmd_v * std::max(0.0, now - last_tick_));
  } else if (state_ == ControllerState::Running && move && move->started) {
    // Against where the plan is now: on a slow bus the reply comes well after the tick and
    // the trolley has moved on by v * delay meanwhile.
    r.err =
        fb.position_m - plan_->commanded_position(i, std::min(now - move->t0, plan_->duration_s()));
  } else if (state_ == ControllerState::Jogging || state_ == ControllerState::Decelerating) {
    // Likewise against the setpoint carried on to now (the drive extrapolates it).
    r.err = fb.position_m - (r.cmd_x + r.cmd_v * std::max(0.0, now - last_tick_));
  } else {
    r.err = fb.position_m - r.cmd_x;
  }
  if (first) latch_from_drives(now);
  supervise(now, i);
  if (state_ == ControllerState::Arming && seq_.phase == Phase::Arming) step_arming(now);
  if (d_[0].have_fb && d_[1].have_fb && d_[0].fb_seq > 0 && d_[1].fb_seq > 0) after_both_read(now);
  check_stopped(now);
}

// A drive found in fault or still in quick stop active when we (re)connect means a stop nobody
// reset: it latches, whoever stopped it (another session, the drive itself).
void ControllerCore::latch_from_drives(double now) {
  if (state_ != ControllerState::Connected && state_ != ControllerState::Stopped) return;
  for (int i = 0; i < n_; ++i) {
    const auto& r = d_[static_cast<std::size_t>(i)];
    if (!r.have_fb || !latched_state(r.fb.state)) continue;
    if (!latch_.latched) {
      const bool fault = in_fault(r.fb.state);
      latch_.set(fault ? StopReason::DriveFault : StopReason::OperatorStop,
                 fault ? Text(texts::kReportsFault, {who(i), Text::status(r.fb.status_word),
                                                     Text::fault(r.fb.fault_code)})
                       : Text(texts::kReportsNotReset, {who(i), Text::status(r.fb.status_word)}));
      emit(now, EventKind::Stop, i, Text(texts::kStopLatched, {latch_.text}));
    }
    set_state(now, ControllerState::Stopped);
  }
}

// The target drive i holds, read back, when it is none of the last targets this controller
// wrote: how far it is from the nearest of them. Compared in the register's own counts, as the
// drive holds it: a metre tolerance would be finer than a coarse register's count (1 mm per
// count) and coarser than a fine one's. A converter without a target position register is
// watched on its speed reference instead, where its process data bring it back.
std::optional<ControllerCore::Foreign> ControllerCore::foreign_target(int i) const {
  const auto& r = d_[static_cast<std::size_t>(i)];
  const DriveConfig& dc = cfg_.drive(i);
  const auto& tp = dc.registers.target_position;
  const bool speed = !tp && dc.speed_reference();
  const std::optional<double>& held = speed ? r.fb.reference_m_s : r.fb.target_position_m;
  if ((!tp && !speed) || !held || r.recent_targets.empty()) return std::nullopt;
  const double scale = speed ? dc.registers.target_velocity.scale : tp->scale;
  double nearest = 1e300;
  for (const auto& [x, v] : r.recent_targets) {
    const double ours = speed ? v : x;
    if (std::llround(ours / scale) == std::llround(*held / scale)) return std::nullopt;
    nearest = std::min(nearest, std::fabs(*held - ours));
  }
  return Foreign{*held, nearest, speed};
}

std::string ControllerCore::Foreign::held_text() const {
  return number_text(held) + (speed ? " m/s" : " m");
}

std::string ControllerCore::Foreign::nearest_text() const {
  return speed ? number_text(std::round(nearest * 1e4) / 10) + " mm/s" : mm(nearest);
}

// A converter whose watchdog is its own parameter (ABB 58.14/58.16) is armed only when, as read
// on connecting, it trips on a fieldbus loss and waits no longer than the drives file's
// comm_loss_timeout_ms (what a drive with a watchdog register is given): then this process
// dying stops the trolley as surely as it does a CiA 402 drive.
Text ControllerCore::comm_loss_not_set(int i) const {
  const auto k = static_cast<std::size_t>(i);
  const DriveConfig& dc = cfg_.drive(i);
  const DriveFeedback& fb = d_[k].fb;
  const DriveProfile& p = dc.drive_profile();
  if (!dc.registers.comm_loss_action || !dc.registers.comm_loss_time) return {};
  const std::string params = std::string(p.comm_loss_action_param) + ", " + p.comm_loss_time_param;
  if (!fb.comm_loss_action || !fb.comm_loss_time_s)
    return Text(texts::kCommLossUnread, {who(i), params});
  const CommLossAction* a = p.comm_loss_action(*fb.comm_loss_action);
  if (!a || !a->stops) {
    const std::string value =
        std::to_string(*fb.comm_loss_action) + (a ? std::string(" ") + a->name : std::string());
    return Text(texts::kCommLossAction,
                {who(i), p.comm_loss_action_param, value, p.stopping_comm_loss_actions()});
  }
  // 0.3 s read in 0.1 s counts is 0.30000000000000004 s: equal to a 300 ms limit.
  const double limit_s = dc.comm_loss_timeout_ms * 1e-3;
  const double t = *fb.comm_loss_time_s;
  if (!(t > 0) || t > limit_s * (1 + 1e-9)) {
    return Text(texts::kCommLossTime, {who(i), p.comm_loss_time_param, number_text(t) + " s",
                                       file_index(i), number_text(dc.comm_loss_timeout_ms)});
  }
  return {};
}

// The watchdog register as read back, in its own counts, against what arming wrote: the drive's
// only protection should this process die must not be switched off or stretched by anyone else.
bool ControllerCore::watchdog_changed(int i) const {
  const auto& dc = cfg_.drive(i);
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
    if (active || (state_ == ControllerState::Arming && seq_.arm_checked)) {
      return trigger_stop(now, StopReason::DriveFault,
                          Text(texts::kFaultStop,
                               {who(i), Text::fault(fb.fault_code), Text::status(fb.status_word)}),
                          i);
    }
    if (state_ == ControllerState::Connected && seq_.phase != Phase::Resetting) {
      // A fault while idle latches too: it must be seen and reset before the next arm.
      latch_from_drives(now);
    }
    return;
  }
  // Before the state: a drive that left operation because another master wrote its control
  // word (a quick stop, a shutdown) was taken over, and that is what the operator must read.
  if (active && control_changed(i)) {
    return trigger_stop(now, StopReason::ForeignMaster,
                        Text(texts::kForeignControl,
                             {who(i), hex_word(*fb.control_word), hex_word(*r.control_written)}),
                        i);
  }
  if (active && !cfg_.drive(i).drive_profile().remote(fb.status_word)) {
    return trigger_stop(now, StopReason::ForeignMaster,
                        Text(texts::kLocalControl, {who(i), Text::status(fb.status_word)}), i);
  }
  if (active && fb.state != State::OperationEnabled) {
    return trigger_stop(now, StopReason::DriveStateLost,
                        Text(texts::kLeftOperation, {who(i), Text::status(fb.status_word)}), i);
  }
  if (state_ == ControllerState::Connected && seq_.phase == Phase::None &&
      fb.state == State::OperationEnabled && !r.foreign_warned) {
    r.foreign_warned = true;
    emit(now, EventKind::Warning, i, Text(texts::kEnabledByOther, {who(i)}));
  }
  if (fb.state != State::OperationEnabled) r.foreign_warned = false;
  if (!active) return;
  if (const auto foreign = foreign_target(i)) {
    return trigger_stop(
        now, StopReason::ForeignMaster,
        Text(texts::kForeignTarget, {who(i), foreign->held_text(), foreign->nearest_text()}), i);
  }
  if (watchdog_changed(i)) {
    const double wrote = cfg_.drive(i).comm_loss_timeout_ms;
    return trigger_stop(
        now, StopReason::ForeignMaster,
        Text(texts::kForeignWatchdog, {who(i), ms(*fb.comm_timeout_s), number_text(wrote) + " ms"}),
        i);
  }
  const double lim = cfg_.drive(i).limits.tracking_error_limit_m;
  if (state_ != ControllerState::Armed)
    figures_.max_track = std::max(figures_.max_track, std::fabs(r.err));
  if (std::fabs(r.err) > lim) {
    return trigger_stop(
        now, StopReason::TrackingError,
        Text(texts::kTrackingError, {who(i), mm(r.err), number_text(fb.position_m) + " m",
                                     number_text(r.cmd_x) + " m", file_index(i), mm(lim)}),
        i);
  }
  // A hoist's readings are its crane's rope (its trolley's swing and load are the trolley's).
  if (DrivesConfig::is_hoist(i)) return check_rope(now, i - 2);
  check_swing(now, i);
  check_hook_load(now, i);
  check_rope(now, i);
}

// A move is shaped and checked for the plan's ropes: a hoist that moves under it (someone else
// runs the hoists) leaves both behind. The stop is the shaped one, as for a hook overload: the
// trolleys' motion is not what is wrong, and a quick stop would swing the load.
void ControllerCore::check_rope(double now, int i) {
  const std::optional<double> rope = rope_length(i);
  if (!rope || state_ != ControllerState::Running || !move_started() || !plan_ || !plan_->crane ||
      plan_->purpose == MotionPurpose::Calibration)
    return;
  // A hoisting move's rope is where its profile is now (its hoist's tracking says the same).
  const auto* move = std::get_if<MoveRun>(&run_);
  const double want = hoisting_ ? hoisting_->rope(i, std::min(now - move->t0, hoisting_->end())).l
                                : rope_lengths(*plan_->crane)[static_cast<std::size_t>(i)];
  const double got = *rope;
  const double tol = cfg_.rope_length_tolerance_m;
  if (std::fabs(got - want) <= tol) return;
  trigger_stop(now, StopReason::RopeChanged,
               Text(texts::kRopeChanged, {who(i), figure_text(got, 5) + " m",
                                          figure_text(want, 5) + " m", number_text(tol) + " m"}),
               i);
}

// The payload's tilt from the two measured ropes (rest_tilt_rad), while the drives follow us.
bool ControllerCore::check_tilt(double now) {
  const std::optional<CraneParams>& crane = supervised_crane();
  if (!cfg_.tilt_limit_deg || !crane || !enabled()) return false;
  const LiveState live = live_state();
  const auto tilt = rest_tilt_rad(*crane, live);
  if (!tilt || std::fabs(*tilt) * kDegPerRad <= *cfg_.tilt_limit_deg) return false;
  trigger_stop(
      now, StopReason::TiltLimit,
      Text(texts::kTiltLimit, {deg(*tilt), figure_text(*live.rope_length_m[0], 5) + " m",
                               figure_text(*live.rope_length_m[1], 5) + " m",
                               figure_text(live.position_m[1] - live.position_m[0], 5) + " m",
                               number_text(*cfg_.tilt_limit_deg) + " deg"}),
      -1);
  return true;
}

// The crane the swing and hook-load limits are measured against: a move's plan carries it; a
// jog has no plan, so set_crane's (without one, the last plan's, if any).
const std::optional<CraneParams>& ControllerCore::supervised_crane() const {
  static const std::optional<CraneParams> none;
  const std::optional<CraneParams>& planned = plan_ ? plan_->crane : none;
  return (figures_.jog && jog_crane_) || !planned ? jog_crane_ : planned;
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
void ControllerCore::check_hook_load(double now, int i) {
  const auto& r = d_[static_cast<std::size_t>(i)];
  const std::optional<CraneParams>& crane = supervised_crane();
  if (!r.fb.hook_load_n || !crane) return;
  const bool moving = (state_ == ControllerState::Running && move_started()) ||
                      state_ == ControllerState::Jogging ||
                      (state_ == ControllerState::Decelerating && !ref_.stop_latches);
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
// tandem lift at a wide spacing is not mistaken for a swinging one; and on the measured ropes
// where both are read, so hoisting (which moves that rest angle) is not either.
void ControllerCore::check_swing(double now, int i) {
  const auto& r = d_[static_cast<std::size_t>(i)];
  const std::optional<CraneParams>& crane = supervised_crane();
  if (!cfg_.swing_limit_deg || !r.fb.swing_rad || !crane) return;
  if (!d_[0].have_fb || !d_[1].have_fb) return;
  CraneParams p = *crane;
  p.trolley_spacing = d_[1].fb.position_m - d_[0].fb.position_m;
  const std::optional<double> l1 = rope_length(0), l2 = rope_length(1);
  if (l1 && l2 && *l1 > 0 && *l2 > 0) set_rope_lengths(p, *l1, *l2);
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
    figures_.max_spacing = std::max(figures_.max_spacing, std::fabs(spacing_err_));
  if (std::fabs(spacing_err_) > cfg_.spacing_error_limit_m) {
    const double act = d_[1].fb.position_m - d_[0].fb.position_m;
    return trigger_stop(now, StopReason::SpacingError,
                        Text(texts::kSpacingError, {mm(spacing_err_), number_text(act) + " m",
                                                    mm(cfg_.spacing_error_limit_m)}),
                        -1);
  }
  if (check_tilt(now)) return;
  auto* move = std::get_if<MoveRun>(&run_);
  if (state_ == ControllerState::Running && move && move->started) check_completed(now, *move);
}
}  // namespace dualcrane::drivers
