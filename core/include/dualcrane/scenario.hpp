// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <optional>

#include "dualcrane/config.hpp"

namespace dualcrane {

// One evaluated case: the periods of plant and design, the shaper designed from the design
// values, the shaped trolley trajectories, and the simulation of the plant.
struct CaseResult {
  Periods plant_periods;
  Periods design_periods;
  double design_period_s = 0;
  Shaper shaper;
  TrajectoryPtr reference;  // unshaped displacement
  TrajectoryPtr shaped;     // what both trolleys follow (same displacement, x2 = D + shaped)
  SimResult sim;
};

// Validates everything first (InputError on any issue).
CaseResult run_case(const Config& c);
CaseResult run_case(const Checked<Config>& c);  // validated by the caller, not again

// Shaper only (no simulation), for previews.
Shaper design_for(const Config& c, double* design_period_s = nullptr);

}  // namespace dualcrane
