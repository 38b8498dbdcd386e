// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The simulator's fault-injection flags, "--fault drive=2,at=3.0,code=0x2310" and
// "--stall drive=1,at=2.0": parsed into the drive models' injection settings.

#include <array>
#include <string>

#include "dualcrane/drivers/drive_model.hpp"

namespace dualcrane::drivesim {

// Each unit's injected faults: 1 and 2 the trolleys, 3 and 4 the hoists (with --hoists).
using UnitFaults = std::array<drivers::FaultInjection, 4>;

// Throws dualcrane::InputError naming the flag, the bad part and what is allowed; drive=3 or 4
// without `hoists` too.
void apply_fault_flag(const std::string& value, UnitFaults& faults, bool hoists);
void apply_stall_flag(const std::string& value, UnitFaults& faults, bool hoists);

// "127.0.0.1:1502" -> host, port. Throws InputError("--listen").
std::pair<std::string, std::uint16_t> parse_listen(const std::string& value);

}  // namespace dualcrane::drivesim
