// SPDX-License-Identifier: GPL-3.0-or-later
#include "drive_names.hpp"

#include <QCoreApplication>

namespace dualcrane {

using drivers::ControllerState;
using drivers::StopReason;
using drivers::cia402::State;

// Literal translate() calls, not a helper: lupdate reads the context from each call site.
QString drive_state_name(State s) {
  switch (s) {
    case State::NotReadyToSwitchOn:
      return QCoreApplication::translate("dualcrane::DriveNames", "Not ready to switch on");
    case State::SwitchOnDisabled:
      return QCoreApplication::translate("dualcrane::DriveNames", "Switch on disabled");
    case State::ReadyToSwitchOn:
      return QCoreApplication::translate("dualcrane::DriveNames", "Ready to switch on");
    case State::SwitchedOn:
      return QCoreApplication::translate("dualcrane::DriveNames", "Switched on");
    case State::OperationEnabled:
      return QCoreApplication::translate("dualcrane::DriveNames", "Operation enabled");
    case State::QuickStopActive:
      return QCoreApplication::translate("dualcrane::DriveNames", "Quick stop active");
    case State::FaultReactionActive:
      return QCoreApplication::translate("dualcrane::DriveNames", "Fault reaction active");
    case State::Fault:
      return QCoreApplication::translate("dualcrane::DriveNames", "Fault");
    case State::Unknown:
      break;
  }
  return QCoreApplication::translate("dualcrane::DriveNames", "Unknown state");
}

QString controller_state_name(ControllerState s) {
  switch (s) {
    case ControllerState::Disconnected:
      return QCoreApplication::translate("dualcrane::DriveNames", "disconnected");
    case ControllerState::Connecting:
      return QCoreApplication::translate("dualcrane::DriveNames", "connecting");
    case ControllerState::Connected:
      return QCoreApplication::translate("dualcrane::DriveNames", "connected");
    case ControllerState::Arming:
      return QCoreApplication::translate("dualcrane::DriveNames", "arming");
    case ControllerState::Armed:
      return QCoreApplication::translate("dualcrane::DriveNames", "armed");
    case ControllerState::Running:
      return QCoreApplication::translate("dualcrane::DriveNames", "running");
    case ControllerState::Stopping:
      return QCoreApplication::translate("dualcrane::DriveNames", "stopping");
    case ControllerState::Stopped:
      return QCoreApplication::translate("dualcrane::DriveNames", "stopped");
    case ControllerState::Jogging:
    case ControllerState::Decelerating:
      break;  // the jog's own words come with the studio's jog controls
  }
  return QString::fromLatin1(to_string(s));
}

QString stop_reason_name(StopReason r) {
  switch (r) {
    case StopReason::None:
      return QCoreApplication::translate("dualcrane::DriveNames", "none");
    case StopReason::OperatorStop:
      return QCoreApplication::translate("dualcrane::DriveNames", "operator stop");
    case StopReason::EStop:
      return QCoreApplication::translate("dualcrane::DriveNames", "E-STOP");
    case StopReason::DriveFault:
      return QCoreApplication::translate("dualcrane::DriveNames", "drive fault");
    case StopReason::DriveStateLost:
      return QCoreApplication::translate("dualcrane::DriveNames", "drive left operation");
    case StopReason::ReplyTimeout:
      return QCoreApplication::translate("dualcrane::DriveNames", "reply timeout");
    case StopReason::LinkLost:
      return QCoreApplication::translate("dualcrane::DriveNames", "link lost");
    case StopReason::TrackingError:
      return QCoreApplication::translate("dualcrane::DriveNames", "tracking error");
    case StopReason::SpacingError:
      return QCoreApplication::translate("dualcrane::DriveNames", "spacing error");
    case StopReason::StopTimeout:
      return QCoreApplication::translate("dualcrane::DriveNames", "stop timeout");
    case StopReason::SettleTimeout:
      return QCoreApplication::translate("dualcrane::DriveNames", "settle timeout");
    case StopReason::LogFailed:
      return QCoreApplication::translate("dualcrane::DriveNames", "run log failed");
    case StopReason::ForeignMaster:
      return QCoreApplication::translate("dualcrane::DriveNames", "another master");
    case StopReason::SwingLimit:
      return QCoreApplication::translate("dualcrane::DriveNames", "swing limit");
    case StopReason::Internal:
      return QCoreApplication::translate("dualcrane::DriveNames", "internal");
    case StopReason::JogTimeout:
      break;  // likewise
  }
  return QString::fromLatin1(to_string(r));
}

QString permission_text(const std::string& why) {
  const QString w = QString::fromStdString(why);
  if (w == QLatin1String("nothing connected"))
    return QCoreApplication::translate("dualcrane::DriveNames", "nothing connected");
  if (w == QLatin1String("stop latched: fault reset first"))
    return QCoreApplication::translate("dualcrane::DriveNames", "stop latched: fault reset first");
  if (w == QLatin1String("not connected"))
    return QCoreApplication::translate("dualcrane::DriveNames", "not connected");
  if (w == QLatin1String("not while running; stop first"))
    return QCoreApplication::translate("dualcrane::DriveNames", "not while running; stop first");
  if (w == QLatin1String("not armed"))
    return QCoreApplication::translate("dualcrane::DriveNames", "not armed");
  if (w == QLatin1String("not armed; arm first"))
    return QCoreApplication::translate("dualcrane::DriveNames", "not armed; arm first");
  if (w == QLatin1String("not connected: the reset needs both drives to answer")) {
    return QCoreApplication::translate("dualcrane::DriveNames",
                                       "not connected: the reset needs both drives to answer");
  }
  // "not while <state>" and "not while <state>; stop or disarm first"
  static const QString kWhile = QStringLiteral("not while ");
  static const QString kFirst = QStringLiteral("; stop or disarm first");
  if (w.startsWith(kWhile)) {
    const bool first = w.endsWith(kFirst);
    const QString state =
        w.mid(kWhile.size(), w.size() - kWhile.size() - (first ? kFirst.size() : 0));
    for (int i = 0; i <= static_cast<int>(ControllerState::Stopped); ++i) {
      const auto s = static_cast<ControllerState>(i);
      if (state != QLatin1String(to_string(s))) continue;
      return first ? QCoreApplication::translate("dualcrane::DriveNames",
                                                 "not while %1; stop or disarm first")
                         .arg(controller_state_name(s))
                   : QCoreApplication::translate("dualcrane::DriveNames", "not while %1")
                         .arg(controller_state_name(s));
    }
  }
  return w;
}

}  // namespace dualcrane
