// SPDX-License-Identifier: GPL-3.0-or-later
// The controller's state/command table: one function, read by the controller when it accepts
// or refuses a command and by the GUI and CLI when they offer one.
#include <string>

#include "dualcrane/drivers/controller.hpp"

namespace dualcrane::drivers {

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
    case ControllerState::Jogging:
      return "jogging";
    case ControllerState::Decelerating:
      return "decelerating";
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
    case StopReason::SwingLimit:
      return "swing_limit";
    case StopReason::Internal:
      return "internal";
    case StopReason::JogTimeout:
      return "jog_timeout";
    case StopReason::HookOverload:
      return "hook_overload";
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
  using S = ControllerState;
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
