// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/drivers/verification.hpp"

#include <algorithm>
#include <cmath>

#include "dualcrane/drivers/calibration.hpp"
#include "dualcrane/drivers/motion_target.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/scenario.hpp"

namespace dualcrane::drivers {

double verification_hold_s(const CraneParams& identified) {
  return std::max(5.0, 2 * compute_periods(identified).linearized_s);
}

VerificationMove verification_plan(const Config& c, const DrivesConfig& d,
                                   const std::array<double, 2>& from, double hold_s) {
  const double length = c.move.profile == MoveProfile::Exponential ? c.move.alpha : c.move.distance;
  const TravelRoom room = travel_room(d, from);
  VerificationMove v;
  v.distance_m = room.plus >= room.minus ? std::abs(length) : -std::abs(length);
  v.plan = plan_to_target(from, from[0] + v.distance_m, c.move, design_for(c), c.crane);
  v.plan.hold_s = hold_s;
  return v;
}

}  // namespace dualcrane::drivers
