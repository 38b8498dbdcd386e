// SPDX-License-Identifier: GPL-3.0-or-later
// ControllerCore's stops: the quick stop (or the shaped one) for every reason, and the wait for
// standstill that ends in Stopped.
#include "controller_core_detail.hpp"
#include "dualcrane/drivers/controller_core.hpp"

namespace dualcrane::drivers {

using namespace core_detail;

// A stop for `reason`, from whichever state: the shaped stop where it applies (see
// shaped_stop_taken), otherwise the quick stop of both drives, handled per state below.
void ControllerCore::trigger_stop(double now, StopReason reason, const Text& why, int drive) {
  if (shaped_stop_taken(now, reason, why, drive)) return;
  if (reason == StopReason::EStop) {
    latch_.set_estop();
  }
  // Every drive, always, whichever one misbehaved: a tandem lift cannot continue on one
  // trolley, nor on its trolleys with a hoist left running (or on its hoists alone).
  bool any_link = false;
  for (int i = 0; i < n_; ++i) any_link = any_link || d_[static_cast<std::size_t>(i)].link_up;
  for (int i = 0; i < n_; ++i) control(i, DriveCommand::QuickStop, true);
  for (int i = 0; i < n_; ++i) read(i);
  if (arming_or_enabled(state_)) return stop_latching(now, reason, why, drive);
  stop_not_armed(now, reason, why, drive, any_link);
}

// The reasons the table marks shaped (the operator's Stop, a hook overload: see check_hook_load
// for why an overload must not be a quick stop) come to a shaped stop while the trolleys move;
// every other reason is a quick stop. True when the stop is (or goes on as) the shaped one.
bool ControllerCore::shaped_stop_taken(double now, StopReason reason, const Text& why, int drive) {
  const StopReasonRow* row = stop_reason_row(reason);
  if (!row || !row->shaped) return false;
  if (state_ == ControllerState::Decelerating) {
    // Already on its way to rest, shaped; a jog timeout's stop now ends latched.
    if (!ref_.stop_latches) {
      ref_.stop_latches = true;
      latch_.set(reason, why);
    }
    emit(now, reason == StopReason::HookOverload ? EventKind::Stop : EventKind::Info, drive,
         Text(texts::kShapedStopContinues, {why}));
    return true;
  }
  const bool moving =
      (state_ == ControllerState::Running && move_started()) || state_ == ControllerState::Jogging;
  return moving && begin_shaped_stop(now, reason, why);
}

// A stop with nothing enabled: the quick stop is sent where a link is up, and it latches only
// a reason the table marks latches_unarmed, the E-STOP (Stopping and Stopped are latched
// already).
void ControllerCore::stop_not_armed(double now, StopReason reason, const Text& why, int drive,
                                    bool any_link) {
  const StopReasonRow* row = stop_reason_row(reason);
  const bool latches = row && row->latches_unarmed;
  switch (state_) {
    case ControllerState::Stopping:
    case ControllerState::Stopped:
      emit(now, EventKind::Stop, drive,
           Text(texts::kQuickStopRepeated, {Text::reason(reason), why}));
      out_.snapshot_changed = true;
      return;
    case ControllerState::Disconnected:
      emit(now, latches ? EventKind::Stop : EventKind::Info, drive,
           Text(latches ? texts::kEStopNothingConnected : texts::kStopNothingConnected, {why}));
      if (latches) {
        latch_.note(reason, why);
      }
      out_.snapshot_changed = true;
      return;
    case ControllerState::Connecting:
      // Cancelled at once: nothing is enabled yet, so closing the links is the whole stop.
      emit(now, EventKind::Stop, drive,
           Text(texts::kConnectCancelledBy, {Text::reason(reason), why}));
      if (latches) {
        latch_.note(reason, why);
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
      if (seq_.phase == Phase::Disarming && disarm_ticket_) {
        finish(disarm_ticket_, Command::Disarm, false, Text(texts::kDisarmInterrupted, {why}));
      }
      if (seq_.phase == Phase::Resetting && reset_ticket_) {
        finish(reset_ticket_, Command::FaultReset, false, Text(texts::kResetInterrupted, {why}));
      }
      seq_.phase = Phase::None;
      if (latches) {
        latch_.note(reason, why);
        set_state(now, ControllerState::Stopped);
      }
      out_.snapshot_changed = true;
      return;
    default:  // the latching states: stop_latching
      return;
  }
}

// Armed, arming or moving: this stop latches, and Stopping waits for both drives' standstill.
void ControllerCore::stop_latching(double now, StopReason reason, const Text& why, int drive) {
  emit(now, EventKind::Stop, drive, Text(texts::kQuickStop, {Text::reason(reason), why}));
  if (state_ == ControllerState::Arming && arm_ticket_) {
    finish(arm_ticket_, Command::Arm, false, Text(texts::kArmingInterrupted, {why}));
  }
  seq_.phase = Phase::None;
  latch_.set(reason, why);
  stop_deadline_ = now + cfg_.stop_timeout_ms * 1e-3;
  set_state(now, ControllerState::Stopping);
  out_.sync_log = true;
  check_stopped(now);
}

void ControllerCore::check_stopped(double now) {
  if (state_ != ControllerState::Stopping) return;
  for (int i = 0; i < n_; ++i) {
    const auto& r = d_[static_cast<std::size_t>(i)];
    // A drive we cannot hear from is left to its own watchdog; waiting longer helps nobody.
    if (!reachable(i)) continue;
    // Standstill only counts from a reply to a read issued after our latest quick stop.
    if (!r.have_fb || r.fb_seq < r.qs_seq) return;
    // A drive taken over locally takes no quick stop from us: at standstill it is stopped as far
    // as this controller can make it (its local operator may still run it).
    const bool ours = cfg_.drive(i).drive_profile().remote(r.fb.status_word);
    if ((ours && r.fb.state == State::OperationEnabled) ||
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
  for (int i = 0; i < n_; ++i) {
    if (!reachable(i)) {
      emit(now, EventKind::Warning, i, Text(texts::kNoStandstillReply, {who(i)}));
    }
  }
  if (run_active()) log_row();
  // Stopped, the frozen setpoints are no reference: a coasting trolley is not a tracking error.
  tracking_valid_ = false;
  set_state(now, ControllerState::Stopped);
  if (run_active()) finish_run(now, false);
}
}  // namespace dualcrane::drivers
