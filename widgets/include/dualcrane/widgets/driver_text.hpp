// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

#include "dualcrane/drivers/controller_texts.hpp"

namespace dualcrane {

// The translation context of the drivers' patterns (drivers/.../controller_texts.hpp).
inline constexpr char kDriverTextsContext[] = "dualcrane::DriverTexts";

// A sentence of the drive layer in the operator's language: its pattern translated, each {n}
// replaced by its argument in the operator's words (a nested sentence translated likewise, a
// drive by its number, a status word, stop reason or controller state by the studio's names;
// plain arguments such as numbers with their units and the Modbus layer's error texts as
// given). A pattern without a translation shows in English.
QString driver_text(const drivers::Text& t);

}  // namespace dualcrane
