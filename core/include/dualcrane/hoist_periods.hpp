// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <vector>

#include "dualcrane/hoist.hpp"

// The swing's period along a hoist: what a shaper that follows the ropes follows. One function
// for `dualcrane period --json` (hoisting.curve) and the studio's Sensitivity tab.
namespace dualcrane {

struct HoistPeriodPoint {
  double t_s = 0;             // in the move's time
  double l1_m = 0, l2_m = 0;  // the ropes at t
  double linearized_s = 0;    // exact linearised period of the crane with those ropes
  double theta1_eq_rad = 0;   // its rest angle theta1
};

// Every `step_s` from the hoist's start to its end, the last point at the end exactly.
// Throws InputError as RopeSchedule::make() and compute_periods() do.
std::vector<HoistPeriodPoint> period_along_hoist(const CraneParams& p, const HoistSpec& h,
                                                 double step_s = 0.5);

}  // namespace dualcrane
