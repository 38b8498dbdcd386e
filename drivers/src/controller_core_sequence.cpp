// SPDX-License-Identifier: GPL-3.0-or-later
// ControllerCore's control-word sequences: arm (with the claim against a second master),
// disarm and the back-out of a failed arm, and the fault reset.
#include "controller_core_detail.hpp"
#include "dualcrane/drivers/controller_core.hpp"

namespace dualcrane::drivers {

using namespace core_detail;

void ControllerCore::arm(double now, std::uint64_t ticket) {
  if (arm_ticket_) return finish(ticket, Command::Arm, false, Text(texts::kArmRunning));
  if (const auto p = allowed(state_, latch_.latched, Command::Arm); !p.ok) {
    return finish(ticket, Command::Arm, false,
                  Text(texts::kNotReadyToArm, {latched_why(Text::permission(p.why))}));
  }
  if (seq_.phase != Phase::None) {
    return finish(ticket, Command::Arm, false,
                  Text(texts::kNotReadyToArm, {Text(texts::kDisarmOrResetInProgress)}));
  }
  for (int i = 0; i < n_; ++i) {
    bool answered = true;
    // Right after connecting the first replies may still be on their way: wait for them
    // (within arm_timeout_ms) rather than refuse.
    if (auto why = drive_not_ready(i, &answered); !why.empty() && answered) {
      return finish(ticket, Command::Arm, false, Text(texts::kNotReadyToArm, {why}));
    }
  }
  arm_ticket_ = ticket;
  seq_.arm_checked = false;
  seq_.phase = Phase::Arming;
  seq_.deadline = now + cfg_.arm_timeout_ms * 1e-3;
  seq_.error = {};
  for (auto& r : d_) {
    r.arm_done = false;
    r.recent_targets.clear();
  }
  latch_.clear_reason();
  set_state(now, ControllerState::Arming);
  step_arming(now);
}

void ControllerCore::disarm(double now, std::uint64_t ticket) {
  if (const auto p = allowed(state_, latch_.latched, Command::Disarm); !p.ok) {
    return finish(ticket, Command::Disarm, false,
                  Text(texts::kCannotDisarm, {Text::permission(p.why)}));
  }
  // A jog run holding at rest.
  if (std::holds_alternative<JogRun>(run_)) finish_run(now, true);
  disarm_ticket_ = ticket;
  seq_.phase = Phase::Disarming;
  seq_.deadline = now + kDisableConfirm_s;
  tracking_valid_ = false;
  // Shutdown (0x06), no quick stop: the trolleys stand still, the drives hold them on their
  // brakes in ready to switch on.
  for (int i = 0; i < n_; ++i) control(i, DriveCommand::Shutdown);
  for (int i = 0; i < n_; ++i) read(i);
  set_state(now, ControllerState::Connected);
}

void ControllerCore::fault_reset(double now, std::uint64_t ticket) {
  if (reset_ticket_) return finish(ticket, Command::FaultReset, false, Text(texts::kResetRunning));
  if (const auto p = allowed(state_, latch_.latched, Command::FaultReset); !p.ok) {
    return finish(ticket, Command::FaultReset, false,
                  Text(texts::kCannotReset, {Text::permission(p.why)}));
  }
  if (seq_.phase != Phase::None) {
    return finish(ticket, Command::FaultReset, false,
                  Text(texts::kCannotReset, {Text(texts::kDisarmInProgress)}));
  }
  for (int i = 0; i < n_; ++i) {
    if (!reachable(i)) {
      return finish(ticket, Command::FaultReset, false,
                    Text(texts::kCannotReset, {Text(texts::kResetNeedsBoth, {who(i)})}));
    }
  }
  reset_ticket_ = ticket;
  seq_.phase = Phase::Resetting;
  seq_.deadline = now + std::max(1.0, cfg_.arm_timeout_ms * 1e-3);
  seq_.error = {};
  for (auto& r : d_) r.reset_step = 0;
  step_reset(now);
}

// A step of the enable sequence for each drive that answered since its previous step.
void ControllerCore::step_arming(double now) {
  if (!seq_.arm_checked) return write_claim(now);
  if (!seq_.claim_checked) {
    for (int i = 0; i < n_; ++i)
      if (!fresh(i)) return;
    if (claim_refused(now)) return;
    seq_.claim_checked = true;
  }
  for (int i = 0; i < n_; ++i) {
    auto& r = d_[static_cast<std::size_t>(i)];
    if (r.arm_done || !fresh(i)) continue;
    switch (r.fb.state) {
      case State::OperationEnabled:
        r.arm_done = true;
        break;
      case State::Fault:
      case State::FaultReactionActive:
      case State::QuickStopActive:
        seq_.error = Text(texts::kReportsWhileArming, {who(i), Text::status(r.fb.status_word)});
        return step_back_out(now, Phase::ArmBackingOut);
      case State::ReadyToSwitchOn:
        control(i, DriveCommand::SwitchOn);
        break;
      case State::SwitchedOn:
        // The target it follows the instant it is enabled: where it stands now.
        setpoint(i, r.fb.position_m, 0.0);
        control(i, DriveCommand::EnableOperation);
        break;
      default:
        control(i, DriveCommand::Shutdown);
        break;
    }
  }
  for (int i = 0; i < n_; ++i)
    if (!d_[static_cast<std::size_t>(i)].arm_done) return;
  hold_armed(now);
}

// The arm's first writes, once both drives answered ready: the watchdog and the claim.
void ControllerCore::write_claim(double now) {
  for (int i = 0; i < n_; ++i) {
    bool answered = true;
    const auto why = drive_not_ready(i, &answered);
    if (!answered) return;                          // the next reply, or the arm timeout
    if (!why.empty()) return refuse_arm(now, why);  // nothing written yet, as arm() would
  }
  seq_.arm_checked = true;
  for (int i = 0; i < n_; ++i) {
    auto& r = d_[static_cast<std::size_t>(i)];
    // The watchdog first, then the target the drive will follow the instant it is enabled:
    // where it stands now. The first state step follows on the next fresh reply.
    auto& q = request(i, RequestKind::WriteCommTimeout);
    q.timeout_s = cfg_.drive(i).comm_loss_timeout_ms * 1e-3;
    ++r.writes_pending;
    // A converter without a target position register is claimed on its speed reference, a
    // few counts that a drive not yet enabled does not follow.
    const DriveConfig& dc = cfg_.drive(i);
    const auto& tp = dc.registers.target_position;
    const double counts = static_cast<double>(claim_counts_);
    if (tp || !dc.speed_reference())
      setpoint(i, r.fb.position_m + counts * (tp ? tp->scale : 0.0), 0.0);
    else
      setpoint(i, r.fb.position_m, counts * dc.registers.target_velocity.scale);
    r.last_step_seq = r.seq;
  }
  seq_.claim_checked = false;
}

// Both drives enabled: Armed, holding where they stand.
void ControllerCore::hold_armed(double now) {
  for (auto& r : d_) {
    r.hold_x = r.fb.position_m;
    r.cmd_x = r.hold_x;
    r.cmd_v = 0;
    r.err = 0;
    r.last_write_ok_t = now;
  }
  spacing_err_ = 0;
  tracking_valid_ = true;
  seq_.phase = Phase::None;
  set_state(now, ControllerState::Armed);
  emit(now, EventKind::Info, -1,
       Text(texts::kArmedHolding, {Text(texts::kPositions, {number_text(d_[0].hold_x) + " m",
                                                            number_text(d_[1].hold_x) + " m"})}));
  if (arm_ticket_) finish(arm_ticket_, Command::Arm, true, {});
}

// An arm that ends before its first control word: nothing to back out of.
void ControllerCore::refuse_arm(double now, const Text& why) {
  seq_.phase = Phase::None;
  set_state(now, ControllerState::Connected);
  if (arm_ticket_) finish(arm_ticket_, Command::Arm, false, Text(texts::kNotReadyToArm, {why}));
}

// Two masters arming at once must not both enable: before its first control word, each writes
// a target of its own (where the trolley stands, plus a few counts that differ between
// controllers; the drive does not follow a target while disabled; on a converter without a
// target register, a reference of that many counts) and reads it back. A master
// that reads back another's target has written no control word yet and refuses to arm.
bool ControllerCore::claim_refused(double now) {
  for (int i = 0; i < n_; ++i) {
    const auto foreign = foreign_target(i);
    if (!foreign) continue;
    const Text why(texts::kClaimedByOther, {who(i), foreign->held_text()});
    emit(now, EventKind::Warning, i, Text(texts::kNotReadyToArm, {why}));
    refuse_arm(now, why);
    return true;
  }
  return false;
}

// Both drives back to ready to switch on (shutdown), confirmed by fresh status words: the
// back-out of a failed arm ("both or neither") and the operator's disarm.
void ControllerCore::step_back_out(double now, Phase phase) {
  if (seq_.phase != phase) {
    seq_.phase = phase;
    seq_.deadline = now + kDisableConfirm_s;
    for (int i = 0; i < n_; ++i) control(i, DriveCommand::Shutdown);
    return;
  }
  bool confirmed = true;
  for (int i = 0; i < n_; ++i) {
    const auto& r = d_[static_cast<std::size_t>(i)];
    if (!reachable(i)) continue;  // its link loss is reported; its watchdog disables it
    if (!fresh(i)) {
      confirmed = false;
    } else if (r.fb.state == State::OperationEnabled) {
      control(i, DriveCommand::Shutdown);  // not yet: say it again
      confirmed = false;
    }
  }
  const bool arm = phase == Phase::ArmBackingOut;
  if (confirmed) {
    seq_.phase = Phase::None;
    tracking_valid_ = false;
    if (arm) {
      set_state(now, ControllerState::Connected);
      emit(now, EventKind::Fault, -1, Text(texts::kArmFailed, {seq_.error}));
      if (arm_ticket_) finish(arm_ticket_, Command::Arm, false, seq_.error);
    } else {
      emit(now, EventKind::Info, -1, Text(texts::kDisarmed));
      if (disarm_ticket_) finish(disarm_ticket_, Command::Disarm, true, {});
    }
    return;
  }
  if (now < seq_.deadline) return;
  // A drive that will not disable on request is stopped the hard way.
  const Text why =
      arm ? Text(texts::kStayedEnabledArm, {seq_.error}) : Text(texts::kStayedEnabledDisarm);
  if (arm) {
    if (arm_ticket_) finish(arm_ticket_, Command::Arm, false, why);
    state_ = ControllerState::Armed;  // so the stop below latches and waits for standstill
  } else if (disarm_ticket_) {
    finish(disarm_ticket_, Command::Disarm, false, why);
  }
  seq_.phase = Phase::None;
  if (!arm) state_ = ControllerState::Armed;
  trigger_stop(now, StopReason::DriveStateLost, why, -1);
}

// A reset writes control words, 0x00 first: sent to a drive that another master (another
// console, another process) runs, it drops that drive out of operation under its load. So
// before the first word both drives must have answered, and neither may report operation
// enabled or move; otherwise the reset is refused, naming the drive, and nothing is written.
// True when the reset ends here (refused) or must wait for the drives' first replies.
bool ControllerCore::refuse_reset_while_moving(double now) {
  for (int i = 0; i < n_; ++i)
    if (d_[static_cast<std::size_t>(i)].reset_step > 0) return false;
  for (int i = 0; i < n_; ++i)  // wait (within seq_.deadline)
    if (!d_[static_cast<std::size_t>(i)].have_fb) return true;
  for (int i = 0; i < n_; ++i) {
    const auto& fb = d_[static_cast<std::size_t>(i)].fb;
    const bool moving = std::fabs(fb.velocity_m_s) > cfg_.standstill_speed_m_s;
    if (fb.state != State::OperationEnabled && !moving) continue;
    seq_.phase = Phase::None;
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
  for (int i = 0; i < n_; ++i) {
    auto& r = d_[static_cast<std::size_t>(i)];
    if (!r.link_up) {
      seq_.error = Text(texts::kLinkLostInReset, {who(i)});
      all_confirmed = false;
      seq_.deadline = now;
      continue;
    }
    if (r.reset_step < 3) {
      if (r.reset_step > 0 && !fresh(i)) {
        all_confirmed = false;
        continue;
      }
      control(i, r.reset_step == 1 ? DriveCommand::FaultReset : DriveCommand::DisableVoltage);
      ++r.reset_step;
      all_confirmed = false;
      continue;
    }
    if (!fresh(i)) {
      all_confirmed = false;
      continue;
    }
    if (latched_state(r.fb.state) || r.fb.state == State::OperationEnabled) {
      seq_.error = in_fault(r.fb.state)
                       ? Text(texts::kStillReportsFault, {who(i), Text::status(r.fb.status_word),
                                                          Text::fault(r.fb.fault_code)})
                       : Text(texts::kStillReports, {who(i), Text::status(r.fb.status_word)});
      all_confirmed = false;
      // Another edge: some drives clear a fault only once its cause has gone.
      if (in_fault(r.fb.state)) r.reset_step = 1;
    }
  }
  if (all_confirmed) {
    seq_.phase = Phase::None;
    const bool was = latch_.latched;
    latch_.clear();
    if (state_ == ControllerState::Stopped) set_state(now, ControllerState::Connected);
    emit(now, EventKind::Info, -1,
         Text(was ? texts::kLatchCleared : texts::kResetConfirmed,
              {Text::status(d_[0].fb.status_word), Text::status(d_[1].fb.status_word)}));
    out_.snapshot_changed = true;
    if (reset_ticket_) finish(reset_ticket_, Command::FaultReset, true, {});
    return;
  }
  if (now < seq_.deadline) return;
  seq_.phase = Phase::None;
  const Text why = seq_.error.empty() ? Text(texts::kResetNotConfirmed)
                                      : Text(texts::kResetNotConfirmedBecause, {seq_.error});
  emit(now, EventKind::Fault, -1, Text(texts::kStaysLatched, {why}));
  if (reset_ticket_) finish(reset_ticket_, Command::FaultReset, false, why);
}
}  // namespace dualcrane::drivers
