// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Bad drive-layer input, in the core's sentence shapes (dualcrane/messages.hpp):
// "<field> = <value>[ <unit>] is out of range (allowed: <allowed>)", for NaN and infinity
// "<field> = <value> is not a finite number (allowed: <allowed>)", and for text
// "<field> = \"<value>\" is not allowed (allowed: <allowed>)" (the value clipped).

#include <string>

#include "dualcrane/messages.hpp"

namespace dualcrane::drivers::detail {

// The core's formatter: the shortest text that reads back as the same double.
using dualcrane::number_text;

[[noreturn]] void fail_range(const std::string& field, double value, const std::string& allowed,
                             const std::string& unit = "");
void require_in(const std::string& field, double value, double lo, bool lo_inclusive, double hi,
                bool hi_inclusive, const std::string& unit = "");
[[noreturn]] void fail_text(const std::string& field, const std::string& value,
                            const std::string& allowed);

}  // namespace dualcrane::drivers::detail
