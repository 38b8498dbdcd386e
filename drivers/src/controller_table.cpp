// SPDX-License-Identifier: GPL-3.0-or-later
// The controller's state/command table: one function, read by the controller when it accepts
// or refuses a command and by the GUI and CLI when they offer one; and its tables of states and
// of stop reasons, which the controller, the GUI and the CLI read their names and facts from.
#include <iterator>
#include <string>

#include "dualcrane/drivers/controller.hpp"

namespace dualcrane::drivers {

namespace {

// One row per state, in the enum's order: its identifier and what it means for the drives.
struct StateRow {
  ControllerState state;
  const char* id;  // to_string(): logs and JSON
  bool connecting;
  bool arming;
  bool enabled;   // both drives in operation enabled, under our setpoints
  bool stopping;  // the quick stop's run-out
  bool moving;    // the trolleys may be moving
  bool shaped;    // Stop is a shaped stop to rest
};
using S = ControllerState;
constexpr StateRow kStates[] = {
    // state, id, connecting, arming, enabled, stopping, moving, shaped
    {S::Disconnected, "disconnected", false, false, false, false, false, false},
    {S::Connecting, "connecting", true, false, false, false, false, false},
    {S::Connected, "connected", false, false, false, false, false, false},
    {S::Arming, "arming", false, true, false, false, false, false},
    {S::Armed, "armed", false, false, true, false, false, false},
    {S::Running, "running", false, false, true, false, true, true},
    {S::Stopping, "stopping", false, false, false, true, true, false},
    {S::Stopped, "stopped", false, false, false, false, false, false},
    {S::Jogging, "jogging", false, false, true, false, true, true},
    {S::Decelerating, "decelerating", false, false, true, false, true, true},
};
static_assert(std::size(kStates) == static_cast<std::size_t>(S::Decelerating) + 1);

constexpr bool rows_in_order() {
  for (std::size_t i = 0; i < std::size(kStates); ++i)
    if (static_cast<std::size_t>(kStates[i].state) != i) return false;
  return true;
}
static_assert(rows_in_order());

const StateRow* row(ControllerState s) {
  const auto i = static_cast<std::size_t>(s);
  return i < std::size(kStates) ? &kStates[i] : nullptr;
}

// One row per stop reason, in the enum's order (StopReasonRow says what each column means).
using R = StopReason;
constexpr StopReasonRow kStopReasons[] = {
    // reason, id, name, shaped, latches_unarmed
    {R::None, "none", "none", false, false},
    {R::OperatorStop, "operator_stop", "operator stop", true, false},
    {R::EStop, "estop", "E-STOP", false, true},
    {R::DriveFault, "drive_fault", "drive fault", false, false},
    {R::DriveStateLost, "drive_state_lost", "drive left operation", false, false},
    {R::ReplyTimeout, "reply_timeout", "reply timeout", false, false},
    {R::LinkLost, "link_lost", "link lost", false, false},
    {R::TrackingError, "tracking_error", "tracking error", false, false},
    {R::SpacingError, "spacing_error", "spacing error", false, false},
    {R::StopTimeout, "stop_timeout", "stop timeout", false, false},
    {R::SettleTimeout, "settle_timeout", "settle timeout", false, false},
    {R::LogFailed, "log_failed", "run log failed", false, false},
    {R::ForeignMaster, "foreign_master", "another master", false, false},
    {R::SwingLimit, "swing_limit", "swing limit", false, false},
    {R::Internal, "internal", "internal", false, false},
    // Its shaped stop is check_jog_heartbeat's own, not trigger_stop's.
    {R::JogTimeout, "jog_timeout", "jog timeout", false, false},
    {R::HookOverload, "hook_overload", "hook overload", true, false},
    {R::RopeChanged, "rope_changed", "rope length changed", true, false},
    {R::TiltLimit, "tilt_limit", "tilt limit", false, false},
};
static_assert(std::size(kStopReasons) == static_cast<std::size_t>(R::TiltLimit) + 1);

constexpr bool stop_reasons_in_order() {
  for (std::size_t i = 0; i < std::size(kStopReasons); ++i)
    if (static_cast<std::size_t>(kStopReasons[i].reason) != i) return false;
  return true;
}
static_assert(stop_reasons_in_order());

}  // namespace

const char* to_string(ControllerState s) {
  const StateRow* r = row(s);
  return r ? r->id : "?";
}

bool drives_enabled(ControllerState s) {
  const StateRow* r = row(s);
  return r && r->enabled;
}

bool arming_or_enabled(ControllerState s) {
  const StateRow* r = row(s);
  return r && (r->arming || r->enabled);
}

bool operating(ControllerState s) {
  const StateRow* r = row(s);
  return r && (r->arming || r->enabled || r->stopping);
}

bool trolleys_may_move(ControllerState s) {
  const StateRow* r = row(s);
  return r && r->moving;
}

bool stop_is_shaped(ControllerState s) {
  const StateRow* r = row(s);
  return r && r->shaped;
}

bool idle(ControllerState s) {
  const StateRow* r = row(s);
  return r && !r->connecting && !operating(s);
}

std::span<const StopReasonRow> stop_reasons() {
  return kStopReasons;
}

const StopReasonRow* stop_reason_row(StopReason r) {
  const auto i = static_cast<std::size_t>(r);
  return i < std::size(kStopReasons) ? &kStopReasons[i] : nullptr;
}

const char* to_string(StopReason r) {
  const StopReasonRow* row = stop_reason_row(r);
  return row ? row->id : "?";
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

const char* to_string(Command c) {
  switch (c) {
    case Command::Connect:
      return "connect";
    case Command::Disconnect:
      return "disconnect";
    case Command::Arm:
      return "arm";
    case Command::Disarm:
      return "disarm";
    case Command::Start:
      return "start";
    case Command::Stop:
      return "stop";
    case Command::EStop:
      return "estop";
    case Command::FaultReset:
      return "fault_reset";
    case Command::Jog:
      return "jog";
  }
  return "?";
}

Permission allowed(ControllerState s, bool stop_latched, Command c) {
  const auto no = [&](std::string why) { return Permission{false, std::move(why)}; };
  const std::string in = std::string("not while ") + to_string(s);
  switch (c) {
    case Command::Stop:
    case Command::EStop:
      return {true, ""};  // in every state, always
    case Command::Connect:
      if (s == S::Disconnected || s == S::Connected || s == S::Stopped) return {true, ""};
      return no(in);
    case Command::Disconnect:
      if (s == S::Connected || s == S::Stopped || s == S::Connecting) return {true, ""};
      if (s == S::Disconnected) return no("nothing connected");
      return no(in + "; stop or disarm first");
    case Command::Arm:
      if (stop_latched || s == S::Stopped) return no("stop latched: fault reset first");
      if (s == S::Connected) return {true, ""};
      if (s == S::Disconnected) return no("not connected");
      return no(in);
    case Command::Disarm:
      if (s == S::Armed) return {true, ""};
      if (s == S::Running || s == S::Jogging || s == S::Decelerating) {
        return no(in + "; stop first");
      }
      return no("not armed");
    case Command::Start:
      if (stop_latched || s == S::Stopped) return no("stop latched: fault reset first");
      if (s == S::Armed) return {true, ""};
      if (s == S::Connected) return no("not armed; arm first");
      if (s == S::Disconnected) return no("not connected");
      return no(in);
    case Command::Jog:
      // Armed starts a jog, Jogging takes the new command; a shaped stop is not interrupted.
      if (stop_latched || s == S::Stopped) return no("stop latched: fault reset first");
      if (s == S::Armed || s == S::Jogging) return {true, ""};
      if (s == S::Connected) return no("not armed; arm first");
      if (s == S::Disconnected) return no("not connected");
      return no(in);
    case Command::FaultReset:
      if (s == S::Connected || s == S::Stopped) return {true, ""};
      if (s == S::Disconnected) return no("not connected: the reset needs both drives to answer");
      return no(in);
  }
  return no("unknown command");
}

}  // namespace dualcrane::drivers
