// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/driver_text.hpp"

#include <QCoreApplication>
#include <QRegularExpression>

#include "drive_names.hpp"
#include "dualcrane/drivers/drives_config.hpp"

namespace dualcrane {

using drivers::Text;

namespace {

// 0x0627, as the drivers write status words and fault codes.
QString hex_code(std::uint16_t word) {
  return QStringLiteral("0x") + QString::number(word, 16).toUpper().rightJustified(4, u'0');
}

// As cia402::describe_status writes it, with the state in the operator's words.
QString status_text(std::uint16_t word) {
  return hex_code(word) + QLatin1Char(' ') + drive_state_name(drivers::cia402::decode(word));
}

}  // namespace

QString driver_text(const Text& t) {
  switch (t.kind) {
    case Text::Kind::Plain:
      return QString::fromStdString(t.plain);
    case Text::Kind::Drive:
      // The studio names the drives by number everywhere (chips, event log, jog): trolleys 1
      // and 2, then the hoist drives 1 and 2 (drives 2 and 3); the configured names stay in
      // the logs.
      if (drivers::DrivesConfig::is_hoist(t.value))
        return QCoreApplication::translate(kDriverTextsContext, "hoist %1").arg(t.value - 1);
      return QCoreApplication::translate(kDriverTextsContext, "trolley %1").arg(t.value + 1);
    case Text::Kind::Status:
      return status_text(static_cast<std::uint16_t>(t.value));
    case Text::Kind::FaultCode: {
      const auto code = static_cast<std::uint16_t>(t.value);
      const QString name =
          QCoreApplication::translate(kDriverTextsContext, drivers::cia402::fault_code_label(code));
      return code == 0 ? name : hex_code(code) + QLatin1Char(' ') + name;
    }
    // The identifiers the drivers write ("estop", "armed"), so the English studio reads as the
    // CLI and the run log do; translated, the operator's words.
    case Text::Kind::Reason:
      return QCoreApplication::translate(kDriverTextsContext,
                                         to_string(static_cast<drivers::StopReason>(t.value)));
    case Text::Kind::State:
      return QCoreApplication::translate(kDriverTextsContext,
                                         to_string(static_cast<drivers::ControllerState>(t.value)));
    case Text::Kind::Permission:
      return permission_text(t.plain);
    case Text::Kind::Pattern:
      break;
  }
  const QString pattern = QCoreApplication::translate(kDriverTextsContext, t.pattern);
  static const QRegularExpression placeholder(QStringLiteral("\\{(\\d+)\\}"));
  QString out;
  qsizetype from = 0;
  for (auto it = placeholder.globalMatch(pattern); it.hasNext();) {
    const QRegularExpressionMatch m = it.next();
    out += pattern.mid(from, m.capturedStart() - from);
    const auto n = static_cast<std::size_t>(m.captured(1).toInt());
    // A placeholder without its argument stays visible, as Text::str() leaves it.
    out += n < t.args.size() ? driver_text(t.args[n]) : m.captured();
    from = m.capturedEnd();
  }
  return out + pattern.mid(from);
}

}  // namespace dualcrane
