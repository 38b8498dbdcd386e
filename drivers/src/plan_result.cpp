// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/drivers/plan_result.hpp"

#include "dualcrane/periods.hpp"

namespace dualcrane::drivers {

ResultOptions result_options(const DrivesConfig& cfg, const CraneParams& crane, double hold_s) {
  ResultOptions o;
  o.period_s = compute_periods(crane).linearized_s;
  o.hold_s = hold_s;
  o.standstill_m_s = cfg.standstill_speed_m_s;
  o.rating = crane.rating;
  return o;
}

std::optional<RunResult> predict_plan_result(const DrivesConfig& cfg, const MotionPlan& plan) {
  if (!plan.crane || !plan.displacement[0] || !plan.displacement[1]) return std::nullopt;
  CraneParams p = *plan.crane;
  p.trolley_spacing = plan.start_m[1] - plan.start_m[0];
  // A plan that hoists on hoist drives ends on other ropes, which swing at their own period.
  if (const auto ropes = cfg.hoists ? plan.hoist_ropes() : std::nullopt) {
    return predict_run(p, *plan.displacement[0], *plan.displacement[1], *ropes,
                       result_options(cfg, crane_at(p, *ropes, ropes->end()), plan.hold_s),
                       cfg.cycle_period_s());
  }
  return predict_run(p, *plan.displacement[0], *plan.displacement[1],
                     result_options(cfg, p, plan.hold_s), plan.initial_swing, cfg.cycle_period_s());
}

}  // namespace dualcrane::drivers
