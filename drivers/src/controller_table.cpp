// SPDX-License-Identifier: GPL-3.0-or-later
// The controller's state/command table: one function, read by the controller when it accepts
// or refuses a command and by the GUI and CLI when they offer one.
#include <string>

#include "dualcrane/drivers/controller.hpp"

namespace dualcrane::drivers {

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
      if (s == S::Running) return no("not while running; stop first");
      return no("not armed");
    case Command::Start:
      if (s == S::Armed) return {true, ""};
      if (stop_latched || s == S::Stopped) return no("stop latched: fault reset first");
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
