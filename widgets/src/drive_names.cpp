// SPDX-License-Identifier: GPL-3.0-or-later
#include "drive_names.hpp"

#include <QCoreApplication>
#include <optional>

#include "dualcrane/widgets/number_text.hpp"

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

// The drivers' table of stop reasons (controller_table.cpp) holds their English names, with no
// Qt there to mark them: this list marks them for lupdate, in this context, and
// test_catalogue fails when a name of the table has no translation.
[[maybe_unused]] const char* const kStopReasonNames[] = {
    QT_TRANSLATE_NOOP("dualcrane::DriveNames", "none"),
    QT_TRANSLATE_NOOP("dualcrane::DriveNames", "operator stop"),
    QT_TRANSLATE_NOOP("dualcrane::DriveNames", "E-STOP"),
    QT_TRANSLATE_NOOP("dualcrane::DriveNames", "drive fault"),
    QT_TRANSLATE_NOOP("dualcrane::DriveNames", "drive left operation"),
    QT_TRANSLATE_NOOP("dualcrane::DriveNames", "reply timeout"),
    QT_TRANSLATE_NOOP("dualcrane::DriveNames", "link lost"),
    QT_TRANSLATE_NOOP("dualcrane::DriveNames", "tracking error"),
    QT_TRANSLATE_NOOP("dualcrane::DriveNames", "spacing error"),
    QT_TRANSLATE_NOOP("dualcrane::DriveNames", "stop timeout"),
    QT_TRANSLATE_NOOP("dualcrane::DriveNames", "settle timeout"),
    QT_TRANSLATE_NOOP("dualcrane::DriveNames", "run log failed"),
    QT_TRANSLATE_NOOP("dualcrane::DriveNames", "another master"),
    QT_TRANSLATE_NOOP("dualcrane::DriveNames", "swing limit"),
    QT_TRANSLATE_NOOP("dualcrane::DriveNames", "internal"),
    QT_TRANSLATE_NOOP("dualcrane::DriveNames", "jog timeout"),
    QT_TRANSLATE_NOOP("dualcrane::DriveNames", "hook overload"),
    QT_TRANSLATE_NOOP("dualcrane::DriveNames", "rope length changed"),
    QT_TRANSLATE_NOOP("dualcrane::DriveNames", "tilt limit"),
};

QString stop_reason_name(StopReason r) {
  const drivers::StopReasonRow* row = drivers::stop_reason_row(r);
  if (row && row->name) return QCoreApplication::translate("dualcrane::DriveNames", row->name);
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

QString event_kind_name(drivers::EventKind k) {
  using drivers::EventKind;
  switch (k) {
    case EventKind::Info:
      return QCoreApplication::translate("dualcrane::DriveNames", "INFO", "event log tag");
    case EventKind::Warning:
      return QCoreApplication::translate("dualcrane::DriveNames", "WARNING", "event log tag");
    case EventKind::Fault:
      return QCoreApplication::translate("dualcrane::DriveNames", "FAULT", "event log tag");
    case EventKind::Stop:
      return QCoreApplication::translate("dualcrane::DriveNames", "STOP", "event log tag");
    case EventKind::StateChange:
      return QCoreApplication::translate("dualcrane::DriveNames", "STATE", "event log tag");
    case EventKind::MoveCompleted:
      return QCoreApplication::translate("dualcrane::DriveNames", "COMPLETED", "event log tag");
  }
  return QString::fromLatin1(to_string(k)).toUpper();
}

// The labels are the drivers' table's (drives_fields.cpp), with no Qt there to mark them: their
// entries in the .ts files are kept by hand, in this context.
QString drive_field_label(const char* label) {
  return QCoreApplication::translate("dualcrane::DriveNames", label);
}

namespace {

QString names_tr(const char* text) {
  return QCoreApplication::translate("dualcrane::DriveNames", text);
}

// The refusals of a drive limit: "<who>: <quantity> <value> at t = <time> ... <limit>".
struct LimitSentence {
  drivers::ViolationKind kind;
  const char* text;
  const char* unit;  // UTF-8
};
constexpr LimitSentence kLimitSentences[] = {
    {drivers::ViolationKind::Speed,
     QT_TRANSLATE_NOOP("dualcrane::DriveNames", "%1: speed %2 at t = %3 exceeds the maximum %4"),
     "m/s"},
    {drivers::ViolationKind::Acceleration,
     QT_TRANSLATE_NOOP("dualcrane::DriveNames",
                       "%1: acceleration %2 at t = %3 exceeds the maximum %4"),
     "m/s²"},
};

// Travel, speed and acceleration refusals; none for another kind.
std::optional<QString> limit_text(const drivers::Violation& v, const QString& who,
                                  const QString& at) {
  const auto sentence = [&](const char* text, const char* unit) {
    const QString u = QString::fromUtf8(unit);
    return names_tr(text).arg(who, shown_number(v.value, u), at, shown_number(v.limit, u));
  };
  if (v.kind == drivers::ViolationKind::Travel) {
    return QString::fromStdString(v.field).endsWith(QLatin1String(".travel_min_m"))
               ? sentence(QT_TRANSLATE_NOOP("dualcrane::DriveNames",
                                            "%1: position %2 at t = %3 is below the travel "
                                            "minimum %4"),
                          "m")
               : sentence(QT_TRANSLATE_NOOP("dualcrane::DriveNames",
                                            "%1: position %2 at t = %3 is beyond the travel "
                                            "maximum %4"),
                          "m");
  }
  for (const LimitSentence& l : kLimitSentences) {
    if (l.kind == v.kind) return sentence(l.text, l.unit);
  }
  return std::nullopt;
}

// The predicted hook-load refusals (rated load x derating, a slack rope); none for another kind.
std::optional<QString> load_text(const drivers::Violation& v, const QString& at) {
  const QString crane =
      names_tr(QT_TRANSLATE_NOOP("dualcrane::DriveNames", "Crane %1")).arg(v.drive + 1);
  const auto kn = [](double n) { return shown_number(n * 1e-3, QStringLiteral("kN")); };
  if (v.kind == drivers::ViolationKind::HookLoad) {
    return names_tr(QT_TRANSLATE_NOOP(
                        "dualcrane::DriveNames",
                        "%1: predicted hook load %2 at t = %3 exceeds its limit %4 (rated load × "
                        "derating)"))
        .arg(crane, kn(v.value), at, kn(v.limit));
  }
  if (v.kind == drivers::ViolationKind::SlackRope) {
    return names_tr(QT_TRANSLATE_NOOP(
                        "dualcrane::DriveNames",
                        "%1: predicted slack rope, the hook load falls to %2 at t = %3 (a gentler "
                        "move or a shaper keeps it taut)"))
        .arg(crane, kn(v.value), at);
  }
  return std::nullopt;
}

}  // namespace

// One sentence per kind of refusal (drivers::ViolationKind), so a rated-load or slack-rope
// refusal reads as what it is, never as a generic "cannot be run".
QString violation_text(const drivers::Violation& v) {
  using K = drivers::ViolationKind;
  const auto tr = names_tr;
  const QString who =
      v.drive < 0 ? tr(QT_TRANSLATE_NOOP("dualcrane::DriveNames", "Both trolleys"))
                  : tr(QT_TRANSLATE_NOOP("dualcrane::DriveNames", "Trolley %1")).arg(v.drive + 1);
  const QString at = shown_number(v.at_s, QStringLiteral("s"), 4);
  if (auto t = limit_text(v, who, at)) return *t;
  if (auto t = load_text(v, at)) return *t;
  switch (v.kind) {
    case K::StartOffset:
      return tr(QT_TRANSLATE_NOOP(
                    "dualcrane::DriveNames",
                    "%1: the trolley stands %2 from where the plan starts (allowed: within %3)"))
          .arg(who, shown_number(v.value, QStringLiteral("m")),
               shown_number(v.limit, QStringLiteral("m")));
    case K::Spacing:
      return tr(QT_TRANSLATE_NOOP("dualcrane::DriveNames",
                                  "The start spacing differs from D by %1 (allowed: within %2)"))
          .arg(shown_number(v.value, QStringLiteral("m")),
               shown_number(v.limit, QStringLiteral("m")));
    case K::Gap:
      return tr(QT_TRANSLATE_NOOP(
                    "dualcrane::DriveNames",
                    "The commanded spacing x2 − x1 = %1 at t = %2: the trolleys would collide"))
          .arg(shown_number(v.value, QStringLiteral("m")), at);
    case K::NotAtRest:
      return tr(QT_TRANSLATE_NOOP("dualcrane::DriveNames",
                                  "%1: the plan does not end at standstill (%2 at its end)"))
          .arg(who, shown_number(v.value, QStringLiteral("m/s")));
    case K::PredictionFailed:
      return tr(
          QT_TRANSLATE_NOOP("dualcrane::DriveNames",
                            "The model cannot predict this plan's hook loads, so it does not run"));
    case K::Swinging:
      return tr(QT_TRANSLATE_NOOP(
                    "dualcrane::DriveNames",
                    "%1: the load swings %2 about its rest angle (allowed: %3): settle it first"))
          .arg(who, shown_number(v.value, QStringLiteral("°"), 3),
               shown_number(v.limit, QStringLiteral("°"), 3));
    case K::RopeLength:
      return tr(QT_TRANSLATE_NOOP("dualcrane::DriveNames",
                                  "Crane %1: the rope measures %2, the plan is for %3: enter the "
                                  "rope lengths in the case"))
          .arg(v.drive + 1)
          .arg(shown_number(v.value, QStringLiteral("m")),
               shown_number(v.limit, QStringLiteral("m")));
    case K::Tilt:
      return tr(QT_TRANSLATE_NOOP("dualcrane::DriveNames",
                                  "The payload tilts %1 on the measured ropes (allowed: %2): "
                                  "level it with the hoists first"))
          .arg(shown_number(v.value, QStringLiteral("°"), 3),
               shown_number(v.limit, QStringLiteral("°"), 3));
    case K::Hoisting:
      return tr(QT_TRANSLATE_NOOP("dualcrane::DriveNames",
                                  "The case hoists during the move, and no hoist is driven here: "
                                  "hoist before or after the move"));
    case K::Travel:  // limit_text()
    case K::Speed:
    case K::Acceleration:
    case K::HookLoad:  // load_text()
    case K::SlackRope:
    case K::State:
    case K::PlanShape:
      break;
  }
  return tr(QT_TRANSLATE_NOOP(
                "dualcrane::DriveNames",
                "%1: the plan cannot be run at t = %2 (no trajectory, not finite, or a hold or "
                "duration out of range)"))
      .arg(who, at);
}

}  // namespace dualcrane
