// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

#include "dualcrane/drivers/cia402.hpp"
#include "dualcrane/drivers/controller.hpp"

namespace dualcrane {

// Operator-facing, translated names of the drive layer's states and stop reasons; the
// drivers' to_string() identifiers stay what logs and JSON carry.
QString drive_state_name(drivers::cia402::State s);
QString controller_state_name(drivers::ControllerState s);
QString stop_reason_name(drivers::StopReason r);
QString event_kind_name(drivers::EventKind k);  // the event log's tag: "INFO", "信息", …
// drivers::allowed()'s reason in the operator's language (the English words unchanged); a
// reason this does not know is shown as the controller gave it.
QString permission_text(const std::string& why);
// A limit check's violation in the operator's language, from its drive, field, value, limit and
// time (the drivers' English sentence stays in the logs).
QString violation_text(const drivers::Violation& v);
// A drives-file number's label on the Drives tab (drivers::NumberField::label), translated.
QString drive_field_label(const char* label);

}  // namespace dualcrane
