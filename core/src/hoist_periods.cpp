// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/hoist_periods.hpp"

#include <algorithm>

#include "dualcrane/periods.hpp"

namespace dualcrane {

std::vector<HoistPeriodPoint> period_along_hoist(const CraneParams& p, const HoistSpec& h,
                                                 double step_s) {
  const RopeSchedule ropes = RopeSchedule::make(p, h);
  std::vector<HoistPeriodPoint> curve;
  const double t0 = ropes.start(), t1 = ropes.end();
  for (double t = t0;; t = std::min(t + step_s, t1)) {
    const CraneParams q = crane_at(p, ropes, t);
    const Periods per = compute_periods(q);
    const auto l = rope_lengths(q);
    curve.push_back({t, l[0], l[1], per.linearized_s, per.theta1_eq_rad});
    if (t >= t1) break;
  }
  return curve;
}

}  // namespace dualcrane
