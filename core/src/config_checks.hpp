// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The parts of validate(Config) that run_case and sweeps also need on their own.

#include "dualcrane/config.hpp"

namespace dualcrane::config_checks {

void validate_shaper(const ShaperSpec& s);  // InputError("shaper.*")
// The residual-swing index needs the run to outlast the move: InputError("simulation.duration").
void require_covers_move(const SimOptions& s, const Trajectory& shaped);

}  // namespace dualcrane::config_checks
