// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/drivers/verification.hpp"

#include <algorithm>
#include <cmath>

#include "dualcrane/drivers/calibration.hpp"
#include "dualcrane/drivers/motion_target.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/scenario.hpp"
#include "dualcrane/settle.hpp"

namespace dualcrane::drivers {

std::optional<RestCheck> rest_check(const CraneParams& crane, const std::array<double, 2>& at,
                                    const std::vector<double>& t_s,
                                    const std::vector<double>& theta1_deg) {
  CraneParams here = crane;
  here.trolley_spacing = at[1] - at[0];
  const double window = 1.5 * compute_periods(here).linearized_s;
  if (t_s.size() < 2 || t_s.back() - t_s.front() < window) return std::nullopt;
  try {
    const SwingEstimate e = estimate_swing(t_s, theta1_deg, window / 1.5, window);
    const bool noise = e.amplitude_deg < kMeasurableSigmas * e.amplitude_sigma_deg;
    return RestCheck{e.amplitude_deg, e.amplitude_deg < kRestSwingDeg || noise};
  } catch (const InputError&) {
    return std::nullopt;  // too few readings in the window (sensor gaps)
  }
}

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
